// projects/bow.toml as a user runs it (assist off, MPC): the humanoid bows at 90 +/- 15
// degrees with both feet on the floor for at least a second without falling, feet at about
// hip width (issue 12: "bows at 90 +/- 15 degrees while standing, feet no wider than 1.5x
// hip width, with the assist off"). Without the key pose the sampler bowed for under a
// second and then fell or stood back up.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <unistd.h>

#include "engine/model/body_state.h"
#include "engine/model/kinematics.h"
#include "engine/model/model_loader.h"
#include "engine/plan/key_pose.h"
#include "engine/plan/predictive_sampler.h"
#include "engine/project/project_file.h"
#include "engine/project/reward_setup.h"
#include "engine/reward/combined_reward.h"
#include "engine/reward/posture_reward.h"
#include "engine/project/run_pipeline.h"
#include "tests/engine/project/find_check.h"
#include "tests/temp_cleanup.h"

namespace grove::project {
namespace {

namespace fs = std::filesystem;

using testing::find_check;

// The key pose the planner plans toward: searched kinematically from the project's own
// reward (the offline author's bow plus the posture layer), it is a bow with the hips back
// over the feet. A search too small for the many joints a bow moves together (48 x 30)
// returned a standing pose with the arms forward, and the planner had nowhere to go.
TEST(BowMotion, TheKeyPoseOfTheBowRewardIsABowOverTheFeet) {
  const Project p = load_project(std::string(GROVE_SOURCE_DIR) + "/projects/bow.toml");
  const auto spec = std::make_shared<model::ModelSpec>(model::load_model(p.resolve(p.model.path)));
  RunReward rr = setup_reward(p, *spec, "", nullptr);
  const auto ranges = plan::position_target_ranges(*spec);
  const std::vector<int> dofs = plan::actuator_dof_indices(*spec);
  const std::vector<double> q0 = model::default_dof_positions(*spec);
  std::vector<double> home;
  for (int d : dofs) home.push_back(q0[static_cast<size_t>(d)]);
  plan::KeyPoseOptions ko;
  ko.seed = static_cast<uint64_t>(p.sim.seed);
  const plan::SkillKeyPoses found = plan::search_skill_key_poses(*spec, *rr.combined, {}, dofs, ranges, home, {0.25}, ko);
  ASSERT_EQ(found.skill.size(), 1u);
  const plan::KeyPose& kp = found.skill[0].second;
  ASSERT_EQ(kp.targets.size(), home.size()) << "a bow beats standing";
  env::StepBatch b;
  plan::pose_batch(*spec, dofs, {kp.targets}, {{kp.roll, kp.pitch}}, 0.25, &b);
  const model::BodyStateView s(b.body_states.data(), b.bodies);
  const int torso = spec->body_index("torso"), head = spec->body_index("head");
  const int lf = spec->body_index("left_foot"), rf = spec->body_index("right_foot");
  const double tilt = std::atan2(s.body(head)[0] - s.body(torso)[0], s.body(head)[2] - s.body(torso)[2]);
  EXPECT_NEAR(tilt * 180 / M_PI, 90.0, 15.0) << "the spine (torso -> head) horizontal, forward";
  // Both feet down: one on the floor, the other within the stance term's 2 cm of it.
  EXPECT_TRUE(b.contacts[static_cast<size_t>(lf)] > 0.5f || b.contacts[static_cast<size_t>(rf)] > 0.5f);
  EXPECT_LT(std::abs(s.body(lf)[2] - s.body(rf)[2]), 0.03);
  auto posture = reward::make_posture_reward(*spec, p.task.instruction);
  ASSERT_NE(posture, nullptr);
  const reward::PostureFigures f = reward::posture_figures(posture->model(), b, 0, posture->support_foot());
  EXPECT_LT(f.capture_distance, 0.08) << "the weight over the feet (the hips back)";
}

TEST(BowMotion, BowsAtARightAngleOnBothFeetWithoutTheAssist) {
  const Project p = load_project(std::string(GROVE_SOURCE_DIR) + "/projects/bow.toml");
  ASSERT_FALSE(p.assist.upright);
  ASSERT_EQ(p.solver.name, "mpc");
  RunOptions o;
  const fs::path root = fs::temp_directory_path() / ("grove_bow_motion_" + std::to_string(::getpid()));
  grove::test::TempCleanup::remove_at_exit(root);
  o.runs_root = root.string();
  const RunResult r = run_project(p, o);
  const eval::SkillCheck* no_fall = find_check(r.checks, "no_fall");
  const eval::SkillCheck* bend = find_check(r.checks, "bend_forward");
  ASSERT_NE(no_fall, nullptr);
  ASSERT_NE(bend, nullptr);
  EXPECT_TRUE(no_fall->passed) << no_fall->detail;
  EXPECT_TRUE(bend->passed) << bend->detail;
  ASSERT_TRUE(r.has_naturalness);
  EXPECT_LE(r.naturalness.stance_width_ratio, 1.5) << "feet at about hip width, not a split stance";
  EXPECT_TRUE(r.assist_torque.empty()) << "no assist";
}

}  // namespace
}  // namespace grove::project
