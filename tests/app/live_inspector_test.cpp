// The studio's live inspection (app/studio/core/live_inspector.h): joint rows by limb with
// their limits, the report's no-fall rule on each frame, the fallen-but-rewarded warning,
// and floor contacts from the rule's ground probes.
#include <gtest/gtest.h>

#include <cmath>

#include "app/studio/core/live_inspector.h"
#include "engine/model/kinematics.h"
#include "engine/model/model_loader.h"

using namespace grove;
using namespace grove::studio;

namespace {

std::shared_ptr<const model::ModelSpec> humanoid() {
  return std::make_shared<const model::ModelSpec>(
      model::load_model(std::string(GROVE_SOURCE_DIR) + "/models/humanoid15.xml"));
}

// The defined pose lying on its back: the root turned 90 degrees about y, lowered to the floor.
std::vector<float> lying(const model::ModelSpec& spec) {
  const double s = std::sqrt(0.5);
  return model::forward_kinematics(spec, model::default_dof_positions(spec), model::Vec3{0, 0, 0.12},
                                   model::Quat{s, 0, s, 0});
}

}  // namespace

TEST(LiveInspector, StandingIsUpLyingIsDownAndARewardedFallIsFlagged) {
  auto spec = humanoid();
  LiveInspector in(spec, "raise both arms above your head", 1.0 / 30);
  InspectView v;
  in.reset(v);
  ASSERT_EQ(v.joints.size(), spec->actuators.size());
  bool arm = false;
  for (const auto& r : v.joints) arm |= r.group == "right arm" && r.limited && r.hi > r.lo;
  EXPECT_TRUE(arm);
  std::vector<double> targets(spec->actuators.size(), 0.1);
  std::vector<uint8_t> contacts;
  // Standing in the defined pose, feet on the floor.
  const auto stand = model::forward_kinematics(*spec, model::default_dof_positions(*spec));
  in.frame(stand, targets, 0.9f, v, &contacts);
  EXPECT_TRUE(v.up) << v.up_detail;
  EXPECT_FALSE(v.down_but_rewarded);
  EXPECT_TRUE(v.no_fall_checked);
  EXPECT_TRUE(v.no_fall_pass) << v.no_fall_detail;
  EXPECT_TRUE(v.joints[0].has_target);
  EXPECT_DOUBLE_EQ(v.joints[0].target, 0.1);
  // Lying on the floor while the reward reads 0.9: down, flagged, the check fails.
  in.frame(lying(*spec), targets, 0.9f, v, &contacts);
  EXPECT_FALSE(v.up);
  EXPECT_FALSE(v.up_detail.empty());
  EXPECT_TRUE(v.down_but_rewarded);
  EXPECT_FALSE(v.no_fall_pass) << v.no_fall_detail;
  int touching = 0;
  for (uint8_t c : contacts) touching += c;
  EXPECT_GE(touching, 3) << "a lying body touches the floor with more than its feet";
  // Down with a low reward: down, but not flagged as a rewarded fall.
  in.frame(lying(*spec), targets, 0.1f, v, &contacts);
  EXPECT_FALSE(v.up);
  EXPECT_FALSE(v.down_but_rewarded);
}

TEST(LiveInspector, InstructionsThatGoDownHaveNoNoFallCheck) {
  auto spec = humanoid();
  LiveInspector in(spec, "lie down on your back", 1.0 / 30);
  InspectView v;
  in.reset(v);
  std::vector<uint8_t> contacts;
  in.frame(lying(*spec), {}, 0.9f, v, &contacts);
  EXPECT_TRUE(v.up);
  EXPECT_FALSE(v.down_but_rewarded);
  EXPECT_FALSE(v.no_fall_checked);
}
