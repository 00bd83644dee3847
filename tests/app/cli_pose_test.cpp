// grove pose / pose-check / bench pose / models install on bad and good input: each bad input
// gets its own message and exit code (3 invalid input, 1 nobody found, 4 models missing).
#include <opencv2/imgcodecs.hpp>

#include <nlohmann/json.hpp>

#include "engine/pose/human_models.h"
#include "tests/app/cli_test_util.h"

namespace grove::clitest {
namespace {

bool have_movenet() { return grove::pose::check_human_models("movenet").empty(); }

std::string png_bytes(int w, int h) {
  std::vector<uint8_t> b;
  cv::imencode(".png", cv::Mat(h, w, CV_8UC3, cv::Scalar(128, 128, 128)), b);
  return std::string(b.begin(), b.end());
}

void write(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

TEST(CliPose, BadFilesGetDistinctMessagesAndExitCode3) {
  fs::path d = temp_dir("pose");
  write(d / "empty.png", "");
  write(d / "notes.png", "plain text, not a picture\n");
  const std::string png = png_bytes(64, 48);
  write(d / "cut.png", png.substr(0, png.size() / 2));
  std::string huge = png;
  for (int k = 0; k < 4; ++k) huge[16 + k] = char((20000u >> (24 - 8 * k)) & 0xFF), huge[20 + k] = huge[16 + k];
  write(d / "huge.png", huge);
  write(d / "short.json", "{\"people\": [{\"pose_keypoints_2d\": [1, 2, 0.5, 4]}]}");
  write(d / "wrong.json", "{\"people\": \"everyone\"}");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {(d / "missing.png").string(), "does not exist"},
      {(d / "empty.png").string(), "is empty"},
      {(d / "notes.png").string(), "not an image"},
      {(d / "cut.png").string(), "truncated"},
      {(d / "huge.png").string(), "20000x20000"},
      {(d / "short.json").string(), "has 4 numbers"},
      {(d / "wrong.json").string(), "must be an array"},
      {(d / "missing.json").string(), "does not exist"},
  };
  for (const auto& [file, needle] : cases) {
    CliResult r = run_grove("pose '" + file + "'");
    EXPECT_EQ(r.code, 3) << file << ": " << r.output;
    EXPECT_NE(r.output.find(needle), std::string::npos) << file << ": " << r.output;
  }
}

TEST(CliPose, KeypointFileGivesAnglesAndJson) {
  fs::path d = temp_dir("posejson");
  // A T-pose facing the camera: arms straight out, legs straight down.
  std::vector<float> k(75, 0);
  auto set = [&](int i, float x, float y) { k[3 * i] = x, k[3 * i + 1] = y, k[3 * i + 2] = 0.9f; };
  set(1, 200, 100), set(8, 200, 250), set(0, 200, 70);
  set(2, 170, 100), set(3, 110, 100), set(4, 50, 100), set(5, 230, 100), set(6, 290, 100), set(7, 350, 100);
  set(9, 185, 250), set(10, 185, 330), set(11, 185, 410), set(12, 215, 250), set(13, 215, 330), set(14, 215, 410);  // lint: not a body state
  nlohmann::json j = {{"people", {{{"pose_keypoints_2d", k}}}}};
  write(d / "tpose.json", j.dump());
  CliResult r = run_grove("pose '" + (d / "tpose.json").string() + "' --json --out '" + (d / "debug.png").string() + "'");
  ASSERT_EQ(r.code, 0) << r.output;
  nlohmann::json out = nlohmann::json::parse(r.output);
  EXPECT_NEAR(out["angles"]["right_shoulder_abd"]["deg"].get<double>(), 90, 0.01);
  EXPECT_NEAR(out["angles"]["left_shoulder_abd"]["deg"].get<double>(), 90, 0.01);
  EXPECT_EQ(out["retarget"]["theta"].size(), 16u);
  EXPECT_TRUE(fs::exists(d / "debug.png"));
  r = run_grove("pose '" + (d / "tpose.json").string() + "'");
  EXPECT_NE(r.output.find("right_shoulder_abd    -> right_shoulder_x    -90.0 deg"), std::string::npos) << r.output;
}

TEST(CliPose, NobodyInTheImageIsExit1AndMissingModelsExit4) {
  fs::path d = temp_dir("posenone");
  write(d / "grey.png", png_bytes(160, 120));
  CliResult r = run_grove("pose '" + (d / "grey.png").string() + "' --models-dir '" + d.string() + "'");
  EXPECT_EQ(r.code, 4) << r.output;
  EXPECT_NE(r.output.find("grove models install movenet"), std::string::npos) << r.output;
  r = run_grove("pose '" + (d / "grey.png").string() + "' --detector nonsense");
  EXPECT_EQ(r.code, 2) << r.output;
  if (!have_movenet()) GTEST_SKIP() << "movenet not installed (scripts/setup.sh)";
  r = run_grove("pose '" + (d / "grey.png").string() + "'");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("no person found"), std::string::npos) << r.output;
}

TEST(CliPose, PhotoThroughMoveNet) {
  if (!have_movenet()) GTEST_SKIP() << "movenet not installed (scripts/setup.sh)";
  fs::path d = temp_dir("posephoto");
  CliResult r = run_grove("pose tests/testdata/pose/astronaut_256.png --out '" + (d / "a.png").string() + "'");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("Selected person index: 0"), std::string::npos);
  EXPECT_NE(r.output.find("view front"), std::string::npos) << r.output;
  EXPECT_FALSE(cv::imread((d / "a.png").string()).empty());
}

TEST(CliPose, ModelsInstallRejectsAForeignTarball) {
  fs::path d = temp_dir("poseinstall");
  write(d / "x.tgz", "nope");
  CliResult r = run_grove("models install movenet --from '" + (d / "x.tgz").string() + "'");
  EXPECT_EQ(r.code, 4) << r.output;
  EXPECT_NE(r.output.find("SHA-256"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace grove::clitest
