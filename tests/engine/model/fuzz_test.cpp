// Random corruptions of valid models: each load either succeeds (and the result is
// validated) or throws ModelError. Nothing else may escape and nothing may crash.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "engine/model/kinematics.h"
#include "engine/model/model_loader.h"

using namespace grove::model;

namespace {
const char* kMjcf = R"(<mujoco model="fuzz">
  <compiler angle="degree" eulerseq="xyz"/>
  <option timestep="0.005" gravity="0 0 -9.81"/>
  <default>
    <geom friction="0.8" density="900"/>
    <default class="limb"><geom type="capsule" size="0.05"/><joint damping="1" range="-90 90"/></default>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <body name="root" pos="0 0 1" euler="0 0 30">
      <freejoint name="free"/>
      <geom name="torso" type="box" size="0.1 0.15 0.2"/>
      <inertial pos="0 0 0" mass="10" diaginertia="0.1 0.2 0.3"/>
      <body name="arm" pos="0 0.2 0" childclass="limb" axisangle="1 0 0 20">
        <joint name="shoulder" axis="0 1 0"/>
        <geom fromto="0 0 0 0 0 -0.3"/>
        <site name="hand" pos="0 0 -0.3"/>
        <body name="fore" pos="0 0 -0.3" xyaxes="1 0 0 0 1 0.2">
          <joint name="elbow" axis="1 0 0" limited="true" range="0 120"/>
          <geom type="cylinder" size="0.04 0.1" pos="0 0 -0.1"/>
        </body>
      </body>
      <body name="head" pos="0 0 0.3" zaxis="0 0.1 1">
        <joint name="neck" type="ball"/>
        <geom type="sphere" size="0.1" mass="2"/>
        <camera name="eye" pos="0.1 0 0" fovy="60" mode="track"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="m1" joint="shoulder" gear="50" ctrlrange="-1 1"/>
    <position name="p1" joint="elbow" kp="30" kv="2" ctrlrange="0 2"/>
  </actuator>
</mujoco>
)";

const char* kUrdf = R"(<robot name="fuzz">
  <link name="base"><inertial><mass value="2"/><inertia ixx="0.1" iyy="0.1" izz="0.1"/></inertial>
    <collision><origin xyz="0 0 0.1" rpy="0.1 0.2 0.3"/><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link>
  <link name="l1"><inertial><origin xyz="0 0 0.2"/><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.001" ixy="0.0001"/></inertial>
    <visual><geometry><cylinder radius="0.02" length="0.4"/></geometry></visual></link>
  <link name="l2"><inertial><mass value="0.5"/><inertia ixx="0.01" iyy="0.01" izz="0.01"/></inertial>
    <collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0 0 0.2" rpy="0 0 1"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="10" velocity="2"/><dynamics damping="0.1"/></joint>
  <joint name="j2" type="prismatic"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.4"/>
    <axis xyz="0 0 1"/><limit lower="0" upper="0.1" effort="5" velocity="1"/></joint>
</robot>
)";

void fuzz(const std::string& base, const std::string& name, unsigned seed, int iterations) {
  std::mt19937 rng(seed);
  const std::string alphabet = "<>/\"'= \n0123456789.-+eEnaif#xyz";
  int ok = 0, errors = 0;
  for (int it = 0; it < iterations; ++it) {
    std::string s = base;
    int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits && !s.empty(); ++e) {
      size_t pos = rng() % s.size();
      switch (rng() % 5) {
        case 0: s.resize(pos); break;
        case 1: s[pos] = alphabet[rng() % alphabet.size()]; break;
        case 2: s.erase(pos, 1 + rng() % 20); break;
        case 3: s.insert(pos, 1, alphabet[rng() % alphabet.size()]); break;
        case 4: {  // duplicate a chunk (duplicate names, nesting)
          size_t len = std::min<size_t>(s.size() - pos, 1 + rng() % 80);
          s.insert(rng() % s.size(), s.substr(pos, len));
          break;
        }
      }
    }
    try {
      ModelSpec m = load_model_from_string(s, name);
      (void)standing_height(m);
      auto st = forward_kinematics(m, {});
      for (float v : st) ASSERT_TRUE(std::isfinite(v)) << "non-finite FK for:\n" << s;
      ++ok;
    } catch (const ModelError& e) {
      ++errors;
      ASSERT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    } catch (const std::exception& e) {
      FAIL() << "unexpected exception " << e.what() << " for:\n" << s;
    }
  }
  EXPECT_GT(errors, 0);
  EXPECT_GT(ok + errors, 0);
}
}  // namespace

TEST(Fuzz, ValidBasesLoad) {
  ModelSpec m = load_model_from_string(kMjcf, "fuzz.xml");
  EXPECT_EQ(m.bodies.size(), 4u);
  EXPECT_TRUE(m.warnings.empty());
  ModelSpec u = load_model_from_string(kUrdf, "fuzz.urdf");
  EXPECT_EQ(u.bodies.size(), 3u);
}

TEST(Fuzz, CorruptedMjcfNeverCrashes) { fuzz(kMjcf, "fuzz.xml", 1234u, 3000); }
TEST(Fuzz, CorruptedUrdfNeverCrashes) { fuzz(kUrdf, "fuzz.urdf", 99u, 3000); }
