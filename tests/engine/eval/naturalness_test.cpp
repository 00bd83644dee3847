// Naturalness figures on kinematic humanoid15 trajectories that make each figure small
// and large, and the joint-angle read-back they rely on.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/eval/joint_angles.h"
#include "engine/eval/naturalness.h"
#include "tests/engine/eval/motions.h"

using namespace grove;
using namespace grove::evaltest;

namespace {

const Humanoid& humanoid() {
  static const Humanoid h;
  return h;
}

eval::Naturalness figures(const Motion& m, double seconds = 2.0, eval::NaturalnessInputs in = {}) {
  const Humanoid& h = humanoid();
  std::vector<float> s = h.run(m, seconds);
  return eval::naturalness(h.m, h.view(s), in);
}

Motion still(std::map<std::string, double> q) {
  return [q](double) {
    Frame f;
    f.q = q;
    return f;
  };
}

}  // namespace

TEST(JointAngles, RecoversScriptedAnglesFromBodyStates) {
  const Humanoid& h = humanoid();
  std::vector<double> dofs = model::default_dof_positions(h.spec);
  std::vector<model::DofInfo> layout = model::dof_layout(h.spec);
  std::mt19937 rng(7);
  std::vector<float> states;
  std::vector<std::vector<double>> truth;
  for (int f = 0; f < 20; ++f) {
    for (size_t i = 0; i < dofs.size(); ++i) {
      double lo = layout[i].limited ? layout[i].lo : -1.0, hi = layout[i].limited ? layout[i].hi : 1.0;
      // Inside the range, away from gimbal lock (|y| < 75 deg for the x-y-z chains).
      lo = std::max(lo, -1.3), hi = std::min(hi, 1.3);
      dofs[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    truth.push_back(dofs);
    std::vector<float> s = model::forward_kinematics(h.spec, dofs, {0.3, -0.2, 1.0}, model::qaxisangle({0, 0, 1}, 0.4 * f));
    states.insert(states.end(), s.begin(), s.end());
  }
  eval::DofTrack track = eval::joint_angles(h.m, h.view(states));
  ASSERT_EQ(track.dofs.size(), dofs.size());
  for (int f = 0; f < 20; ++f)
    for (size_t i = 0; i < dofs.size(); ++i) {
      EXPECT_EQ(track.dofs[i]->name, layout[i].name);
      EXPECT_NEAR(track.values[size_t(f) * dofs.size() + i], truth[size_t(f)][i], 1e-3) << layout[i].name << " frame " << f;
    }
}

TEST(Naturalness, FootSlidingWhileInContact) {
  eval::Naturalness stand = figures(still({}));
  EXPECT_NEAR(stand.foot_slide_mps, 0.0, 1e-4);
  EXPECT_NEAR(stand.foot_contact_s, 2.0 + 1.0 / 30, 1e-6);
  // Gliding forward at 1 m/s with both feet on the floor: the feet slide at 1 m/s.
  eval::Naturalness skate = figures([](double t) { Frame f; f.x = 1.0 * t; return f; });
  EXPECT_NEAR(skate.foot_slide_mps, 1.0, 0.01);
  // Lifted feet do not count: jumping forward slides only in the frames on the floor.
  eval::Naturalness jump = figures(motions().at("jump_forward"));
  EXPECT_LT(jump.foot_contact_s, 1.5);
}

TEST(Naturalness, StanceWidthOverHipWidth) {
  eval::Naturalness stand = figures(still({}));
  EXPECT_NEAR(stand.stance_width_ratio, 1.0, 0.05);  // feet under the hips
  // A split stance: one leg forward, one back.
  eval::Naturalness split = figures(still({{"right_hip_y", -0.3}, {"left_hip_y", 0.3}, {"right_ankle_y", 0.3}, {"left_ankle_y", -0.3}}));
  EXPECT_GT(split.stance_width_ratio, 2.5);
  EXPECT_GE(split.stance_width_max_ratio + 1e-9, split.stance_width_ratio);
  // On one leg there is no two-footed stance to measure.
  EXPECT_TRUE(std::isnan(figures(motions().at("one_leg_left")).stance_width_ratio));
}

TEST(Naturalness, TimeAtJointLimits) {
  eval::Naturalness stand = figures(still({}));
  // Standing straight: knees and elbows rest on their 0-degree limits, which do not count.
  EXPECT_EQ(stand.joint_dofs, 28);  // every hinge of humanoid15 is limited
  EXPECT_NEAR(stand.joint_limit_share, 0.0, 1e-6);
  // Knees and elbows bent all the way (150 deg) do.
  eval::Naturalness bent = figures(still({{"right_knee", 2.6}, {"left_knee", 2.6}, {"right_elbow", 2.6}, {"left_elbow", 2.6}}));
  EXPECT_NEAR(bent.joint_limit_share, 4.0 / 28, 1e-6);
  // Arms flung to the end of their range, the trunk and neck at theirs: 6 dofs.
  eval::Naturalness flung = figures(still({{"right_shoulder_x", -2.79}, {"left_shoulder_x", 2.79}, {"right_shoulder_y", 1.04},
                                           {"left_shoulder_y", 1.04}, {"abdomen_y", 1.30}, {"neck_z", 1.22}}));
  EXPECT_NEAR(flung.joint_limit_share, 6.0 / 28, 1e-6);
  // Half the time at the limits: half the share.
  eval::Naturalness half = figures([](double t) {
    Frame f;
    if (std::fmod(t, 1.0) < 0.5) f.q = {{"right_knee", 2.6}, {"left_knee", 2.6}, {"right_elbow", 2.6}, {"left_elbow", 2.6}};
    return f;
  });
  EXPECT_NEAR(half.joint_limit_share, 0.5 * 4.0 / 28, 0.01);
}

TEST(Naturalness, MeanJerk) {
  EXPECT_NEAR(figures(still({})).mean_jerk, 0.0, 1e-3);
  // Constant velocity has no jerk either.
  EXPECT_LT(figures([](double t) { Frame f; f.x = t; return f; }).mean_jerk, 0.5);
  // A flailing arm at 4 Hz.
  eval::Naturalness flail =
      figures([](double t) { Frame f; f.q = {{"right_shoulder_y", -1.5 + 1.2 * std::sin(2 * PI * 4 * t)}}; return f; });
  EXPECT_GT(flail.mean_jerk, 20.0);
}

TEST(Naturalness, SymmetryOnlyForSymmetricInstructions) {
  EXPECT_TRUE(eval::symmetric_instruction("raise both arms above the head"));
  EXPECT_TRUE(eval::symmetric_instruction("bow at a right angle"));
  EXPECT_FALSE(eval::symmetric_instruction("wave the right hand"));
  EXPECT_FALSE(eval::symmetric_instruction("raise the right hand above the shoulder"));
  EXPECT_FALSE(eval::symmetric_instruction("qwerty uiop"));
  eval::NaturalnessInputs in;
  in.symmetric = true;
  eval::Naturalness both = figures(motions().at("arms_up"), 1.0, in);
  ASSERT_TRUE(both.has_symmetry);
  EXPECT_LT(both.symmetry_error_m, 0.005);
  eval::Naturalness one = figures(motions().at("right_hand_up"), 1.0, in);
  EXPECT_GT(one.symmetry_error_m, 0.1);
  EXPECT_FALSE(figures(motions().at("arms_up"), 1.0).has_symmetry);
}

TEST(Naturalness, AssistShareOfWeightTimesHeight) {
  const Humanoid& h = humanoid();
  const double scale = h.m.total_mass * 9.81 * h.m.standing_height;
  ASSERT_GT(scale, 500.0);  // ~64 kg x 9.81 x 1.7 m
  std::vector<float> small(60, static_cast<float>(0.01 * scale)), large(60, 0.0f);
  for (size_t i = 0; i < large.size(); ++i) large[i] = static_cast<float>((i % 2 ? 0.3 : 0.1) * scale);
  eval::NaturalnessInputs in;
  in.assist_torque = &small;
  eval::Naturalness a = figures(still({}), 1.0, in);
  ASSERT_TRUE(a.has_assist);
  EXPECT_NEAR(a.assist_mean_share, 0.01, 1e-6);
  in.assist_torque = &large;
  eval::Naturalness b = figures(still({}), 1.0, in);
  EXPECT_NEAR(b.assist_mean_share, 0.2, 1e-6);
  EXPECT_NEAR(b.assist_max_share, 0.3, 1e-6);
  // Against a given reference instead of the model's m g h.
  in.reference_nm = scale / 2;
  EXPECT_NEAR(figures(still({}), 1.0, in).assist_mean_share, 0.4, 1e-6);
  // No series: no figure.
  eval::Naturalness none = figures(still({}), 1.0);
  EXPECT_FALSE(none.has_assist);
  auto values = eval::naturalness_values(b);
  EXPECT_EQ(values.back().first, "assist_max_share");
  EXPECT_EQ(eval::naturalness_values(none).size(), 5u);
}
