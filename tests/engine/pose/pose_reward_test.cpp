// Pose to motion: the "hold this pose" program from a retarget (engine/pose/pose_reward.h), and
// the pose library built from a folder of images (pose_library_builder.h).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "engine/model/body_state.h"
#include "engine/model/model_loader.h"
#include "engine/pose/image_load.h"
#include "engine/pose/pose_library_builder.h"
#include "engine/pose/pose_reward.h"
#include "engine/reward/program/reward_program.h"
#include "engine/reward/program/validate_program.h"
#include "tests/engine/pose/pose_test_util.h"

namespace grove::pose {
namespace {

namespace fs = std::filesystem;

std::string model_file(const std::string& name) { return std::string(GROVE_SOURCE_DIR) + "/models/" + name; }
model::ModelSpec humanoid15() { return model::load_model(model_file("humanoid15.xml")); }

TEST(PoseReward, HoldProgramScoresTheJointsThePhotoShows) {
  const model::ModelSpec spec = humanoid15();
  JointAngles a;
  a.radians["right_elbow"] = 1.2;
  a.radians["left_knee"] = 0.6;
  const Retarget rt = retarget(a, &spec);
  const reward::RewardModelInfo info = reward::reward_model_info(spec);
  const std::string src = pose_hold_program(rt, info, "photo.png");
  EXPECT_NE(src.find("photo.png"), std::string::npos);
  ASSERT_NE(src.find("arms_pose"), std::string::npos);
  ASSERT_NE(src.find("legs_pose"), std::string::npos);

  auto prog = reward::RewardProgram::create(src, info);
  env::StepBatch b;
  b.n = 2;
  b.bodies = (int)spec.bodies.size();
  b.dofs = (int)info.dof_names.size();
  b.body_states.assign((size_t)b.n * b.bodies * model::kBodyStateWidth, 0.0f);
  for (int i = 0; i < b.n; ++i)
    for (int k = 0; k < b.bodies; ++k) b.body_states[((size_t)i * b.bodies + k) * model::kBodyStateWidth + model::body_state::kQuatW] = 1.0f;
  b.dof_pos.assign((size_t)b.n * b.dofs, 0.0f);
  b.dof_vel.assign((size_t)b.n * b.dofs, 0.0f);
  b.contacts.assign((size_t)b.n * b.bodies, 0.0f);
  b.progress.assign(b.n, 0.0f);
  // Row 0 at the photo's angles, row 1 at the defined pose (all dofs 0).
  for (const RetargetEntry& e : rt.entries) {
    if (!e.present) continue;
    for (size_t d = 0; d < info.dof_names.size(); ++d)
      if (info.dof_names[d] == e.model_joint) b.dof_pos[d] = (float)e.model_value;
  }
  env::RewardTerms t = prog->evaluate(b);
  ASSERT_EQ(t.total.size(), 2u);
  EXPECT_NEAR(t.total[0], 1.0f, 1e-5);
  EXPECT_LT(t.total[1], 0.6f);  // arms (e = 1.2): 0.25; legs (e = 0.6): 0.48
  // A photo with no usable angle is an error, not a constant reward.
  EXPECT_THROW(pose_hold_program(retarget(JointAngles{}, &spec), info, "empty.png"), std::invalid_argument);
}

TEST(PoseLibraryBuilder, RealPhotosAndAGreyFrame) {
  GROVE_REQUIRE_POSE_MODELS("movenet");
  const fs::path dir = fs::temp_directory_path() / ("grove_poselib_img_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::copy_file(posetest::testdata("cameraman_320.png"), dir / "a_cameraman.png");
  fs::copy_file(posetest::testdata("render_256.png"), dir / "b_render.png");
  std::ofstream(dir / "c_broken.png") << "not a png";
  std::ofstream(dir / "notes.txt") << "ignored";
  const model::ModelSpec walker = model::load_model(model_file("walker16.xml"));
  auto det = make_detector("movenet-thunder");
  LibraryBuild b = build_pose_library(dir.string(), *det, walker);
  ASSERT_EQ(b.images.size(), 3u);  // the .txt is not looked at
  EXPECT_TRUE(b.images[0].used) << b.images[0].reason;
  EXPECT_FALSE(b.images[2].used);
  EXPECT_NE(b.images[2].reason.find("not a usable image"), std::string::npos) << b.images[2].reason;
  ASSERT_GE(b.library.poses.size(), 1u);
  EXPECT_EQ(b.library.joint_map.size(), 16u);
  EXPECT_EQ(b.library.joint_map[0], "right_knee");
  EXPECT_EQ(b.library.joint_map[12], "right_hip_roll");  // lint: not a body state (joint index)
  for (const auto& p : b.library.poses) EXPECT_EQ(p.theta.size(), 16u);
  EXPECT_THROW(build_pose_library((dir / "notes.txt").string(), *det, walker), std::invalid_argument);
  fs::remove_all(dir);
}

// load_image reads through the engine's bounded reader: a file over 64 MiB is refused before it
// is read (a sparse file: no disk is used), and a directory is not a file.
TEST(ImageLoadBound, RefusesFilesOverTheByteBound) {
  const fs::path dir = fs::temp_directory_path() / ("grove_imgbound_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path big = dir / "huge.png";
  {
    std::ofstream f(big, std::ios::binary);
    f << "\x89PNG\r\n\x1a\n";
  }
  fs::resize_file(big, (64u << 20) + 1);
  try {
    load_image(big.string());
    FAIL() << "no error";
  } catch (const ImageError& e) {
    EXPECT_EQ(e.kind, ImageError::Kind::kTooLarge) << e.what();
  }
  EXPECT_THROW(load_image(dir.string()), ImageError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace grove::pose
