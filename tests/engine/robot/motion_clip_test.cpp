// Motion clips: round trip, bad files (NaN, wrong joint count, frame mismatches) and the
// walker source's command grid and descriptions.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "engine/robot/motion_clip.h"
#include "engine/robot/walker_library.h"

using namespace grove::robot;

namespace {

MotionClip tiny_clip(int joints, int frames) {
  MotionClip c;
  c.robot = "g1_29dof";
  c.source = "test";
  c.command = {0.5, 0, 0};
  for (int j = 0; j < joints; ++j) c.joint_names.push_back("j" + std::to_string(j));
  c.keypoint_names = {"left_wrist", "right_wrist", "left_ankle", "right_ankle"};
  c.descriptions = {"walk forward", "stroll ahead", "step forward steadily"};
  for (int f = 0; f < frames; ++f) {
    c.root_pos.push_back({0.01 * f, 0, 0.78});
    c.root_quat.push_back({1, 0, 0, 0});
    c.q.push_back(std::vector<double>(joints, 0.1 * f));
    c.qd.push_back(std::vector<double>(joints, -0.2));
    c.keypoints.push_back({{{0, 0.2, 0.9}}, {{0, -0.2, 0.9}}, {{0, 0.1, 0.03}}, {{0, -0.1, 0.03}}});
    c.q_target.push_back(std::vector<double>(joints, 0.1 * f + 0.05));
  }
  c.pd_kp.assign(joints, 100.0);
  c.pd_kd.assign(joints, 2.0);
  c.pd_hz = 200, c.physics_hz = 400;
  return c;
}

std::string expect_clip_error(const std::string& path, int joints) {
  try {
    read_clip(path, joints);
  } catch (const ClipError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ClipError for " << path;
  return "";
}

}  // namespace

TEST(MotionClip, RoundTrip) {
  const std::string path = testing::TempDir() + "grove_rt.clip.json";
  MotionClip c = tiny_clip(29, 5);
  write_clip(c, path);
  MotionClip r = read_clip(path, 29);
  EXPECT_EQ(r.frames(), 5);
  EXPECT_DOUBLE_EQ(r.fps, 50.0);
  EXPECT_DOUBLE_EQ(r.seconds(), 0.1);
  EXPECT_EQ(r.joint_names, c.joint_names);
  EXPECT_EQ(r.descriptions.size(), 3u);
  EXPECT_DOUBLE_EQ(r.q[4][28], 0.4);
  EXPECT_DOUBLE_EQ(r.keypoints[2][3][1], -0.1);
  EXPECT_EQ(r.command, c.command);
  // Version 2: the PD targets and the gains they were held with.
  EXPECT_TRUE(r.targets_recorded);
  EXPECT_DOUBLE_EQ(r.q_target[4][28], 0.45);
  EXPECT_EQ(r.pd_kp, c.pd_kp);
  EXPECT_EQ(r.pd_kd, c.pd_kd);
  EXPECT_DOUBLE_EQ(r.pd_hz, 200);
  EXPECT_DOUBLE_EQ(r.physics_hz, 400);
  // A clip without its targets is not written (a version 2 file always has them).
  c.q_target.pop_back();
  EXPECT_THROW(write_clip(c, path), ClipError);
}

TEST(MotionClip, Version1FilesStillReadWithTheReachedAnglesAsTargets) {
  const std::string path = testing::TempDir() + "grove_v1.clip.json";
  MotionClip c = tiny_clip(29, 3);
  write_clip(c, path);
  // Rewrite as the version 1 format: no q_target, no pd.
  nlohmann::json j = nlohmann::json::parse(std::ifstream(path));
  j["version"] = 1;
  j.erase("q_target");
  j.erase("pd");
  std::ofstream(path) << j.dump();
  MotionClip r = read_clip(path, 29);
  EXPECT_FALSE(r.targets_recorded);
  EXPECT_EQ(r.q_target, r.q);
  EXPECT_TRUE(r.pd_kp.empty());
  // Version 2 without q_target, or a version this reader does not know, is refused by name.
  j["version"] = 2;
  std::ofstream(path) << j.dump();
  EXPECT_NE(expect_clip_error(path, 29).find("missing key 'q_target'"), std::string::npos);
  j["version"] = 3;
  std::ofstream(path) << j.dump();
  EXPECT_NE(expect_clip_error(path, 29).find("knows 1 and 2"), std::string::npos);
}

TEST(MotionClip, BadFilesNameTheProblem) {
  const std::string d = testing::TempDir();
  // NaN in a joint angle: JSON cannot hold it, it is written as null and refused on reading.
  MotionClip c = tiny_clip(29, 4);
  c.q[2][7] = std::nan("");
  write_clip(c, d + "grove_nan.clip.json");
  std::string w = expect_clip_error(d + "grove_nan.clip.json", 29);
  EXPECT_NE(w.find("'q' of frame 2"), std::string::npos) << w;
  EXPECT_NE(w.find("not a finite number"), std::string::npos) << w;
  // 28 joints where the G1 needs 29.
  write_clip(tiny_clip(28, 3), d + "grove_28.clip.json");
  w = expect_clip_error(d + "grove_28.clip.json", 29);
  EXPECT_NE(w.find("'joint_names' has 28 joints, expected 29"), std::string::npos) << w;
  // A frame with one value too few.
  c = tiny_clip(29, 3);
  c.qd[1].pop_back();
  write_clip(c, d + "grove_short.clip.json");
  w = expect_clip_error(d + "grove_short.clip.json", 29);
  EXPECT_NE(w.find("'qd' of frame 1"), std::string::npos) << w;
  EXPECT_NE(w.find("has 28 values, expected 29"), std::string::npos) << w;
  // A NaN target and a gain row of the wrong length.
  c = tiny_clip(29, 3);
  c.q_target[2][5] = std::nan("");
  write_clip(c, d + "grove_nantarget.clip.json");
  w = expect_clip_error(d + "grove_nantarget.clip.json", 29);
  EXPECT_NE(w.find("'q_target' of frame 2"), std::string::npos) << w;
  c = tiny_clip(29, 3);
  c.pd_kd.pop_back();
  write_clip(c, d + "grove_kd.clip.json");
  w = expect_clip_error(d + "grove_kd.clip.json", 29);
  EXPECT_NE(w.find("'pd.kd'"), std::string::npos) << w;
  // Not JSON, missing file, no descriptions.
  std::ofstream(d + "grove_junk.clip.json") << "{ not json";
  EXPECT_NE(expect_clip_error(d + "grove_junk.clip.json", 29).find("not valid JSON"), std::string::npos);
  EXPECT_NE(expect_clip_error(d + "grove_none.clip.json", 29).find("not found"), std::string::npos);
  c = tiny_clip(29, 2);
  c.descriptions.clear();
  write_clip(c, d + "grove_nodesc.clip.json");
  EXPECT_NE(expect_clip_error(d + "grove_nodesc.clip.json", 29).find("descriptions"), std::string::npos);
}

TEST(WalkerLibrary, GridAndDescriptions) {
  const auto grid = walker_grid();
  ASSERT_EQ(grid.size(), 120u);
  int stand = 0, back = 0, side = 0, turn_in_place = 0;
  std::set<std::string> slugs;
  for (const auto& c : grid) {
    EXPECT_LE(std::fabs(c.vx), 0.8);  // Unitree's max_cmd
    EXPECT_LE(std::fabs(c.vy), 0.5);
    EXPECT_LE(std::fabs(c.wz), 1.57);
    stand += c.vx == 0 && c.vy == 0 && c.wz == 0;
    back += c.vx < 0;
    side += c.vx == 0 && c.vy != 0;
    turn_in_place += c.vx == 0 && c.vy == 0 && c.wz != 0;
    slugs.insert(walk_slug(c));
  }
  EXPECT_EQ(stand, 1);
  EXPECT_EQ(back, 30);
  EXPECT_GT(side, 0);
  EXPECT_EQ(turn_in_place, 4);
  EXPECT_EQ(slugs.size(), grid.size());
  // Every command gets >= 3 distinct descriptions that say what it does.
  for (size_t i = 0; i < grid.size(); ++i) {
    auto d = describe_walk(grid[i], i);
    std::set<std::string> u(d.begin(), d.end());
    EXPECT_GE(u.size(), 3u) << walk_slug(grid[i]);
  }
  auto has = [](const std::vector<std::string>& d, const char* w) {
    for (const auto& s : d)
      if (s.find(w) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(has(describe_walk({0, 0, 0}, 0), "still"));
  EXPECT_TRUE(has(describe_walk({0, 0, 0.6}, 0), "left"));
  EXPECT_TRUE(has(describe_walk({0, -0.3, 0}, 1), "right"));
  EXPECT_TRUE(has(describe_walk({-0.3, 0, 0}, 2), "back"));
  EXPECT_TRUE(has(describe_walk({0.75, 0, -0.3}, 3), "right"));
}
