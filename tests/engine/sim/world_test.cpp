// World: construction, joint mapping, PD, damping, limits, contacts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "engine/sim/world.h"
#include "tests/engine/sim/sim_test_util.h"
#include "tests/engine/sim/spec_builders.h"

namespace grove::sim {
namespace {

using testing::OdeMessagesFail;

const char* kModels[] = {"humanoid15.xml", "ant.xml", "quadruped.xml", "cartpole.xml"};

TEST(World, BuildsEveryModel) {
  OdeMessagesFail guard;
  for (const char* name : kModels) {
    SCOPED_TRACE(name);
    auto spec = testing::load(name);
    World w(spec);
    EXPECT_EQ(w.body_count(), (int)spec->bodies.size());
    EXPECT_EQ(w.actuator_count(), (int)spec->actuators.size());
    for (int i = 0; i < 50; ++i) ASSERT_EQ(w.step(), Status::Ok) << w.last_warning();
  }
}

TEST(World, Humanoid15Layout) {
  auto spec = testing::load("humanoid15.xml");
  World w(spec);
  const char* order[] = {"pelvis", "torso", "head", "right_upper_arm", "right_lower_arm",
                         "right_hand", "left_upper_arm", "left_lower_arm", "left_hand",
                         "right_thigh", "right_shin", "right_foot", "left_thigh",
                         "left_shin", "left_foot"};
  ASSERT_EQ(w.body_count(), 15);
  for (int b = 0; b < 15; ++b) EXPECT_EQ(spec->bodies[b].name, order[b]);
  EXPECT_EQ(w.dof_count(), 28);
  EXPECT_EQ(w.actuator_count(), 28);
  EXPECT_NEAR(spec->total_mass(), 68.1, 1.0);
}

// set_dof_positions -> dof_positions round trip for every joint mapping.
TEST(World, JointCoordinatesRoundTrip) {
  OdeMessagesFail guard;
  for (int n = 1; n <= 3; ++n)
    for (bool base : {true, false}) {
      SCOPED_TRACE("hinges " + std::to_string(n) + (base ? " with base" : " from world"));
      World w(testing::pendulum(n, 0.0, false, base));
      std::vector<double> q{0.3, -0.2, 0.4};
      q.resize(n);
      w.set_dof_positions(q);
      auto r = w.dof_positions();
      for (int k = 0; k < n; ++k) EXPECT_NEAR(r[k], q[k], 1e-9);
    }
  auto spec = testing::load("humanoid15.xml");
  World w(spec);
  std::vector<double> q(w.dof_count());
  for (int i = 0; i < w.dof_count(); ++i) {
    const auto& j = spec->joints[spec->actuators[i].joint];
    q[i] = j.range_lo + (j.range_hi - j.range_lo) * (0.3 + 0.4 * std::fabs(std::sin(i + 1.0)));
  }
  w.set_dof_positions(q);
  auto r = w.dof_positions();
  for (int i = 0; i < w.dof_count(); ++i) EXPECT_NEAR(r[i], q[i], 1e-9) << i;
}

// A torque about +y makes the y dof move positively whatever the mapping; damping is
// implicit and matches exp(-d t / I).
TEST(World, DampingAndTorqueSigns) {
  OdeMessagesFail guard;
  for (int n = 1; n <= 3; ++n)
    for (bool base : {true, false}) {
      SCOPED_TRACE("hinges " + std::to_string(n) + (base ? " with base" : " from world"));
      auto spec = std::make_shared<model::ModelSpec>(*testing::pendulum(n, 0.5, false, base));
      // the y hinge is the only hinge when n == 1
      if (n == 1) spec->joints[0].axis = {0, 1, 0};
      World w(spec);
      const int bob = w.body_count() - 1;
      const int ydof = n >= 2 ? 1 : 0;
      w.set_body_torque(bob, {0, 10.0, 0});
      w.step();
      w.clear_external();
      double w0 = w.dof_velocities()[ydof];
      EXPECT_GT(w0, 0.0);
      for (int i = 0; i < 200; ++i) w.step();
      double w1 = w.dof_velocities()[ydof];
      const double I = 0.4 * 1.0 * 0.01 + 0.25;  // sphere about its centre + m d^2
      EXPECT_NEAR(w1 / w0, std::exp(-0.5 * 1.0 / I), 0.01);
    }
}

TEST(World, PdTorqueIsClampedToTheLimit) {
  auto s = std::make_shared<model::ModelSpec>(*testing::pendulum(1, 0.0, false));
  s->joints[0].axis = {0, 1, 0};
  testing::add_pd(*s, 0, 1000.0, 1.0, 7.5);
  World w(s);
  w.set_controls({1.0}, ControlMode::Position);
  w.step();
  ASSERT_EQ(w.applied_torques().size(), 1u);
  EXPECT_DOUBLE_EQ(w.applied_torques()[0], 7.5);
  w.set_controls({-1.0}, ControlMode::Position);
  w.step();
  EXPECT_DOUBLE_EQ(w.applied_torques()[0], -7.5);
  // Small error: unclamped, exactly kp (q* - q) - kd qd.
  w.reset();
  w.set_controls({0.001}, ControlMode::Position);
  w.step();
  EXPECT_NEAR(w.applied_torques()[0], 1000.0 * 0.001, 1e-9);
}

TEST(World, PdReachesTargetsWithoutGravity) {
  OdeMessagesFail guard;
  auto spec0 = model::load_model(testing::model_path("humanoid15.xml"));
  spec0.option.gravity = {0, 0, 0};
  auto spec = std::make_shared<const model::ModelSpec>(spec0);
  World w(spec);
  std::vector<double> q(w.dof_count());
  for (int i = 0; i < w.dof_count(); ++i) {
    const auto& j = spec->joints[spec->actuators[i].joint];
    q[i] = 0.5 * (j.range_lo + j.range_hi) * 0.5;
  }
  w.set_controls(q, ControlMode::Position);
  for (int i = 0; i < 600; ++i) ASSERT_EQ(w.step(), Status::Ok);
  auto r = w.dof_positions();
  for (int i = 0; i < w.dof_count(); ++i) EXPECT_NEAR(r[i], q[i], 0.05) << spec->actuators[i].name;
}

// Every joint of a free-floating humanoid pushed toward its upper stop at 30% of its torque
// limit at once. QuickStep is iterative: with the default 20 iterations the stops of the
// lightest bodies (feet) give up to ~0.3 rad; with 50 they hold within 0.1 rad.
TEST(World, JointLimitsHold) {
  OdeMessagesFail guard;
  auto spec = testing::load("humanoid15.xml");
  for (auto [iterations, tolerance] : {std::pair<int, double>{20, 0.35}, {50, 0.1}}) {
    SCOPED_TRACE("iterations " + std::to_string(iterations));
    WorldOptions opt;
    opt.solver_iterations = iterations;
    World w(spec, opt);
    w.set_root_pose({0, 0, 3.0}, {1, 0, 0, 0});
    std::vector<double> ctrl(w.actuator_count());
    for (int i = 0; i < w.actuator_count(); ++i) ctrl[i] = 0.3 * spec->actuators[i].force_limit;
    w.set_controls(ctrl, ControlMode::Torque);
    for (int i = 0; i < 120; ++i) ASSERT_EQ(w.step(), Status::Ok);
    auto q = w.dof_positions();
    for (int i = 0; i < w.dof_count(); ++i) {
      const auto& j = spec->joints[spec->actuators[i].joint];
      EXPECT_GE(q[i], j.range_lo - tolerance) << j.name;
      EXPECT_LE(q[i], j.range_hi + tolerance) << j.name;
    }
  }
}

// The drift between a joint's two anchor points: none at the defined pose, and it shrinks as
// QuickStep iterates more (a free-falling humanoid whose every joint is driven).
TEST(World, JointAnchorErrorFallsWithSolverIterations) {
  OdeMessagesFail guard;
  auto spec = testing::load("humanoid15.xml");
  std::vector<double> mean_error;
  for (int iterations : {2, 100}) {
    WorldOptions opt;
    opt.solver_iterations = iterations;
    World w(spec, opt);
    EXPECT_LT(w.joint_anchor_error(), 1e-9);
    w.set_root_pose({0, 0, 3.0}, {1, 0, 0, 0});
    std::vector<double> ctrl(w.actuator_count());
    for (int i = 0; i < w.actuator_count(); ++i) ctrl[i] = (i % 2 ? 0.2 : -0.2) * spec->actuators[i].force_limit;
    w.set_controls(ctrl, ControlMode::Torque);
    double e = 0.0;  // mean over the steps
    for (int i = 0; i < 60; ++i) {
      ASSERT_EQ(w.step(), Status::Ok);
      e += w.joint_anchor_error() / 60;
    }
    EXPECT_TRUE(std::isfinite(e));
    mean_error.push_back(e);
  }
  EXPECT_GT(mean_error[0], 3 * mean_error[1]) << "2 iterations: " << mean_error[0] << " m, 100: " << mean_error[1] << " m";
  EXPECT_GT(mean_error[1], 0.0);
}

TEST(World, FeetTouchTheFloor) {
  OdeMessagesFail guard;
  auto spec = testing::load("humanoid15.xml");
  World w(spec);
  w.set_controls(std::vector<double>(w.actuator_count(), 0.0), ControlMode::Position);
  for (int i = 0; i < 30; ++i) w.step();
  auto c = w.body_contacts();
  EXPECT_TRUE(c[11]);  // right_foot; lint: not a body state
  EXPECT_TRUE(c[14]);  // left_foot
  EXPECT_FALSE(c[2]);  // head
}

// Contact points carry the solver's forces: standing still, the floor holds the weight (the
// forces on the feet sum to m g upward), every point is on a foot at floor height, and a
// restore clears them (they are output of a step, not state).
TEST(World, ContactForcesCarryTheWeight) {
  OdeMessagesFail guard;
  auto spec = testing::load("humanoid15.xml");
  World w(spec);
  w.set_controls(std::vector<double>(w.actuator_count(), 0.0), ControlMode::Position);
  const Snapshot start = w.snapshot();
  for (int i = 0; i < 400; ++i) ASSERT_EQ(w.step(), Status::Ok) << w.last_warning();
  double fz = 0, fxy = 0;
  const auto points = w.contact_points();
  ASSERT_FALSE(points.empty());
  for (const ContactPoint& p : points) {
    EXPECT_TRUE(p.body == 11 || p.body == 14) << "contact on body " << spec->bodies[p.body].name;
    EXPECT_EQ(p.other, -1);
    EXPECT_NEAR(p.pos[2], 0.0, 0.02);
    fz += p.force[2];
    fxy += std::hypot(p.force[0], p.force[1]);
  }
  const double weight = spec->total_mass() * 9.81;
  EXPECT_NEAR(fz, weight, 0.1 * weight);
  EXPECT_LT(fxy, 0.2 * weight);
  w.restore(start);
  EXPECT_TRUE(w.contact_points().empty());
}

// The humanoid holds its defined standing pose with the PD servos alone.
TEST(World, HumanoidStandsOnPd) {
  OdeMessagesFail guard;
  auto spec = testing::load("humanoid15.xml");
  World w(spec);
  w.set_controls(std::vector<double>(w.actuator_count(), 0.0), ControlMode::Position);
  const float z0 = w.body_states()[2];
  for (int i = 0; i < 2000; ++i) {
    ASSERT_EQ(w.step(), Status::Ok) << w.last_warning();
    ASSERT_GT(w.body_states()[2], 0.8f * z0) << "fell at step " << i;
  }
}

}  // namespace
}  // namespace grove::sim
