// Helpers of the pose tests: the installed TFJS models (skip with a reason when absent) and
// per-test temp folders.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "engine/pose/detector.h"
#include "engine/pose/human_models.h"
#include "tests/temp_cleanup.h"

namespace grove::posetest {

namespace fs = std::filesystem;

inline std::string models_dir() { return grove::pose::human_models_dir(); }

inline bool have_models(const std::string& package) {
  return grove::pose::check_human_models(package).empty();
}

#define GROVE_REQUIRE_POSE_MODELS(pkg)                                                                   \
  if (!grove::posetest::have_models(pkg))                                                               \
  GTEST_SKIP() << pkg << " models not installed in " << grove::posetest::models_dir()                  \
               << " (scripts/setup.sh or: grove models install " << pkg << ")"

inline fs::path temp_dir(const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path d = fs::temp_directory_path() /
               ("grove-pose-" + tag + "-" + (info ? std::string(info->name()) : "x") + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  grove::test::TempCleanup::remove_at_exit(d);
  return d;
}

inline void write_file(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

inline std::string testdata(const std::string& rel) { return std::string(GROVE_TESTDATA_DIR) + "/pose/" + rel; }

}  // namespace grove::posetest
