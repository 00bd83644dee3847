// One writer per run folder; a fresh start keeps the earlier metrics (issue #21).
#include "engine/project/run_lock.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "engine/project/project_error.h"
#include "tests/temp_cleanup.h"

namespace fs = std::filesystem;
using grove::project::ProjectError;
using grove::project::RunFolderLock;

namespace {
fs::path fresh_dir(const std::string& tag) {
  fs::path d = fs::temp_directory_path() / ("grove_runlock_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  grove::test::TempCleanup::remove_at_exit(d);
  return d;
}
}  // namespace

TEST(RunLock, SecondWriterIsRefusedNamingTheHolder) {
  fs::path d = fresh_dir("lock");
  auto first = std::make_unique<RunFolderLock>(d.string(), "grove train --resume A");
  try {
    RunFolderLock second(d.string(), "grove train --resume B");
    FAIL() << "second writer accepted";
  } catch (const ProjectError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("in use by process " + std::to_string(::getpid())), std::string::npos) << m;
    EXPECT_NE(m.find("grove train --resume A"), std::string::npos) << m;
  }
  first.reset();  // released: the next writer gets it
  EXPECT_NO_THROW(RunFolderLock third(d.string(), "grove run"));
}

TEST(RunLock, FreshStartKeepsEarlierMetrics) {
  fs::path d = fresh_dir("metrics");
  std::ofstream(d / "metrics.jsonl") << "{\"iteration\":1}\n";
  std::ofstream(d / "metrics.csv") << "iteration\n1\n";
  auto kept = grove::project::keep_earlier_metrics(d.string());
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_TRUE(fs::exists(d / "metrics.before-fresh-start-1.jsonl"));
  EXPECT_TRUE(fs::exists(d / "metrics.before-fresh-start-1.csv"));
  EXPECT_FALSE(fs::exists(d / "metrics.jsonl"));
  // A second fresh start keeps both generations.
  std::ofstream(d / "metrics.jsonl") << "{\"iteration\":2}\n";
  kept = grove::project::keep_earlier_metrics(d.string());
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_TRUE(fs::exists(d / "metrics.before-fresh-start-2.jsonl"));
  std::ifstream in(d / "metrics.before-fresh-start-1.jsonl");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "{\"iteration\":1}");
  EXPECT_TRUE(grove::project::keep_earlier_metrics(d.string()).empty());
}

TEST(RunLock, HolderRecordIsThisProcessCommandLine) {
  // The record names the program by its file name and its arguments (the test binary here).
  const std::string me = grove::project::this_process_command("fallback");
  EXPECT_EQ(me.rfind("grove_test_project", 0), 0u) << me;
  fs::path d = fresh_dir("record");
  { RunFolderLock lock(d.string(), me); }
  std::ifstream in(d / "run.lock");
  std::string record;
  std::getline(in, record);
  EXPECT_EQ(record, "process " + std::to_string(::getpid()) + " (" + me + ")");
}
