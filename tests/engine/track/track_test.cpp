// engine/track: the tracking env (observation size, Table 8 terms, reference state
// initialisation, randomisation), the rollout/success measure, the dataset format and the
// library loader's errors. A standing clip recorded on the rig is the reference.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "engine/project/track_section.h"
#include "engine/robot/keyframe_clip.h"
#include "engine/sim/world_push.h"
#include "engine/track/dataset_writer.h"
#include "engine/track/track_env.h"
#include "engine/track/track_rollout.h"
#include "engine/track/track_train.h"

using namespace grove;
using namespace grove::track;

namespace {

const std::string kRoot = GROVE_SOURCE_DIR;
namespace fs = std::filesystem;

struct Fixture {
  project::Project p;
  track::TrackConfig track;
  std::shared_ptr<model::ModelSpec> spec;
  robot::ResolvedRobot rr;
  std::string dir;
};

// The G1 of g1_track.toml and a 1.5 s clip of it raising the left arm, written to a folder.
Fixture make_fixture(const std::string& name) {
  Fixture f;
  {
    auto tp = project::load_track_project(kRoot + "/projects/g1_track.toml");
    f.p = tp.project;
    f.track = tp.track;
  }
  f.spec = std::make_shared<model::ModelSpec>(robot::load_robot_model(f.p.resolve(f.p.model.path), f.p.robot));
  f.rr = robot::resolve_robot(f.p.robot, *f.spec, f.p.sim.physics_hz);
  f.dir = ::testing::TempDir() + "/track_" + name;
  fs::remove_all(f.dir);
  fs::create_directories(f.dir);
  robot::RobotRig rig(*f.spec, f.rr, f.p.sim.solver_iterations);
  std::vector<double> pose = f.rr.q_bar;
  pose[std::find(f.rr.joints.begin(), f.rr.joints.end(), "left_shoulder_roll_joint") - f.rr.joints.begin()] = 1.0;
  auto k = robot::record_keyframe_clip(rig, robot::ramp_hold_return(f.rr.q_bar, pose, 0.5, 0.5, 50.0), "test", 0.3);
  EXPECT_FALSE(k.fell) << k.why;
  k.clip.descriptions = {"raise the left arm", "lift the left arm", "put the left arm out"};
  robot::write_clip(k.clip, f.dir + "/arm.clip.json");
  return f;
}

}  // namespace

TEST(Track, EnvObservesStepsAndRewardsTheTable8Terms) {
  Fixture f = make_fixture("env");
  TrackSetup s = make_setup(f.spec, f.rr, f.p.sim.solver_iterations, f.track, f.dir);
  ASSERT_EQ(s.library->size(), 1u);
  TrackEnv env(s.spec, s.robot, s.solver_iterations, s.library, s.config, 0);
  EXPECT_EQ(env.obs_dim(), TrackEnv::kObsDim);
  EXPECT_EQ(env.act_dim(), 29);
  std::vector<float> o = env.start_clip(0, 0, 7);
  ASSERT_EQ((int)o.size(), TrackEnv::kObsDim);
  // Reference state initialisation: the robot starts at the clip's first frame.
  EXPECT_LT(env.errors().keypoint_m, 0.02);
  EXPECT_LT(env.errors().root_m, 0.02);
  env::StepResult r = env.step(std::vector<float>(29, 0.0f));
  std::vector<std::string> names;
  for (const auto& t : r.info.terms) names.push_back(t.first);
  EXPECT_EQ(names, (std::vector<std::string>{"root_pos", "root_rot", "dof_pos", "dof_vel", "keypoint_pos", "keypoint_vel",
                                              "action_rate", "dof_limit", "undesired_contacts"}));
  for (const auto& t : r.info.terms) EXPECT_TRUE(std::isfinite(t.second));
  EXPECT_GT(r.reward, 2.0f);  // close to the reference: most of the 5.0 of the task terms
  for (float x : r.obs) EXPECT_TRUE(std::isfinite(x));
  // A wrong action count is refused; NaN actions are sanitised and counted.
  EXPECT_THROW(env.step(std::vector<float>(3, 0.0f)), std::invalid_argument);
  std::vector<float> bad(29, 0.0f);
  bad[4] = NAN;
  EXPECT_EQ(env.step(bad).info.sanitized_actions, 1);
}

TEST(Track, RolloutOutcomeIsConsistentAndTheResidualBaseIsTheRecordedTarget) {
  Fixture f = make_fixture("rollout");
  TrackConfig cfg = f.track;
  TrackSetup s = make_setup(f.spec, f.rr, f.p.sim.solver_iterations, cfg, f.dir);
  TrackEnv env(s.spec, s.robot, s.solver_iterations, s.library, s.config, 0);
  RolloutTrace t;
  ClipOutcome o = run_clip(env, nullptr, 0, 3, cfg.success_keypoint_m, &t, 5);
  EXPECT_FALSE(o.ended.empty());
  EXPECT_EQ((int)t.rows.size(), o.frames);
  ASSERT_GT(o.frames, 10);
  EXPECT_EQ((int)t.rows[0].size(), kDatasetRowWidth);
  if (o.success) {
    EXPECT_EQ(o.ended, "clip end");
  }
  if (o.ended == "clip end") {
    EXPECT_EQ(o.frames, o.clip_frames - 1);
  }
  // Zero actions: eq. 10 ("default") targets q_bar, the residual base the next frame's recorded
  // PD target, both up to Table 7's default-joint offset (0.01 rad).
  ASSERT_EQ(cfg.action_base, "target");
  TrackConfig c2 = cfg;
  c2.action_base = "default";
  TrackEnv env2(s.spec, s.robot, s.solver_iterations, s.library, c2, 0);
  for (TrackEnv* e : {&env, &env2}) {
    e->start_clip(0, 20, 5);
    e->step(std::vector<float>(29, 0.0f));
    const auto& target = e->last_q_target();
    const auto& ref = (*s.library)[0].frames[21].q_target;
    for (int i = 0; i < 29; ++i) {
      const double base = e == &env ? ref[i] : s.robot.q_bar[i];
      EXPECT_NEAR(target[i], base, 0.0101) << i;
    }
  }
  // The arm joint differs between the two (the clip raises it by up to 1 rad).
  const int arm = (int)(std::find(s.robot.joints.begin(), s.robot.joints.end(), "left_shoulder_roll_joint") - s.robot.joints.begin());
  EXPECT_GT(env.last_q_target()[arm] - env2.last_q_target()[arm], 0.2);
}

// The recorded targets are what held the pose: replaying them open-loop (zero residual, no
// randomisation) follows the clip closely; PD toward the reached angles sags under the arm's
// weight (the shoulder's steady-state error is what carried it).
TEST(Track, ZeroResidualOnTheRecordedTargetsReplaysTheClipAndTheReachedAnglesSag) {
  Fixture f = make_fixture("replay");
  TrackConfig cfg = f.track;
  cfg.randomize = false;
  TrackSetup s = make_setup(f.spec, f.rr, f.p.sim.solver_iterations, cfg, f.dir);
  ASSERT_TRUE((*s.library)[0].targets_recorded);
  ASSERT_FALSE((*s.library)[0].targets_converted);  // recorded on this very rig
  TrackEnv env(s.spec, s.robot, s.solver_iterations, s.library, cfg, 0);
  const ClipOutcome on_target = run_clip(env, nullptr, 0, 1, cfg.success_keypoint_m);
  cfg.action_base = "reference";
  TrackEnv env_ref(s.spec, s.robot, s.solver_iterations, s.library, cfg, 0);
  const ClipOutcome on_reached = run_clip(env_ref, nullptr, 0, 1, cfg.success_keypoint_m);
  EXPECT_TRUE(on_target.success) << on_target.ended;
  EXPECT_LT(on_target.mean_dof_rms, 0.01);
  EXPECT_LT(on_target.mean_keypoint_m, 0.01);
  EXPECT_GT(on_reached.mean_dof_rms, 2 * on_target.mean_dof_rms);
}

// A clip recorded with other gains (the walker's ankle pitch 40 / 2 against the tracking rig's
// 800 / 10): its targets are re-expressed to give the same PD torque at the recorded state.
TEST(Track, TargetsRecordedWithOtherGainsKeepTheirTorqueOnTheRig) {
  Fixture f = make_fixture("gains");
  robot::MotionClip c = robot::read_clip(f.dir + "/arm.clip.json", 29);
  const int ank = (int)(std::find(c.joint_names.begin(), c.joint_names.end(), "left_ankle_pitch_joint") - c.joint_names.begin());
  ASSERT_EQ(c.pd_kp, f.rr.kp);
  c.pd_kp[ank] = 40, c.pd_kd[ank] = 2;
  for (int fr = 0; fr < c.frames(); ++fr) c.q_target[fr][ank] = c.q[fr][ank] - 0.3, c.qd[fr][ank] = 0.5;
  const Reference r = make_reference(c, "x.clip.json", f.rr.joints, f.rr.kp, f.rr.kd);
  EXPECT_TRUE(r.targets_converted);
  const int i = (int)(std::find(f.rr.joints.begin(), f.rr.joints.end(), "left_ankle_pitch_joint") - f.rr.joints.begin());
  for (int fr : {0, 10, c.frames() - 1}) {
    const double q = 0.5 * (c.q[std::max(0, fr - 1)][ank] + c.q[fr][ank]), qd = 0.5;
    const double tau_recorded = 40 * (c.q_target[fr][ank] - q) - 2 * qd;
    const double tau_rig = f.rr.kp[i] * (r.frames[fr].q_target[i] - q) - f.rr.kd[i] * qd;
    EXPECT_NEAR(tau_rig, tau_recorded, 1e-9) << fr;
  }
  // Joints with the rig's gains keep their targets as recorded.
  const int arm = (int)(std::find(f.rr.joints.begin(), f.rr.joints.end(), "left_shoulder_roll_joint") - f.rr.joints.begin());
  const int mid = c.frames() / 2;
  EXPECT_DOUBLE_EQ(r.frames[mid].q_target[arm], c.q_target[mid][arm]);
  // Without the rig's gains nothing is converted.
  EXPECT_FALSE(make_reference(c, "x.clip.json", f.rr.joints).targets_converted);
}

TEST(Track, DatasetKeepsSuccessesInTheDocumentedLayout) {
  Fixture f = make_fixture("dataset");
  TrackSetup s = make_setup(f.spec, f.rr, f.p.sim.solver_iterations, f.track, f.dir);
  TrackEnv env(s.spec, s.robot, s.solver_iterations, s.library, s.config, 0);
  env.set_action_noise(0.02);
  const std::string out = f.dir + "/dataset";
  DatasetWriter w(out, env, 50.0);
  RolloutTrace t;
  ClipOutcome o = run_clip(env, nullptr, 0, 11, 0.10, &t);
  w.add((*s.library)[0], 0, 11, o, t);
  ClipOutcome fail = o;
  fail.success = false;
  w.add((*s.library)[0], 1, 12, fail, t);
  w.note_clip(true);
  DatasetSummary sum = w.finish({});
  EXPECT_EQ(sum.rollouts, 2);
  EXPECT_EQ(sum.successes, o.success ? 1 : 0);
  nlohmann::json j = nlohmann::json::parse(std::ifstream(out + "/index.json"));
  EXPECT_EQ(j["format"], "grove-language-action");
  EXPECT_EQ(j["row_width"], kDatasetRowWidth);
  ASSERT_EQ(j["episodes"].size(), o.success ? 1u : 0u);
  if (o.success) {
    const auto& e = j["episodes"][0];
    EXPECT_EQ(e["descriptions"].size(), 3u);
    EXPECT_EQ(fs::file_size(out + "/" + e["file"].get<std::string>()), (size_t)t.rows.size() * kDatasetRowWidth * 4);
  }
  // The action column is eq. 10's: q_target = action * alpha + q_bar.
  const auto& row = t.rows[3];
  for (int i = 0; i < 29; ++i) EXPECT_NEAR(row[103 + i], row[74 + i] * s.robot.config.action_scale + s.robot.q_bar[i], 1e-5);
}

TEST(Track, LibraryErrorsNameTheFile) {
  Fixture f = make_fixture("errors");
  EXPECT_THROW(make_setup(f.spec, f.rr, 20, f.track, f.dir + "/nowhere"), robot::ClipError);
  std::ofstream(f.dir + "/bad.clip.json") << "{\"format\": \"grove-motion-clip\", \"version\": 1}";
  try {
    make_setup(f.spec, f.rr, 20, f.track, f.dir);
    FAIL() << "a bad clip was accepted";
  } catch (const robot::ClipError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.clip.json"), std::string::npos) << e.what();
  }
  TrackConfig c = f.track;
  c.action_base = "sideways";
  fs::remove(f.dir + "/bad.clip.json");
  EXPECT_THROW(make_setup(f.spec, f.rr, 20, c, f.dir), std::invalid_argument);
}

// Reference state initialisation moves: the joints start with the clip's velocities (a walker
// clip starts mid-stride), from the poses of the start frame and the next one.
TEST(Track, StartStateCarriesTheReferenceJointVelocities) {
  Fixture f = make_fixture("start_velocity");
  TrackConfig cfg = f.track;
  cfg.randomize = false;
  TrackSetup s = make_setup(f.spec, f.rr, f.p.sim.solver_iterations, cfg, f.dir);
  TrackEnv env(s.spec, s.robot, s.solver_iterations, s.library, cfg, 0);
  const int arm = (int)(std::find(s.robot.joints.begin(), s.robot.joints.end(), "left_shoulder_roll_joint") - s.robot.joints.begin());
  const auto& frames = (*s.library)[0].frames;
  int fr = 0;  // the frame where the arm rises fastest
  for (int k = 0; k + 1 < (int)frames.size(); ++k)
    if (std::fabs(frames[k].qd[arm]) > std::fabs(frames[fr].qd[arm])) fr = k;
  ASSERT_GT(std::fabs(frames[fr].qd[arm]), 0.5);
  env.start_clip(0, fr, 1);
  const double expect = (frames[fr + 1].q[arm] - frames[fr].q[arm]) * (*s.library)[0].fps;
  EXPECT_NEAR(env.rig().qd()[arm], expect, 0.05 * std::fabs(expect));
}

TEST(Track, PushChangesEveryBodysVelocityRigidly) {
  Fixture f = make_fixture("push");
  robot::RobotRig rig(*f.spec, f.rr, 20);
  sim::World& w = rig.world();
  const auto before = w.body_states();
  sim::push_world(w, {0.5, -0.2, 0.1}, {0, 0, 0.7});
  const auto after = w.body_states();
  // Root: +dv exactly; angular velocity +dw on every body.
  EXPECT_NEAR(after[model::body_state::kLinVel] - before[model::body_state::kLinVel], 0.5, 1e-5);
  for (int b = 0; b < w.body_count(); ++b)
    EXPECT_NEAR(after[model::body_index(b) + model::body_state::kAngVel + 2] - before[model::body_index(b) + model::body_state::kAngVel + 2], 0.7, 1e-5);
  sim::push_world(w, {NAN, 0, 0}, {0, 0, 0});  // ignored
  EXPECT_EQ(w.body_states()[model::body_state::kLinVel], after[model::body_state::kLinVel]);
}

TEST(Track, TrackSectionReadsBesideTheProjectAndRefusesUnknownKeys) {
  auto tp = project::load_track_project(kRoot + "/projects/g1_track.toml");
  EXPECT_EQ(tp.track.experts, 12);
  EXPECT_EQ(tp.track.ppo.net.hidden, (std::vector<int>{512, 256, 128}));
  EXPECT_DOUBLE_EQ(tp.track.ppo.kl_threshold, 0.01);
  EXPECT_EQ(tp.project.name, "g1_track");
  const std::string f = ::testing::TempDir() + "/bad_track.toml";
  std::ofstream(f) << "schema = 1\nname = \"x\"\n[track]\nnum_envs = 4\nbogus = 1\n";
  try {
    project::load_track_project(f);
    FAIL() << "unknown key accepted";
  } catch (const project::ProjectError& e) {
    EXPECT_NE(std::string(e.what()).find("track.bogus"), std::string::npos) << e.what();
  }
  std::ofstream(f) << "schema = 1\nname = \"x\"\n[track]\nnum_envs = 4\n[track.ppo.net]\nhidden = [8]\n[sim]\nbogus = 2\n";
  try {
    project::load_track_project(f);
    FAIL() << "unknown sim key accepted";
  } catch (const project::ProjectError& e) {
    EXPECT_NE(std::string(e.what()).find(":8"), std::string::npos) << "line numbers kept: " << e.what();
  }
}
