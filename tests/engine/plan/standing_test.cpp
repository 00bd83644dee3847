// The planner on humanoid15 with the assist off: the posture terms alone keep it standing
// for 60 simulated seconds, and the exploration focus sends the noise where the skill is.
#include <gtest/gtest.h>

#include "engine/plan/exploration_focus.h"
#include "engine/plan/preview.h"
#include "engine/reward/combined_reward.h"
#include "engine/reward/posture_reward.h"
#include "tests/engine/plan/plan_test_support.h"
#include "engine/model/body_state.h"

namespace grove::plan {
namespace {

TEST(PlannerHumanoid15, PostureTermsAloneKeepItStandingForSixtySecondsWithoutTheAssist) {
  auto spec = testing::humanoid15();
  // No skill: a zero language term, the posture layer of a standing skill.
  auto combined = std::make_shared<reward::CombinedReward>(nullptr);
  combined->set_posture(reward::make_posture_reward(*spec, "stand still"));
  PreviewConfig c;
  c.planner.deterministic = true;
  ASSERT_FALSE(c.assist.enabled) << "the assist is off by default";
  Preview p(spec, c, combined);
  const int head = spec->body_index("head");
  const double head0 = p.world().body_states()[model::body_index(static_cast<size_t>(head), model::body_state::kPos + 2)];
  double lowest = head0;
  ASSERT_TRUE(p.run_for(60.0, [&](const PreviewFrame& f) {
    lowest = std::min<double>(lowest, f.body_states[model::body_index(static_cast<size_t>(head), model::body_state::kPos + 2)]);
    return true;
  })) << p.frame().error;
  EXPECT_GE(p.frame().sim_time, 59.9);
  EXPECT_GT(lowest, 0.9 * head0) << "the head dropped to " << lowest << " m of " << head0;
}

TEST(ExplorationFocus, TheArmsExploreForAHandSkillAndEveryJointForAPelvisSkill) {
  auto spec = testing::humanoid15();
  const int rh = spec->body_index("right_hand"), head = spec->body_index("head");
  const std::vector<double> s = exploration_focus(*spec, {rh, head}, false, 0.1);
  auto scale_of = [&](const char* actuator) { return s[static_cast<size_t>(spec->actuator_index(actuator))]; };
  EXPECT_EQ(scale_of("right_shoulder_y"), 1.0);
  EXPECT_EQ(scale_of("right_elbow"), 1.0);
  EXPECT_EQ(scale_of("neck_y"), 1.0);
  EXPECT_EQ(scale_of("left_shoulder_y"), 0.1) << "the other arm moves neither body";
  EXPECT_EQ(scale_of("right_knee"), 0.1);
  EXPECT_EQ(scale_of("abdomen_y"), 0.1) << "the waist swings most of the body";
  for (double v : exploration_focus(*spec, {0, rh}, false, 0.1)) EXPECT_EQ(v, 1.0);
  for (double v : exploration_focus(*spec, {rh}, true, 0.1)) EXPECT_EQ(v, 1.0);
}

}  // namespace
}  // namespace grove::plan
