#include <gtest/gtest.h>

#include "engine/learn/gae.h"

using namespace grove::learn;

// T = 3 steps, N = 2 envs, gamma 0.9, lambda 0.5, computed by hand.
// env 0: no ends. r = 1, 2, 3; V = 0.5, 1.0, 1.5; V(s_3) = 2.0
//   d2 = 3 + 0.9*2.0 - 1.5 = 3.3             A2 = 3.3
//   d1 = 2 + 0.9*1.5 - 1.0 = 2.35            A1 = 2.35 + 0.45*3.3  = 3.835
//   d0 = 1 + 0.9*1.0 - 0.5 = 1.4             A0 = 1.4 + 0.45*3.835 = 3.12575
// env 1: truncated at t=0 (bootstrap V(final) = 4.0), terminated at t=2.
//   r = 1, 1, 1; V = 1, 1, 1; next V = 4.0 (final obs), 1.0, (ignored)
//   d2 = 1 - 1 = 0                           A2 = 0
//   d1 = 1 + 0.9*1 - 1 = 0.9                 A1 = 0.9 + 0.45*0 = 0.9
//   d0 = 1 + 0.9*4 - 1 = 3.6                 A0 = 3.6 (the recursion stops at the end)
TEST(Gae, HandComputed) {
  std::vector<float> r = {1, 1, 2, 1, 3, 1};
  std::vector<float> v = {0.5, 1, 1.0, 1, 1.5, 1};
  std::vector<float> nv = {1.0, 4.0, 1.5, 1.0, 2.0, 123.0};
  std::vector<uint8_t> term = {0, 0, 0, 0, 0, 1};
  std::vector<uint8_t> ended = {0, 1, 0, 0, 0, 1};
  std::vector<float> adv, ret;
  compute_gae(3, 2, r, v, nv, term, ended, 0.9, 0.5, &adv, &ret);
  EXPECT_NEAR(adv[0], 3.12575, 1e-5);
  EXPECT_NEAR(adv[2], 3.835, 1e-5);
  EXPECT_NEAR(adv[4], 3.3, 1e-5);
  EXPECT_NEAR(adv[1], 3.6, 1e-5);
  EXPECT_NEAR(adv[3], 0.9, 1e-5);
  EXPECT_NEAR(adv[5], 0.0, 1e-6);
  EXPECT_NEAR(ret[0], 3.12575 + 0.5, 1e-5);
  EXPECT_NEAR(ret[1], 4.6, 1e-5);
}

TEST(Gae, RejectsBadShapes) {
  std::vector<float> adv, ret;
  EXPECT_THROW(compute_gae(2, 2, {1}, {1}, {1}, {0}, {0}, 0.9, 0.9, &adv, &ret), std::invalid_argument);
}

TEST(AdaptiveLr, Direction) {
  const double thr = 0.008;
  EXPECT_NEAR(adapt_learning_rate(3e-4, 0.05, thr, 1e-6, 1e-2), 3e-4 / 1.5, 1e-12);   // kl > 2 thr: down
  EXPECT_NEAR(adapt_learning_rate(3e-4, 0.001, thr, 1e-6, 1e-2), 3e-4 * 1.5, 1e-12);  // kl < thr / 2: up
  EXPECT_DOUBLE_EQ(adapt_learning_rate(3e-4, 0.008, thr, 1e-6, 1e-2), 3e-4);          // in band: same
  EXPECT_DOUBLE_EQ(adapt_learning_rate(1e-6, 1.0, thr, 1e-6, 1e-2), 1e-6);            // bounded below
  EXPECT_DOUBLE_EQ(adapt_learning_rate(1e-2, 0.0, thr, 1e-6, 1e-2), 1e-2);            // bounded above
}
