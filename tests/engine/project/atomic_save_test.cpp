// Issue #21 item 8, the studio's save (project::save_project, which the studio's Save and
// `grove run`'s project copy use): written to a temporary file and renamed, so a save that
// fails leaves the previous file whole and names the file; no temporary is left behind.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "engine/project/project_error.h"
#include "engine/project/project_file.h"

namespace fs = std::filesystem;
using namespace grove::project;

TEST(AtomicSave, ProjectSaveIsNeverHalfWritten) {
  const fs::path dir = fs::temp_directory_path() / ("grove-atomic-save-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "p.toml").string();
  Project p = load_project(std::string(GROVE_TESTDATA_DIR) + "/../../projects/quickstart.toml");
  save_project(p, path);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  std::stringstream before;
  before << std::ifstream(path).rdbuf();
  ASSERT_NE(before.str().find("raise both arms"), std::string::npos);
  p.task.instruction = "wave with the left hand";
  fs::create_directories(path + ".tmp");  // the temporary cannot be written (as on a full disk)
  try {
    save_project(p, path);
    ADD_FAILURE() << "a save that could not be written was reported as done";
  } catch (const ProjectError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  std::stringstream after;
  after << std::ifstream(path).rdbuf();
  EXPECT_EQ(after.str(), before.str());  // the old project, whole
  fs::remove(path + ".tmp");
  save_project(p, path);  // and a save that can be written replaces it
  std::stringstream saved;
  saved << std::ifstream(path).rdbuf();
  EXPECT_NE(saved.str().find("wave with the left hand"), std::string::npos);
  fs::remove_all(dir);
}
