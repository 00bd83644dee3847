// engine/robot: the G1 under PD (stands 60 s, no assist), the legged_gym observation layout,
// the config checks and the TorchScript policy's size checks.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/model/model_error.h"
#include "engine/model/spatial.h"
#include "engine/project/project_file.h"
#include "engine/robot/policy_adapter.h"
#include "engine/robot/policy_rollout.h"
#include "engine/robot/robot_rig.h"
#include "engine/robot/torch_policy.h"

using namespace grove;
using namespace grove::robot;

namespace {

const std::string kRoot = GROVE_SOURCE_DIR;

struct G1 {
  project::Project p;
  model::ModelSpec spec;
  ResolvedRobot rr;
};

G1 load_g1(const std::string& project_name) {
  G1 g;
  g.p = project::load_project(kRoot + "/projects/" + project_name);
  g.spec = load_robot_model(g.p.resolve(g.p.model.path), g.p.robot);
  g.rr = resolve_robot(g.p.robot, g.spec, g.p.sim.physics_hz);
  return g;
}

// deploy_mujoco.py's get_gravity_orientation(quaternion w, x, y, z), verbatim.
model::Vec3 unitree_gravity(const model::Quat& q) {
  const double qw = q[0], qx = q[1], qy = q[2], qz = q[3];
  return {2 * (-qz * qx + qw * qy), -2 * (qz * qy + qw * qx), 1 - 2 * (qw * qw + qz * qz)};
}

}  // namespace

TEST(Robot, G1StandsSixtySecondsUnderPdWithoutAssist) {
  G1 g = load_g1("g1_stand.toml");
  EXPECT_DOUBLE_EQ(g.p.robot.pd_hz, 200.0);  // seed 002
  EXPECT_EQ(g.rr.pd_every, 2);               // held over two 400 Hz physics steps
  EXPECT_DOUBLE_EQ(g.p.robot.policy_hz, 50.0);
  ASSERT_EQ(g.rr.joints.size(), 29u);
  RobotRig rig(g.spec, g.rr, g.p.sim.solver_iterations);
  RolloutOptions o;
  o.seconds = 60.0;
  o.record_hz = 0;
  RolloutResult r = run_rollout(rig, nullptr, nullptr, o);
  const RolloutMetrics& m = r.metrics;
  EXPECT_FALSE(m.fell) << m.fall_reason;
  EXPECT_FALSE(m.diverged);
  EXPECT_NEAR(m.seconds, 60.0, 1e-6);
  EXPECT_GT(m.start_root_height, 0.6);
  EXPECT_GT(m.min_root_height, m.start_root_height - 0.05);  // it does not sag or sink
  EXPECT_LT(m.max_tilt_deg, 10.0);                           // settles leaning ~8 deg forward
  EXPECT_LT(m.distance_m, 0.05);                             // nor creep away
  EXPECT_LT(m.max_joint_error, 0.1);
  EXPECT_EQ(rig.world().ode_faults(), 0);
}

TEST(Robot, MotionPtWalksTheOdeG1) {
  // Unitree's policy through the legged_gym_walk adapter at deploy_mujoco.py's rates: 10 s at
  // 0.5 m/s forward (the 20 s acceptance runs are `grove robot walk`, README).
  G1 g = load_g1("g1_walk.toml");
  RobotRig rig(g.spec, g.rr, g.p.sim.solver_iterations);
  auto ad = make_adapter(g.p.robot.adapter, g.rr);
  auto pol = TorchPolicy::load(g.p.resolve(g.p.robot.policy), ad->obs_dim(), ad->act_dim());
  RolloutOptions o;
  o.seconds = 10.0;
  o.command = {0.5, 0.0, 0.0};
  o.record_hz = 0;
  RolloutResult r = run_rollout(rig, ad.get(), pol.get(), o);
  const RolloutMetrics& m = r.metrics;
  EXPECT_FALSE(m.fell) << m.fall_reason;
  EXPECT_NEAR(m.seconds, 10.0, 1e-6);
  EXPECT_GE(m.mean_forward_speed, 0.35);
  EXPECT_LT(m.mean_forward_speed, 0.65);
  EXPECT_LT(std::fabs(m.heading_drift_deg), 20.0);
  EXPECT_EQ(m.policy_steps, 500);
}

TEST(Robot, WhyItFirstFell) {
  // The README's finding, kept true: without rotor inertia (armature) or with ODE's QuickStep the
  // same policy, rates and observation fall within 3 s; with both fixes it walks.
  auto walk3 = [](void (*edit)(RobotConfig&)) {
    G1 g = load_g1("g1_walk.toml");
    edit(g.p.robot);
    g.rr = resolve_robot(g.p.robot, g.spec, g.p.sim.physics_hz);
    RobotRig rig(g.spec, g.rr, g.p.sim.solver_iterations);
    auto ad = make_adapter(g.p.robot.adapter, g.rr);
    auto pol = TorchPolicy::load(g.p.resolve(g.p.robot.policy), ad->obs_dim(), ad->act_dim());
    RolloutOptions o;
    o.seconds = 3.0;
    o.command = {0.5, 0.0, 0.0};
    o.record_hz = 0;
    return run_rollout(rig, ad.get(), pol.get(), o).metrics.fell;
  };
  EXPECT_FALSE(walk3([](RobotConfig&) {}));
  EXPECT_TRUE(walk3([](RobotConfig& c) { c.armature.clear(); }));
  EXPECT_TRUE(walk3([](RobotConfig& c) { c.solver = "quickstep"; }));
}

TEST(Robot, LeggedGymObservationLayout) {
  G1 g = load_g1("g1_walk.toml");
  RobotRig rig(g.spec, g.rr, g.p.sim.solver_iterations);
  auto ad = make_adapter("legged_gym_walk", g.rr);
  ASSERT_EQ(ad->obs_dim(), 47);
  ASSERT_EQ(ad->act_dim(), 12);
  // Tilt and spin the root, bend the legs, then compare each block with deploy_mujoco.py's formulas.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  model::Quat q = model::qnormalized({1.0, u(rng), u(rng), u(rng)});
  rig.world().set_root_pose({0.1, 0.2, 1.5}, q);
  rig.advance(7);  // a few steps of falling: nonzero velocities, time 7 * 0.002 s
  const RootState root = rig.root();
  std::vector<float> o = ad->observe(rig, {0.5, -0.2, 0.3});
  model::Vec3 gu = unitree_gravity(root.quat);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(o[3 + k], gu[k], 1e-5) << "projected gravity " << k;
    EXPECT_NEAR(o[k], root.angvel_body[k] * 0.25, 1e-5);
  }
  EXPECT_NEAR(o[6], 1.0, 1e-6);
  EXPECT_NEAR(o[7], -0.4, 1e-6);
  EXPECT_NEAR(o[8], 0.075, 1e-6);
  // Body-frame angular velocity: the world one turned by the inverse root rotation.
  model::Vec3 back = model::qrotate(root.quat, root.angvel_body);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[k], root.angvel_world[k], 1e-9);
  const std::vector<double> qj = rig.q(), qdj = rig.qd();
  for (int i = 0; i < 12; ++i) {
    EXPECT_NEAR(o[9 + i], qj[i] - g.rr.q_bar[i], 1e-5);
    EXPECT_NEAR(o[21 + i], qdj[i] * 0.05, 1e-5);
    EXPECT_EQ(o[33 + i], 0.0f);  // no action yet
  }
  const double t = 7 * 0.002, ph = 2 * M_PI * std::fmod(t, 0.8) / 0.8;
  EXPECT_NEAR(o[45], std::sin(ph), 1e-6);
  EXPECT_NEAR(o[46], std::cos(ph), 1e-6);
  // Actions: q_target = a * 0.25 + q_bar on the legs, waist and arms at q_bar; remembered.
  std::vector<float> a(12, 0.0f);
  a[3] = 1.0f;
  std::vector<double> tgt = ad->targets(rig, a);
  ASSERT_EQ(tgt.size(), 29u);
  EXPECT_NEAR(tgt[3], 0.3 + 0.25, 1e-12);
  EXPECT_NEAR(tgt[20], 0.0, 1e-12);
  EXPECT_EQ(ad->observe(rig, {0, 0, 0})[33 + 3], 1.0f);
}

TEST(Robot, ConfigErrorsNameTheKey) {
  G1 g = load_g1("g1_walk.toml");
  RobotConfig c = g.p.robot;
  c.kp.pop_back();
  try {
    resolve_robot(c, g.spec, 500.0);
    FAIL();
  } catch (const RobotError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.kp has 28 values for 29 joints"), std::string::npos) << e.what();
  }
  c = g.p.robot;
  c.joints[0] = "left_hip_pitch";
  EXPECT_THROW(resolve_robot(c, g.spec, 500.0), RobotError);
  c = g.p.robot;
  c.pd_hz = 300.0;  // does not divide 500
  EXPECT_THROW(resolve_robot(c, g.spec, 500.0), RobotError);
  c = g.p.robot;
  c.policy_joints.push_back("nope_joint");
  EXPECT_THROW(resolve_robot(c, g.spec, 500.0), RobotError);
  EXPECT_THROW(make_adapter("mujoco_magic", g.rr), RobotError);
}

TEST(Robot, PolicySizeChecks) {
  const std::string pt = kRoot + "/models/g1/policy/motion.pt";
  auto p = TorchPolicy::load(pt, 47, 12);
  EXPECT_TRUE(p->recurrent());
  EXPECT_NE(p->describe().find("reset_memory"), std::string::npos) << p->describe();
  // The LSTM state lives in the module: the same input twice gives different outputs, and
  // reset() brings back the first one exactly.
  std::vector<float> obs(47, 0.1f);
  std::vector<float> a1 = p->act(obs), a2 = p->act(obs);
  ASSERT_EQ(a1.size(), 12u);
  double diff = 0;
  for (int i = 0; i < 12; ++i) diff += std::fabs(a1[i] - a2[i]);
  EXPECT_GT(diff, 1e-6);
  p->reset();
  std::vector<float> a3 = p->act(obs);
  for (int i = 0; i < 12; ++i) EXPECT_EQ(a1[i], a3[i]);
  // Wrong sizes: clear errors naming the file and both sizes.
  try {
    TorchPolicy::load(pt, 48, 12);
    FAIL();
  } catch (const PolicyError& e) {
    std::string w = e.what();
    EXPECT_NE(w.find("motion.pt"), std::string::npos) << w;
    EXPECT_NE(w.find("48 observations"), std::string::npos) << w;
    EXPECT_NE(w.find("takes 47 inputs"), std::string::npos) << w;
  }
  try {
    TorchPolicy::load(pt, 47, 29);
    FAIL();
  } catch (const PolicyError& e) {
    EXPECT_NE(std::string(e.what()).find("returns 12 actions"), std::string::npos) << e.what();
  }
  EXPECT_THROW(TorchPolicy::load(kRoot + "/models/g1/g1_29dof.urdf", 47, 12), PolicyError);
  EXPECT_THROW(TorchPolicy::load(kRoot + "/models/g1/policy/none.pt", 47, 12), PolicyError);
}
