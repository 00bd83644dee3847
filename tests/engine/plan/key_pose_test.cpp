// The kinematic key-pose search: still poses rest on the floor with the right contacts, and
// the search finds a pose that does the skill while the posture layer keeps it balanced.
#include <gtest/gtest.h>

#include <algorithm>

#include "engine/model/kinematics.h"
#include "engine/plan/key_pose.h"
#include "engine/plan/predictive_sampler.h"
#include "engine/reward/combined_reward.h"
#include "engine/reward/posture_reward.h"
#include "tests/engine/plan/plan_test_support.h"
#include "engine/model/body_state.h"

namespace grove::plan {
namespace {


// The right foot's height above its resting height, as a share of 0.2 m (at most 1).
class RightFootUp : public env::BatchReward {
 public:
  RightFootUp(int foot, double rest) : foot_(foot), rest_(rest) {}
  env::RewardTerms evaluate(const env::StepBatch& b) override {
    env::RewardTerms t;
    t.names = {"right_foot_up"};
    t.values.assign(1, std::vector<float>(static_cast<size_t>(b.n)));
    t.total.resize(static_cast<size_t>(b.n));
    for (int k = 0; k < b.n; ++k) {
      const double z = b.body_states[model::body_index((static_cast<size_t>(k) * b.bodies + foot_), model::body_state::kPos + 2)];
      const float v = static_cast<float>(std::clamp((z - rest_) / 0.2, 0.0, 1.0));
      t.values[0][static_cast<size_t>(k)] = t.total[static_cast<size_t>(k)] = v;
    }
    return t;
  }
  std::vector<std::string> component_names() const override { return {"right_foot_up"}; }

 private:
  int foot_;
  double rest_;
};

TEST(KeyPose, TheDefinedPoseRestsOnTheFloorOnItsFeet) {
  auto spec = testing::humanoid15();
  const auto ranges = position_target_ranges(*spec);
  std::vector<double> home;
  const std::vector<int> dofs = actuator_dof_indices(*spec);
  const std::vector<double> q0 = model::default_dof_positions(*spec);
  for (int d : dofs) home.push_back(q0[static_cast<size_t>(d)]);
  env::StepBatch b;
  pose_batch(*spec, dofs, {home, home}, {{0.0, 0.0}, {0.0, 0.5}}, 0.5, &b);
  ASSERT_EQ(b.n, 2);
  const int lf = spec->body_index("left_foot"), rf = spec->body_index("right_foot"), head = spec->body_index("head");
  EXPECT_EQ(b.contacts[static_cast<size_t>(lf)], 1.0f);
  EXPECT_EQ(b.contacts[static_cast<size_t>(rf)], 1.0f);
  EXPECT_EQ(b.contacts[static_cast<size_t>(head)], 0.0f);
  EXPECT_FLOAT_EQ(b.progress[1], 0.5f);
  // Pitched forward by 0.5 rad the same body rests on its toes and the head comes lower.
  const float head_up = b.body_states[model::body_index(static_cast<size_t>(head), model::body_state::kPos + 2)];
  const float head_pitched = b.body_states[model::body_index((static_cast<size_t>(b.bodies) + head), model::body_state::kPos + 2)];
  EXPECT_GT(head_up, 1.4f);
  EXPECT_LT(head_pitched, head_up - 0.1f);
}

TEST(KeyPose, StandOnTheLeftLegLiftsTheRightFootWithTheWeightOverTheLeft) {
  auto spec = testing::humanoid15();
  const int rf = spec->body_index("right_foot"), lf = spec->body_index("left_foot");
  const auto rest = model::forward_kinematics(*spec, {});
  auto lift = std::make_shared<RightFootUp>(rf, rest[model::body_index(static_cast<size_t>(rf), model::body_state::kPos + 2)]);
  reward::CombinedReward combined(lift);
  auto posture = reward::make_posture_reward(*spec, "stand on one leg");
  ASSERT_NE(posture, nullptr);
  ASSERT_EQ(posture->support_foot(), lf) << "one_leg stands on the left foot by default";
  combined.set_posture(posture);
  const auto ranges = position_target_ranges(*spec);
  const std::vector<int> dofs = actuator_dof_indices(*spec);
  const std::vector<double> q0 = model::default_dof_positions(*spec);
  std::vector<double> home;
  for (int d : dofs) home.push_back(q0[static_cast<size_t>(d)]);
  const KeyObjective total = [](const env::RewardTerms& t) { return std::vector<double>(t.total.begin(), t.total.end()); };
  const KeyPose kp = search_key_pose(*spec, combined, total, dofs, ranges, home, 0.0);
  ASSERT_EQ(kp.targets.size(), home.size());
  EXPECT_GT(kp.score, kp.home_score + 0.3) << "lifting the foot while balanced beats standing";
  env::StepBatch b;
  pose_batch(*spec, dofs, {kp.targets}, {{kp.roll, kp.pitch}}, 0.0, &b);
  EXPECT_GT(b.body_states[model::body_index(static_cast<size_t>(rf), model::body_state::kPos + 2)] - rest[model::body_index(static_cast<size_t>(rf), model::body_state::kPos + 2)], 0.1);
  EXPECT_EQ(b.contacts[static_cast<size_t>(lf)], 1.0f) << "the left foot carries the body";
  EXPECT_EQ(b.contacts[static_cast<size_t>(rf)], 0.0f);
  const env::RewardTerms t = combined.evaluate(b);
  const auto up = std::find(t.names.begin(), t.names.end(), "posture/up");
  ASSERT_NE(up, t.names.end());
  EXPECT_GT(t.values[static_cast<size_t>(up - t.names.begin())][0], 0.8f) << "balanced: the gate is open";
}

}  // namespace
}  // namespace grove::plan
