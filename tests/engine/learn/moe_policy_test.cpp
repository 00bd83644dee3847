// PPO with a mixture-of-experts policy (seed 002 Table 6: net.experts): built from the config,
// acts with the right shape, and its state round-trips (gate and experts included).
#include <gtest/gtest.h>

#include "engine/learn/algorithm.h"

using namespace grove::learn;

TEST(MoePolicy, ExpertsBuildActAndRoundTrip) {
  KeyValues kv = {{"net.hidden", "32,16"}, {"net.experts", "3"}, {"init_log_std", "-1"}};
  auto a = make_algorithm("ppo_moe", kv, 6, 4, 5);
  EXPECT_EQ(a->config_kv().at("net.experts"), "3");
  std::vector<float> obs(2 * 6, 0.3f);
  obs[7] = -1.0f;
  const std::vector<float> act = a->act(obs, 2, true);
  ASSERT_EQ(act.size(), 8u);
  auto b = make_algorithm("ppo_moe", kv, 6, 4, 99);  // other initial weights
  EXPECT_NE(b->act(obs, 2, true), act);
  b->load_state(a->save_state());
  EXPECT_EQ(b->act(obs, 2, true), act);
  // A state from a plain-MLP policy does not load into the mixture.
  auto plain = make_algorithm("ppo", {{"net.hidden", "32,16"}}, 6, 4, 5);
  EXPECT_THROW(b->load_state(plain->save_state()), std::exception);
  EXPECT_THROW(make_algorithm("ppo_moe", {{"net.experts", "-2"}}, 6, 4, 5), std::invalid_argument);
  EXPECT_THROW(make_algorithm("ppo_moe", {{"net.hidden", "8"}}, 6, 4, 5), std::invalid_argument);
  EXPECT_THROW(make_algorithm("ppo", {{"net.experts", "3"}}, 6, 4, 5), std::invalid_argument);
  EXPECT_EQ(a->name(), "ppo_moe");
}
