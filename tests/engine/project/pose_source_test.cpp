// task.pose_image (the photo as the instruction source) and task.pose_library (walk starts):
// project checks name the key; a photo of nobody is a ProjectError naming it; a real photo
// becomes a pose program the skill reward runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include "engine/model/model_loader.h"
#include "engine/env/task_registry.h"
#include "engine/pose/human_models.h"
#include "engine/project/pose_source.h"
#include "engine/project/project_file.h"

namespace grove::project {
namespace {

namespace fs = std::filesystem;

bool mentions(const std::vector<std::string>& problems, const std::string& key) {
  for (const auto& p : problems)
    if (p.find(key) != std::string::npos) return true;
  return false;
}

TEST(PoseSource, ProjectChecksNameTheKeys) {
  Project p = parse_project("schema = 1\n[task]\nname = \"hold\"\npose_image = \"nope.png\"\npose_library = \"no.json\"\n",
                            "/tmp/mem.toml");
  const auto problems = check_project(p);
  EXPECT_TRUE(mentions(problems, "task.pose_image")) << problems.size();
  EXPECT_TRUE(mentions(problems, "task.pose_library"));
  // Round trip: the keys survive save / load.
  p.task.pose_detector = "movenet-thunder";
  Project q = parse_project(to_toml(p), "/tmp/mem.toml");
  EXPECT_EQ(q.task.pose_image, "nope.png");
  EXPECT_EQ(q.task.pose_library, "no.json");
  EXPECT_EQ(q.task.pose_detector, "movenet-thunder");
}

TEST(PoseSource, NobodyInThePhotoIsAnErrorAndARealPhotoGivesAProgram) {
  if (!pose::check_human_models("movenet").empty()) GTEST_SKIP() << "movenet models not installed";
  const fs::path dir = fs::temp_directory_path() / ("grove_posesrc_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  cv::imwrite((dir / "grey.png").string(), cv::Mat(240, 320, CV_8UC3, cv::Scalar(128, 128, 128)));
  fs::copy_file(std::string(GROVE_TESTDATA_DIR) + "/pose/cameraman_320.png", dir / "person.png");
  const model::ModelSpec spec = model::load_model(env::resolve_model_path("models/humanoid15.xml"));
  Project p = parse_project("schema = 1\n[task]\npose_image = \"grey.png\"\n", (dir / "p.toml").string());
  try {
    pose_reward_source(p, spec);
    FAIL() << "no error";
  } catch (const ProjectError& e) {
    EXPECT_NE(std::string(e.what()).find("task.pose_image"), std::string::npos) << e.what();
  }
  p.task.pose_image = "person.png";
  PoseSource s = pose_reward_source(p, spec);
  EXPECT_NE(s.source.find("def compute_reward"), std::string::npos);
  EXPECT_NE(s.source.find("arms_pose"), std::string::npos);
  EXPECT_NE(s.provenance.find("person.png"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace grove::project
