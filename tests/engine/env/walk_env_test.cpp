// WalkEnv (seed 001 Task 2), its pose library file and the Task 2.C checks.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "engine/env/pose_library.h"
#include "engine/env/task_registry.h"
#include "engine/env/walk_checks.h"
#include "engine/env/walk_env.h"
#include "engine/model/body_state.h"
#include "engine/model/model_loader.h"
#include "engine/model/spatial.h"
#include "tests/engine/sim/sim_test_util.h"

namespace grove::env {
namespace {

namespace fs = std::filesystem;
using sim::testing::OdeMessagesFail;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::shared_ptr<const model::ModelSpec> walker() {
  static auto spec = std::make_shared<const model::ModelSpec>(model::load_model(resolve_model_path("models/walker16.xml")));
  return spec;
}

WalkConfig fast_config() {
  WalkConfig c;
  c.physics_hz = 120.0;
  return c;
}

int index_of(const WalkEnv& e, const std::string& name) {
  for (const WalkJoint& w : e.joints())
    if (w.name == name) return w.t;
  return -1;
}

// A crouch with the right knee past its limit (raw 170 deg, knee range 0..150).
LibraryPose crouch() {
  LibraryPose p;
  p.source = "crouch";
  p.theta.assign(16, 0.0);
  p.theta[0] = 170 * kDeg;  // right_knee
  p.theta[1] = 90 * kDeg;   // left_knee
  p.theta[2] = 45 * kDeg;   // right_hip_pitch
  p.theta[3] = 45 * kDeg;   // left_hip_pitch
  p.theta_raw = p.theta;
  p.present.assign(16, true);
  return p;
}

TEST(WalkEnv, JointMapErrorsNameTheJoint) {
  OdeMessagesFail guard;
  WalkConfig c = fast_config();
  c.joint_map[3] = "left_hip_pitchh";
  try {
    WalkEnv e(walker(), c);
    FAIL() << "no error";
  } catch (const std::invalid_argument& x) {
    EXPECT_NE(std::string(x.what()).find("index 3"), std::string::npos) << x.what();
    EXPECT_NE(std::string(x.what()).find("left_hip_pitchh"), std::string::npos) << x.what();
  }
  c = fast_config();
  c.joint_map[5] = c.joint_map[4];
  EXPECT_THROW(WalkEnv(walker(), c), std::invalid_argument);
  c = fast_config();
  c.joint_map[0] = "root";  // the free joint
  EXPECT_THROW(WalkEnv(walker(), c), std::invalid_argument);
}

TEST(WalkEnv, SpacesBoundsAndTargets) {
  OdeMessagesFail guard;
  WalkEnv e(walker(), fast_config());
  EXPECT_EQ(e.act_dim(), 16);
  EXPECT_EQ(e.obs_dim(), 2 * 16 + 9);
  for (const WalkJoint& w : e.joints()) {
    EXPECT_TRUE(w.limited) << w.name;
    EXPECT_NEAR(w.dmax, std::min(0.6, 0.5 * (w.hi - w.lo)), 1e-12) << w.name;
    EXPECT_LE(w.max_torque, 200.0) << w.name;  // the seed's torque bound over walker16's 300 N m legs
    EXPECT_GT(w.max_torque, 0.0) << w.name;
  }
  e.reset_to_pose(-1);
  std::vector<float> a(16, 0.0f);
  const int knee = index_of(e, "right_knee");
  a[knee] = -1.0f;  // below the knee's 0 limit: clamped
  EXPECT_DOUBLE_EQ(e.targets(a)[knee], 0.0);
  a[knee] = 0.5f;
  EXPECT_NEAR(e.targets(a)[knee], 0.3, 1e-9);
  a[knee] = std::nanf("");
  EXPECT_DOUBLE_EQ(e.targets(a)[knee], 0.0);
}

TEST(WalkEnv, LibraryResetClampsAndStandsOnTheFloor) {
  OdeMessagesFail guard;
  WalkConfig c = fast_config();
  c.poses = {crouch()};
  WalkEnv e(walker(), c);
  e.reset_to_pose(0);
  const WalkReset& r = e.last_reset();
  EXPECT_TRUE(r.clamped[0]);
  EXPECT_NEAR(r.applied[0], 150 * kDeg, 1e-9);
  EXPECT_FALSE(r.clamped[1]);
  const std::vector<double> q = e.world().dof_positions();
  for (const WalkJoint& w : e.joints()) EXPECT_NEAR(q[w.dof], r.applied[w.t], 1e-6) << w.name;
  // The crouched body is lowered to the floor, not left at the standing height.
  EXPECT_LT(r.root_height, 0.9);
  // A seeded reset draws from the library.
  Info info;
  e.reset(7, {}, &info);
  EXPECT_EQ(e.last_reset().pose_index, 0);
  WalkConfig bad = fast_config();
  bad.poses = {crouch()};
  bad.poses[0].theta.resize(3);
  EXPECT_THROW(WalkEnv(walker(), bad), std::invalid_argument);
  EXPECT_THROW(e.reset_to_pose(1), std::out_of_range);
}

TEST(WalkEnv, StepInfoRewardTerminationTruncation) {
  OdeMessagesFail guard;
  WalkConfig c = fast_config();
  c.max_steps = 40;
  WalkEnv e(walker(), c);
  e.reset_to_pose(-1);
  StepResult r;
  for (int k = 0; k < 40; ++k) r = e.step(std::vector<float>(16, 0.0f));
  EXPECT_FALSE(r.terminated);
  EXPECT_TRUE(r.truncated);
  EXPECT_EQ(e.last_info().step_count, 40);
  ASSERT_EQ(e.last_info().foot_contacts.size(), 2u);
  EXPECT_TRUE(e.last_info().feet_contact);
  EXPECT_GT(e.last_info().upright_score, 0.99f);
  float sum = 0;
  for (const auto& t : r.info.terms) sum += t.second;
  EXPECT_NEAR(r.reward, sum, 1e-5);
  EXPECT_NEAR(r.info.terms[4].second, c.w_alive, 1e-6);  // alive while standing

  // Tip the character over: it terminates on roll with the penalty.
  e.reset_to_pose(-1);
  model::Quat tilt = model::qaxisangle({1, 0, 0}, 1.4);
  std::vector<float> s = e.world().body_states();
  e.world().set_root_pose({s[0], s[1], 1.2}, tilt);
  r = e.step(std::vector<float>(16, 0.0f));
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(e.last_info().termination, "roll");
  EXPECT_LT(r.reward, -c.termination_penalty + 1.0f);
}

TEST(WalkEnv, SeedChecksOnTheNeutralPose) {
  OdeMessagesFail guard;
  WalkEnv e(walker(), fast_config());
  WalkCheckOptions o;
  o.hold_steps = 150;
  WalkStartReport rep = run_walk_checks(e, -1, o);
  ASSERT_EQ(rep.checks.size(), 2u + 16u);
  for (const WalkCheck& c : rep.checks) EXPECT_TRUE(c.pass) << c.name << ": " << c.detail;
  EXPECT_EQ(rep.hold_frames, 151);
  const std::string map = walk_mapping_report(e);
  EXPECT_NE(map.find("right_shoulder_roll"), std::string::npos);
  EXPECT_NE(map.find("right_foot, left_foot"), std::string::npos);
}

TEST(WalkEnv, SaveLoadContinuesIdentically) {
  OdeMessagesFail guard;
  WalkConfig c = fast_config();
  c.poses = {crouch()};
  WalkEnv a(walker(), c), b(walker(), c);
  a.reset(3, {}, nullptr);
  std::vector<float> act(16, 0.3f);
  for (int k = 0; k < 5; ++k) a.step(act);
  b.load_state(a.save_state());
  for (int k = 0; k < 5; ++k) {
    StepResult ra = a.step(act), rb = b.step(act);
    ASSERT_EQ(ra.obs, rb.obs);
    ASSERT_EQ(ra.reward, rb.reward);
  }
  EXPECT_THROW(b.load_state("garbage"), std::runtime_error);
}

TEST(PoseLibrary, RoundTripAndErrorsNameTheKey) {
  const fs::path dir = fs::temp_directory_path() / ("grove_poselib_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  PoseLibrary lib;
  lib.model = "walker16";
  lib.joint_map = seed_walk_joint_map();
  lib.poses = {crouch()};
  write_pose_library(lib, (dir / "lib.json").string());
  PoseLibrary back = read_pose_library((dir / "lib.json").string());
  EXPECT_EQ(back.joint_map, lib.joint_map);
  ASSERT_EQ(back.poses.size(), 1u);
  EXPECT_EQ(back.poses[0].theta, lib.poses[0].theta);
  EXPECT_FALSE(fs::exists(dir / "lib.json.tmp"));

  auto error_of = [&](const std::string& text) {
    std::ofstream(dir / "bad.json") << text;
    try {
      read_pose_library((dir / "bad.json").string());
    } catch (const PoseLibraryError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("{").find("not JSON"), std::string::npos);
  EXPECT_NE(error_of("{\"format\":\"x\"}").find("'format'"), std::string::npos);
  EXPECT_NE(error_of("{\"format\":\"grove.pose_library\",\"version\":1,\"joint_map\":[\"a\",\"b\"],"
                     "\"poses\":[{\"theta\":[1]}]}")
                .find("poses[0].theta"),
            std::string::npos);
  EXPECT_NE(error_of("").find("bad.json"), std::string::npos);
  EXPECT_THROW(read_pose_library((dir / "missing.json").string()), PoseLibraryError);

  // The task factory reads it and rejects a library of another joint map, naming the key.
  TaskConfig tc;
  tc.task = "walk";
  tc.pose_library = (dir / "lib.json").string();
  auto env = make_task(tc);
  EXPECT_EQ(env->act_dim(), 16);
  lib.joint_map[0] = "right_knee_x";
  write_pose_library(lib, (dir / "other.json").string());
  tc.pose_library = (dir / "other.json").string();
  try {
    make_task(tc);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("joint_map"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace grove::env
