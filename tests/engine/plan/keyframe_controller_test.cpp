// The keyframe controller on humanoid15 with the assist off, alone (every joint it does not own
// at the defined pose): the kneel's keyframes put it on both knees, upright, and keep it there,
// the sit's on the floor;
// the same final pose reached without the trunk and arms going forward first falls on its back
// (so the kneel test can fail); targets ease between keyframes; unknown joints are refused.
#include "engine/plan/keyframe_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/model/body_state.h"
#include "plan_test_support.h"

namespace grove::plan {
namespace {

struct KneelRun {
  double kneeling = 0.0;  // s with a knee on the floor, the pelvis 0.29-0.78 m, the head >= 0.45 m above it
  double pelvis_z = 0.0, head_above = 0.0;  // at the end
};

KneelRun kneel(const KeyframeParams& params, double seconds) {
  auto spec = testing::humanoid15();
  sim::World world(spec);
  KeyframeController c(*spec, params);
  EXPECT_TRUE(c.supported());
  const int head = spec->body_index("head"), shin[2] = {spec->body_index("left_shin"), spec->body_index("right_shin")};
  KneelRun r;
  const double dt = spec->option.timestep;
  testing::drive_legs(world, c, seconds, [&](const sim::World& w) {
    const auto s = w.body_states();
    auto z = [&](int b) { return s[model::body_index(b, model::body_state::kPos + 2)]; };
    const bool knee_down = z(shin[0]) < 0.09 || z(shin[1]) < 0.09;
    if (knee_down && z(0) >= 0.29 && z(0) <= 0.78 && z(head) - z(0) >= 0.45) r.kneeling += dt;
    r.pelvis_z = z(0);
    r.head_above = z(head) - z(0);
    return true;
  });
  return r;
}

TEST(KeyframeController, Humanoid15KneelsUprightOnBothKneesAndStays) {
  const KneelRun r = kneel(kneel_keyframes(), 8.0);
  EXPECT_GT(r.kneeling, 6.0) << "on the knees from about 1.5 s to 8 s";
  EXPECT_NEAR(r.pelvis_z, 0.47, 0.08);
  EXPECT_GT(r.head_above, 0.45) << "upright, not on the hands";
}

TEST(KeyframeController, TheKneelingPoseWithoutTheForwardLeanFirstFallsBack) {
  KeyframeParams direct = kneel_keyframes();
  direct.frames.erase(direct.frames.begin(), direct.frames.end() - 1);  // only the last pose
  const KneelRun r = kneel(direct, 8.0);
  EXPECT_LT(r.kneeling, 1.0) << "the knees bent from standing without the trunk forward: it sits back and falls";
}

// On the floor, legs out in front, upright: the sit check's criteria (eval/pose_checks.cpp sit)
// with the head well above the pelvis, and the head never lower on the way (no fall onto the back).
TEST(KeyframeController, Humanoid15SitsDownOnTheFloorWithoutLyingBack) {
  auto spec = testing::humanoid15();
  sim::World world(spec);
  KeyframeController c(*spec, sit_keyframes());
  ASSERT_TRUE(c.supported());
  const int head = spec->body_index("head");
  const int thigh[2] = {spec->body_index("left_thigh"), spec->body_index("right_thigh")};
  const int shin[2] = {spec->body_index("left_shin"), spec->body_index("right_shin")};
  double sitting = 0.0, lowest_head = 10.0;
  const double dt = spec->option.timestep;
  testing::drive_legs(world, c, 8.0, [&](const sim::World& w) {
    const auto s = w.body_states();
    auto at = [&](int b, int k) { return s[model::body_index(b, model::body_state::kPos + k)]; };
    bool level = true;
    for (int i = 0; i < 2; ++i) {
      const double dz = at(shin[i], 2) - at(thigh[i], 2);
      const double run = std::hypot(at(shin[i], 0) - at(thigh[i], 0), at(shin[i], 1) - at(thigh[i], 1));
      level = level && std::atan2(std::abs(dz), run) <= 0.52;
    }
    if (at(0, 2) <= 0.3 && level && at(head, 2) - at(0, 2) >= 0.4) sitting += dt;
    lowest_head = std::min(lowest_head, static_cast<double>(at(head, 2)));
    return true;
  });
  EXPECT_GT(sitting, 5.5) << "sitting from about 1.7 s to 8 s";
  EXPECT_GT(lowest_head, 0.45) << "the head never down at the floor: it sat, it did not lie back";
}

TEST(KeyframeController, TargetsEaseFromTheDefinedPoseThroughEachKeyframe) {
  auto spec = testing::humanoid15();
  KeyframeParams p;
  p.start = 1.0;
  p.frames = {{1.0, {{"knee", 1.0}}}, {2.0, {{"knee", 0.5}, {"abdomen_y", 0.2}}}};
  KeyframeController c(*spec, p);
  ASSERT_TRUE(c.supported());
  int lk = -1, rk = -1, ab = -1;
  for (size_t a = 0; a < spec->actuators.size(); ++a) {
    const std::string& n = spec->joints[spec->actuators[a].joint].name;
    if (n == "left_knee") lk = static_cast<int>(a);
    if (n == "right_knee") rk = static_cast<int>(a);
    if (n == "abdomen_y") ab = static_cast<int>(a);
  }
  ASSERT_GE(lk, 0);
  EXPECT_DOUBLE_EQ(c.targets_at(0.5)[lk], 0.0) << "the defined pose before the start";
  EXPECT_DOUBLE_EQ(c.targets_at(1.5)[lk], 0.5) << "half way (eased) to the first keyframe at 2 s";
  EXPECT_DOUBLE_EQ(c.targets_at(2.0)[rk], 1.0) << "both knees";
  EXPECT_DOUBLE_EQ(c.targets_at(2.5)[lk], 0.75);
  EXPECT_DOUBLE_EQ(c.targets_at(2.5)[ab], 0.1);
  EXPECT_DOUBLE_EQ(c.targets_at(9.0)[lk], 0.5) << "the last keyframe held";
  EXPECT_TRUE(c.leg_actuators()[static_cast<size_t>(ab)]);
}

TEST(KeyframeController, AJointTheModelLacksIsNotSupported) {
  auto spec = testing::humanoid15();
  KeyframeParams p = kneel_keyframes();
  p.frames[0].targets.push_back({"tail", 0.3});
  EXPECT_FALSE(KeyframeController(*spec, p).supported());
  EXPECT_FALSE(KeyframeController(*spec, KeyframeParams{}).supported()) << "no keyframes";
}

}  // namespace
}  // namespace grove::plan
