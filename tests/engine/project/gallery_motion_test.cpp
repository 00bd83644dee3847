// Instructions as the gallery runs them (projects/gallery.toml: offline author, MPC, assist off,
// seed 1) whose legs follow a controller:
// - a held arm pose: the legs stand on the stance controller's two-foot balance and the planner
//   has the arms, with key poses searched over the arms alone (the legs at the defined pose).
//   Before, "put your hands on your hips" never got both hands there (the key pose crossed the
//   legs so that a thigh met a hand), and with the sampler's legs the arms' approach tipped the
//   body over in 2 of 9 runs;
// - the letter X: one jump in place that lands with the feet apart (the sampler never set them
//   apart);
// - kneeling and sitting: the keyframe controller's drop onto the knees or the seat (the sampler
//   fell on its face or its back);
// - jump rope: the jump controller's six rope skips with the arms bounded (the sampler never
//   left the floor and fell);
// - a squat: the stance controller's squat (knees, trunk and ankles together; the sampler and
//   the key poses stood straight);
// - a kick: the stance controller's kick with its own balance parameters (with the knee raise's,
//   seed 1 fell 2 s after the kick);
// - walking sideways: the gait's side steps with the arms bounded (the sampler fell);
// - a wave on one leg: the stance controller's one-leg balance with the arm's targets bounded
//   (the sampler alone kept both feet down);
// - a hop on one leg: the stance controller's one-leg stand and one hop with the arms bounded
//   (the sampler hopped on both feet, flailing, and fell).
#include <gtest/gtest.h>

#include <filesystem>
#include <initializer_list>
#include <string>

#include <unistd.h>

#include "engine/model/body_state.h"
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
  const plan::PreviewConfig c = preview_config(p);
  EXPECT_TRUE(c.stance.has_value() || c.keyframes.has_value() || c.jump.has_value() || c.gait.has_value())
      << instruction << ": the legs on a controller";
  RunOptions o;
  const fs::path root = fs::temp_directory_path() / ("grove_gallery_motion_" + tag + "_" + std::to_string(::getpid()));
  grove::test::TempCleanup::remove_at_exit(root);
  o.runs_root = root.string();
  return run_project(p, o);
}

// Expects the run's check `name` to be there and to pass.
void expect_passed(const RunResult& r, const std::string& name) {
  const eval::SkillCheck* c = find_check(r.checks, name);
  ASSERT_NE(c, nullptr) << name;
  EXPECT_TRUE(c->passed) << name << ": " << c->detail;
}

// Runs the instruction and expects each named check to pass.
void expect_checks_pass(const std::string& instruction, double seconds, const std::string& tag,
                        std::initializer_list<const char*> checks) {
  const RunResult r = run_gallery(instruction, seconds, tag);
  for (const char* name : checks) expect_passed(r, name);
}

// Body b's origin height (m) in the run's last frame.
double height_at_end(const RunResult& r, size_t b) {
  const size_t bodies = r.trajectory.size() / (static_cast<size_t>(r.frames) * model::kBodyStateWidth);
  const float* last = r.trajectory.data() + model::body_index(static_cast<size_t>(r.frames - 1) * bodies);
  return last[model::body_index(b, model::body_state::kPos + 2)];
}

TEST(GalleryMotion, PutsBothHandsOnTheHipsAndHoldsThemStanding) {
  const RunResult r = run_gallery("put your hands on your hips", 5.0, "hips");
  expect_passed(r, "no_fall");
  expect_passed(r, "hand_on_thigh");
  ASSERT_TRUE(r.has_naturalness);
  EXPECT_LE(r.naturalness.stance_width_ratio, 1.2) << "the feet where they stood";
}

TEST(GalleryMotion, TheLetterXJumpsToAWideStanceWithTheArmsUpAndOut) {
  expect_checks_pass("make the letter X", 6.0, "x", {"no_fall", "letter_X"});
}

TEST(GalleryMotion, KneelsOnBothKneesUprightAndStaysThere) {
  const RunResult r = run_gallery("kneel down", 5.0, "kneel");
  expect_passed(r, "kneel");
  // Upright on the knees to the end, not forward onto the hands: the head well above the pelvis.
  const auto z = [&](size_t b) { return height_at_end(r, b); };
  EXPECT_LT(z(0), 0.6) << "the pelvis down (0.975 m standing)";
  EXPECT_GT(z(2) - z(0), 0.45) << "the head (body 2) above the pelvis: upright";
}

TEST(GalleryMotion, SitsDownOnTheFloorAndStaysSitting) {
  const RunResult r = run_gallery("sit down", 5.0, "sit");
  expect_passed(r, "sit");
  const auto z = [&](size_t b) { return height_at_end(r, b); };
  EXPECT_LT(z(0), 0.3) << "the pelvis on the floor";
  EXPECT_GT(z(2) - z(0), 0.4) << "the head above the pelvis at the end: sitting, not lying back";
}

TEST(GalleryMotion, SkipsRopeInPlaceWithTheHandsAtHipHeight) {
  expect_checks_pass("jump rope", 5.0, "rope", {"no_fall", "jump_rope"});
}

TEST(GalleryMotion, SquatsWithTheFeetFlat) {
  expect_checks_pass("squat", 6.0, "squat", {"no_fall", "squat"});
}

TEST(GalleryMotion, KicksWithTheLeftLegAndStaysOnTheRightLeg) {
  expect_checks_pass("kick with the left leg", 8.0, "kick", {"no_fall", "kick_left"});
}

TEST(GalleryMotion, StepsSidewaysToTheLeft) {
  expect_checks_pass("walk sideways to the left", 6.0, "side", {"no_fall", "locomotion_left"});
}

TEST(GalleryMotion, WavesTheLeftHandWhileStandingOnTheLeftLeg) {
  expect_checks_pass("wave with the left hand while standing on one leg", 5.0, "wave_leg",
                     {"no_fall", "wave_left", "stand_on_left_leg"});
}

TEST(GalleryMotion, HopsOnTheLeftLegAndStaysOnIt) {
  expect_checks_pass("hop on the left leg", 7.0, "hop", {"no_fall", "hop_on_left_leg"});
}

}  // namespace
}  // namespace grove::project
