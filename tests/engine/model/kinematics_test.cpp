#include <gtest/gtest.h>

#include <cmath>

#include "engine/model/kinematics.h"
#include "engine/model/model_loader.h"
#include "engine/model/body_state.h"

using namespace grove::model;

namespace {
// Two links of length 1 hanging down from a hinge at the origin; second hinge at the elbow.
const char* kChain =
    "<mujoco><compiler angle='radian'/><worldbody>"
    "<body name='upper'><joint name='shoulder' axis='0 1 0'/>"
    "  <geom type='capsule' fromto='0 0 0 0 0 -1' size='0.05'/>"
    "  <body name='lower' pos='0 0 -1'><joint name='elbow' axis='0 1 0'/>"
    "    <geom type='capsule' fromto='0 0 0 0 0 -1' size='0.05'/>"
    "    <body name='tip' pos='0 0 -1'><geom type='sphere' size='0.05'/></body>"
    "  </body>"
    "</body>"
    "<body name='ballbody' pos='5 0 0'><joint name='b' type='ball'/><geom size='0.1'/></body>"
    "</worldbody></mujoco>";
}  // namespace

TEST(Kinematics, DofLayout) {
  ModelSpec s = load_model_from_string(kChain, "chain.xml");
  auto names = dof_names(s);
  ASSERT_EQ(names.size(), 5u);
  EXPECT_EQ(names[0], "shoulder");
  EXPECT_EQ(names[1], "elbow");
  EXPECT_EQ(names[2], "b_x");
  EXPECT_EQ(names[4], "b_z");
  EXPECT_EQ(dof_index(s, "elbow"), 1);
}

TEST(Kinematics, TwoLinkChain) {
  ModelSpec s = load_model_from_string(kChain, "chain.xml");
  // Shoulder +90 degrees about +y turns -z into -x; elbow another +90 turns it into +z.
  std::vector<double> q{M_PI / 2, M_PI / 2, 0, 0, 0};
  auto st = forward_kinematics(s, q);
  ASSERT_EQ(st.size(), s.bodies.size() * kBodyStateWidth);
  int lower = s.body_index("lower"), tip = s.body_index("tip");
  EXPECT_NEAR(st[body_index(lower, body_state::kPos)], -1.0, 1e-6);
  EXPECT_NEAR(st[body_index(lower, body_state::kPos + 2)], 0.0, 1e-6);
  EXPECT_NEAR(st[body_index(tip, body_state::kPos)], -1.0, 1e-6);
  EXPECT_NEAR(st[body_index(tip, body_state::kPos + 2)], 1.0, 1e-6);
  // tip quaternion (xyzw): 180 degrees about y.
  EXPECT_NEAR(std::fabs(st[body_index(tip, body_state::kQuat + 1)]), 1.0, 1e-6);
  for (int k = body_state::kLinVel; k < kBodyStateWidth; ++k) EXPECT_EQ(st[body_index(tip, k)], 0.0f);
  // General angles: tip = R(a) (0,0,-1) + R(a+b) (0,0,-1).
  double a = 0.3, b = -0.7;
  st = forward_kinematics(s, {a, b, 0, 0, 0});
  EXPECT_NEAR(st[body_index(tip, body_state::kPos)], -std::sin(a) - std::sin(a + b), 1e-6);
  EXPECT_NEAR(st[body_index(tip, body_state::kPos + 2)], -std::cos(a) - std::cos(a + b), 1e-6);
  // Root placement moves everything rigidly.
  st = forward_kinematics(s, {0, 0, 0, 0, 0}, {1, 2, 3}, {1, 0, 0, 0});
  EXPECT_NEAR(st[body_index(tip, body_state::kPos)], 1.0, 1e-6);
  EXPECT_NEAR(st[body_index(tip, body_state::kPos + 2)], 1.0, 1e-6);
}

TEST(Kinematics, StandingHeight) {
  ModelSpec s = load_model_from_string(kChain, "chain.xml");
  // From the ball body's top (0.1) down to the tip sphere's bottom (-2.05).
  EXPECT_NEAR(standing_height(s), 2.15, 1e-9);
}

TEST(Kinematics, WrongDofCountThrows) {
  ModelSpec s = load_model_from_string(kChain, "chain.xml");
  EXPECT_THROW(forward_kinematics(s, {1.0}), std::invalid_argument);
}

TEST(Kinematics, HingeRefIsTheDefinedPose) {
  ModelSpec s = load_model_from_string(
      "<mujoco><worldbody><body><joint name='h' ref='30' axis='0 0 1'/><geom size='0.1' pos='1 0 0'/>"
      "<body name='c' pos='1 0 0'><geom size='0.1'/></body></body></worldbody></mujoco>",
      "ref.xml");
  auto q = default_dof_positions(s);
  ASSERT_EQ(q.size(), 1u);
  EXPECT_NEAR(q[0], M_PI / 6, 1e-12);
  auto st = forward_kinematics(s, q);
  EXPECT_NEAR(st[body_index(1, body_state::kPos)], 1.0, 1e-6);
  st = forward_kinematics(s, {M_PI / 6 + M_PI / 2});
  EXPECT_NEAR(st[body_index(1, body_state::kPos + 1)], 1.0, 1e-6);
}
