#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/model/kinematics.h"
#include "engine/model/model_loader.h"
#include "engine/model/pose_file.h"

using namespace grove::model;

namespace {
ModelSpec model() {
  return load_model_from_string(
      "<mujoco><worldbody><body name='root' pos='0 0 1'><freejoint/><geom size='0.1'/>"
      "<body name='a'><joint name='knee' range='-90 0'/><geom size='0.1'/></body>"
      "<body name='b'><joint name='neck' type='ball'/><geom size='0.1'/></body>"
      "</body></worldbody></mujoco>",
      "pose_model.xml");
}
std::string message(const std::string& json, const ModelSpec& s) {
  try {
    pose_from_json(json, s, "p.json");
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(PoseFile, RoundTrip) {
  ModelSpec s = model();
  Pose p = default_pose(s);
  EXPECT_DOUBLE_EQ(p.root_pos[2], 1.0);
  ASSERT_EQ(p.dofs.size(), 4u);
  p.dofs[0] = -0.5;
  p.dofs[2] = 0.25;
  p.root_pos = {1, 2, 3};
  std::string path = testing::TempDir() + "grove_pose.json";
  save_pose(path, s, p);
  Pose q = load_pose(path, s);
  EXPECT_DOUBLE_EQ(q.dofs[0], -0.5);
  EXPECT_DOUBLE_EQ(q.dofs[2], 0.25);
  EXPECT_DOUBLE_EQ(q.root_pos[1], 2.0);
  auto st = forward_kinematics(s, q.dofs, q.root_pos, q.root_quat);
  EXPECT_NEAR(st[0], 1.0, 1e-6);
}

TEST(PoseFile, PartialAndErrors) {
  ModelSpec s = model();
  Pose p = pose_from_json(R"({"joints": {"knee": -1.0, "neck_y": 0.3}})", s);
  EXPECT_DOUBLE_EQ(p.dofs[0], -1.0);
  EXPECT_DOUBLE_EQ(p.dofs[2], 0.3);
  EXPECT_DOUBLE_EQ(p.root_pos[2], 1.0);
  std::string m = message(R"({"joints": {"knee": 0, "elbow": 1, "wrist": 2}})", s);
  EXPECT_NE(m.find("elbow"), std::string::npos) << m;
  EXPECT_NE(m.find("wrist"), std::string::npos) << m;
  EXPECT_NE(m.find("p.json"), std::string::npos) << m;
  m = message(R"({"joints": {"knee": 1.0}})", s);
  EXPECT_NE(m.find("range"), std::string::npos) << m;
  EXPECT_NE(m.find("-1.5708"), std::string::npos) << m;
  EXPECT_NE(message("{not json", s), "");
  EXPECT_NE(message(R"({"root_quat_wxyz": [0, 0, 0, 0]})", s), "");
  EXPECT_NE(message(R"({"root_pos": [1, 2]})", s), "");
  EXPECT_NE(message(R"({"rootpos": [1, 2, 3]})", s), "");
  EXPECT_NE(message(R"({"joints": {"knee": "x"}})", s), "");
}
