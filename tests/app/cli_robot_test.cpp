// grove robot stand|walk and the G1's bad-input errors through the CLI: a URDF with a missing
// mesh and a policy whose input size does not fit the adapter exit 3 with a clear message.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <string>

#include "tests/app/cli_test_util.h"

using namespace grove::clitest;

namespace {

// The G1 walk project with absolute paths, edited by `edit`, written into `dir`.
fs::path walk_project(const fs::path& dir, const std::function<void(std::string&)>& edit) {
  std::string s = read_text(source_root() / "projects/g1_walk.toml");
  const std::string models = (source_root() / "models").string() + "/";
  for (size_t at; (at = s.find("../models/")) != std::string::npos;) s.replace(at, 10, models);
  s += "\n";
  edit(s);
  fs::path p = dir / "walk.toml";
  std::ofstream(p) << s;
  return p;
}

}  // namespace

TEST(CliRobot, HelpNamesTheModes) {
  CliResult r = run_grove("robot --help");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("stand"), std::string::npos);
  EXPECT_NE(r.output.find("walk"), std::string::npos);
  r = run_grove("robot walk --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("--command"), std::string::npos);
}

TEST(CliRobot, MotionPtWalksShortly) {
  fs::path d = temp_dir("robot");
  CliResult r = run_grove("robot walk projects/g1_walk.toml --seconds 4 --no-video -q --out '" + d.string() + "'");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("falls:    none"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("heading:  drift"), std::string::npos);
  EXPECT_TRUE(fs::exists(d / "report.json"));
  EXPECT_NE(read_text(d / "report.json").find("\"mean_forward_speed\""), std::string::npos);
}

TEST(CliRobot, PolicyWithTheWrongInputSize) {
  fs::path d = temp_dir("robot");
  // 11 policy joints: the adapter makes 9 + 33 + 2 = 44 observations, motion.pt takes 47.
  fs::path p = walk_project(d, [](std::string& s) {
    size_t at = s.find("  \"right_ankle_roll_joint\",\n]");
    ASSERT_NE(at, std::string::npos);
    s.erase(at, std::string("  \"right_ankle_roll_joint\",\n").size());
  });
  CliResult r = run_grove("robot walk '" + p.string() + "' --seconds 1 --no-video -q");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("motion.pt"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("44 observations"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("takes 47 inputs"), std::string::npos) << r.output;
  // A walk without an adapter is refused, naming the key.
  p = walk_project(d, [](std::string& s) { s.replace(s.find("adapter = \"legged_gym_walk\""), 27, "adapter = \"none\""); });
  r = run_grove("robot walk '" + p.string() + "' --no-video -q");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("robot.adapter"), std::string::npos) << r.output;
}

TEST(CliRobot, UrdfWithAMissingMesh) {
  fs::path d = temp_dir("robot");
  std::string u = read_text(source_root() / "models/g1/g1_29dof.urdf");
  const std::string abs = (source_root() / "models/g1/meshes").string() + "/";
  for (size_t at = 0; (at = u.find("meshes/", at)) != std::string::npos; at += abs.size()) u.replace(at, 7, abs);
  for (size_t at; (at = u.find(abs + "left_knee_link.STL")) != std::string::npos;)
    u.replace(at, abs.size() + 18, "meshes/gone_knee.STL");
  std::ofstream(d / "g1_broken.urdf") << u;
  CliResult r = run_grove("info '" + (d / "g1_broken.urdf").string() + "' --floating-base");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("gone_knee.STL"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not found"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("link 'left_knee_link'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("g1_broken.urdf:"), std::string::npos) << r.output;
}

TEST(CliRobot, ClipCheckNamesBadFiles) {
  fs::path d = temp_dir("robot");
  // A clip with 2 joints where the G1 needs 29, and one with a NaN written as JSON's NaN token.
  const std::string head =
      "{\"format\":\"grove-motion-clip\",\"version\":1,\"robot\":\"g1_29dof\",\"source\":\"test\",\"fps\":50,"
      "\"joint_names\":[\"a\",\"b\"],\"keypoint_names\":[],\"descriptions\":[\"stand still\"],"
      "\"root_pos\":[[0,0,0.8]],\"root_quat\":[[1,0,0,0]],\"keypoints\":[[]],";
  std::ofstream(d / "two.clip.json") << head << "\"q\":[[0.1,0.2]],\"qd\":[[0,0]]}";
  std::ofstream(d / "nan.clip.json") << head << "\"q\":[[0.1,NaN]],\"qd\":[[0,0]]}";
  CliResult r = run_grove("robot clip '" + (d / "two.clip.json").string() + "'");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("'joint_names' has 2 joints, expected 29"), std::string::npos) << r.output;
  r = run_grove("robot clip --joints 2 '" + (d / "two.clip.json").string() + "'");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("1 frames"), std::string::npos) << r.output;
  r = run_grove("robot clip --joints 2 '" + (d / "nan.clip.json").string() + "'");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("nan.clip.json"), std::string::npos) << r.output;
}
