// Held arm poses as the gallery runs them (projects/gallery.toml: offline author, MPC, assist
// off, seed 1): the legs stand on the stance controller's two-foot balance and the planner has
// the arms, with key poses searched over the arms alone (the legs at the defined pose). Before
// that, "put your hands on your hips" never got both hands there (the key pose crossed the legs
// so that a thigh met a hand), and with the sampler's own legs the arms' approach tipped the
// body over in 2 of 9 runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <unistd.h>

#include "engine/project/project_file.h"
#include "engine/project/run_configs.h"
#include "engine/project/run_pipeline.h"
#include "tests/engine/project/find_check.h"
#include "tests/temp_cleanup.h"

namespace grove::project {
namespace {

namespace fs = std::filesystem;

using testing::find_check;

RunResult run_gallery(const std::string& instruction, double seconds, const std::string& tag) {
  Project p = load_project(std::string(GROVE_SOURCE_DIR) + "/projects/gallery.toml");
  p.task.instruction = instruction;
  p.task.episode_seconds = seconds;
  p.output.video = false;
  EXPECT_TRUE(preview_config(p).stance.has_value()) << instruction << ": the legs on the stance controller";
  RunOptions o;
  const fs::path root = fs::temp_directory_path() / ("grove_held_pose_" + tag + "_" + std::to_string(::getpid()));
  grove::test::TempCleanup::remove_at_exit(root);
  o.runs_root = root.string();
  return run_project(p, o);
}

TEST(HeldPoseMotion, PutsBothHandsOnTheHipsAndHoldsThemStanding) {
  const RunResult r = run_gallery("put your hands on your hips", 5.0, "hips");
  const eval::SkillCheck* no_fall = find_check(r.checks, "no_fall");
  const eval::SkillCheck* hips = find_check(r.checks, "hand_on_thigh");
  ASSERT_NE(no_fall, nullptr);
  ASSERT_NE(hips, nullptr);
  EXPECT_TRUE(no_fall->passed) << no_fall->detail;
  EXPECT_TRUE(hips->passed) << hips->detail;
  ASSERT_TRUE(r.has_naturalness);
  EXPECT_LE(r.naturalness.stance_width_ratio, 1.2) << "the feet where they stood";
}

}  // namespace
}  // namespace grove::project
