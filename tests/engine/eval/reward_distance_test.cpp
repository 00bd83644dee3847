#include <gtest/gtest.h>

#include <cmath>

#include "engine/eval/reward_distance.h"

using grove::eval::expert_reward_distance;
using grove::eval::RewardCurvePoint;

// r_max = 2; iterations end at steps 100, 300, 400 with expert rewards 0, 1, 3.
// gaps (capped): 2 over 100 steps, 1 over 200 steps, 0 (3 > r_max) over 100 steps
// area = 200 + 200 + 0 = 400; box = 2 * 400 = 800; distance = 0.5.
TEST(RewardDistance, HandComputed) {
  auto d = expert_reward_distance({{100, 0.0}, {300, 1.0}, {400, 3.0}}, 2.0);
  EXPECT_DOUBLE_EQ(d.area, 400.0);
  EXPECT_DOUBLE_EQ(d.distance, 0.5);
  EXPECT_EQ(d.total_steps, 400);
  EXPECT_EQ(d.points, 3);
}

TEST(RewardDistance, Bounds) {
  EXPECT_DOUBLE_EQ(expert_reward_distance({{10, 5.0}, {20, 5.0}}, 1.0).distance, 0.0);     // converged at once
  EXPECT_DOUBLE_EQ(expert_reward_distance({{10, -3.0}, {20, 0.0}}, 1.0).distance, 1.0);    // never any reward
  EXPECT_DOUBLE_EQ(expert_reward_distance({{10, NAN}}, 1.0).distance, 1.0);                // NaN counts as 0
  // Faster convergence -> smaller distance.
  auto fast = expert_reward_distance({{10, 0.2}, {20, 1.0}, {30, 1.0}}, 1.0);
  auto slow = expert_reward_distance({{10, 0.2}, {20, 0.2}, {30, 1.0}}, 1.0);
  EXPECT_LT(fast.distance, slow.distance);
}

TEST(RewardDistance, RejectsBadInput) {
  EXPECT_THROW(expert_reward_distance({}, 1.0), std::invalid_argument);
  EXPECT_THROW(expert_reward_distance({{10, 1.0}}, 0.0), std::invalid_argument);
  EXPECT_THROW(expert_reward_distance({{10, 1.0}, {10, 1.0}}, 1.0), std::invalid_argument);
  EXPECT_THROW(expert_reward_distance({{0, 1.0}}, 1.0), std::invalid_argument);
}
