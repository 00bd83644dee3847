#include <gtest/gtest.h>

#include "engine/learn/replay_buffer.h"

using namespace grove::learn;

TEST(ReplayBuffer, RingAndSampling) {
  ReplayBuffer rb(3, 2, 1);
  for (int i = 0; i < 5; ++i) {
    float o[2] = {float(i), float(-i)}, a[1] = {float(i) / 10}, o2[2] = {float(i + 1), 0};
    rb.add(o, a, float(i), o2, i == 4);
  }
  EXPECT_EQ(rb.size(), 3);
  std::mt19937_64 rng(1);
  ReplayBuffer::Batch b;
  rb.sample(64, rng, &b);
  ASSERT_EQ(b.n, 64);
  for (int k = 0; k < 64; ++k) {
    const float r = b.reward[k];
    EXPECT_GE(r, 2.0f);  // 0 and 1 were overwritten
    EXPECT_FLOAT_EQ(b.obs[2 * k], r);
    EXPECT_FLOAT_EQ(b.next_obs[2 * k], r + 1);
    EXPECT_FLOAT_EQ(b.act[k], r / 10);
    EXPECT_FLOAT_EQ(b.terminal[k], r == 4 ? 1.0f : 0.0f);
  }
}

TEST(ReplayBuffer, SaveLoadExact) {
  ReplayBuffer a(4, 1, 1), b(4, 1, 1), wrong(5, 1, 1);
  for (int i = 0; i < 6; ++i) {
    float o = float(i), act = 1, o2 = 2;
    a.add(&o, &act, float(i), &o2, false);
  }
  b.load(a.save());
  EXPECT_EQ(b.save(), a.save());
  std::mt19937_64 r1(5), r2(5);
  ReplayBuffer::Batch x, y;
  a.sample(10, r1, &x);
  b.sample(10, r2, &y);
  EXPECT_EQ(x.reward, y.reward);
  EXPECT_THROW(wrong.load(a.save()), std::runtime_error);
  EXPECT_THROW(b.load(a.save().substr(0, 30)), std::runtime_error);
}
