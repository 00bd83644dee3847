// Hostile project files (issue #21) through load_project()/parse_project().
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "engine/project/project_error.h"
#include "engine/project/project_file.h"
#include "tests/temp_cleanup.h"

using grove::project::ProjectError;
namespace fs = std::filesystem;

// 100,000 parts: SIGSEGV inside toml++ before; now a ProjectError naming file and line.
TEST(HostileProject, HundredThousandPartDottedKey) {
  std::string key = "a";
  for (int i = 1; i < 100000; ++i) key += ".a";
  try {
    grove::project::parse_project("schema = 1\n\n" + key + " = 1\n", "t.toml");
    FAIL() << "accepted";
  } catch (const ProjectError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("t.toml:3: TOML nests deeper than 64"), std::string::npos) << m.substr(0, 300);
    EXPECT_LT(m.size(), 300u);
  }
}

TEST(HostileProject, NonRegularProjectFilesAreRefused) {
  fs::path d = fs::temp_directory_path() / ("grove_toml_" + std::to_string(::getpid()));
  fs::create_directories(d);
  grove::test::TempCleanup::remove_at_exit(d);
  fs::path fifo = d / "p.toml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& path : {fifo.string(), std::string("/dev/zero")}) {
    try {
      grove::project::load_project(path);
      FAIL() << path;
    } catch (const ProjectError& e) {
      EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
    }
  }
}
