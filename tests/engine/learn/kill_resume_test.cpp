// Acceptance 3: a training process killed with SIGKILL resumes from its last
// checkpoint. The child is this test binary re-executed with an env var naming
// the run folder: a global test environment then trains until killed, before any
// test runs (so the child is not a test that skips everywhere else).
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "engine/learn/checkpoint.h"
#include "engine/learn/metrics_log.h"
#include "engine/learn/trainer.h"
#include "test_envs.h"

using namespace grove;
using namespace grove::learn;
namespace fs = std::filesystem;

namespace {
KeyValues kv() { return {{"net.hidden", "16,16"}, {"rollout_steps", "10"}, {"epochs", "2"}}; }
std::unique_ptr<Trainer> make(const std::string& dir, int64_t max_iterations) {
  set_torch_deterministic(1);
  TrainerOptions opt;
  opt.run_dir = dir;
  opt.max_iterations = max_iterations;
  opt.checkpoint_every = 1;
  return std::make_unique<Trainer>(make_algorithm("ppo", kv(), 2, 1, 3), test::make_vec<test::PointMassEnv>(2), opt);
}
}  // namespace

// The child: trains "forever" until killed, when GROVE_LEARN_KILL_CHILD_DIR is set.
class KillChild : public ::testing::Environment {
 public:
  void SetUp() override {
    const char* dir = std::getenv("GROVE_LEARN_KILL_CHILD_DIR");
    if (!dir) return;
    auto t = make(dir, 0);
    t->run_blocking();
    std::_Exit(0);
  }
};
[[maybe_unused]] ::testing::Environment* const kKillChild = ::testing::AddGlobalTestEnvironment(new KillChild);

TEST(KillResume, ResumesAfterSigkill) {
  const std::string dir = (fs::temp_directory_path() / ("grove_kill_" + std::to_string(::getpid()))).string();
  fs::remove_all(dir);
  pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::setenv("GROVE_LEARN_KILL_CHILD_DIR", dir.c_str(), 1);
    // Environments are set up only when a test is selected: this one (it never runs in the child).
    char filter[] = "--gtest_filter=KillResume.ResumesAfterSigkill";
    char* argv[] = {const_cast<char*>("/proc/self/exe"), filter, nullptr};
    ::execv("/proc/self/exe", argv);
    std::_Exit(127);
  }
  // Wait until a few checkpoints exist, then kill without warning.
  const std::string latest = dir + "/checkpoints/latest.ckpt";
  bool ready = false;
  for (int i = 0; i < 3000 && !ready; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    try {
      ready = fs::exists(latest) && load_checkpoint_file(latest).meta["iteration"].get<int64_t>() >= 3;
    } catch (const std::exception&) {
    }
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(ready) << "the child never wrote checkpoints";
  ASSERT_TRUE(WIFSIGNALED(status));

  auto t = make(dir, 0);
  std::string report;
  ASSERT_TRUE(t->resume(&report)) << report;
  const int64_t k = t->stats()->iteration;
  EXPECT_GE(k, 3);
  // The metrics log was cut back to the checkpoint, then continues from there.
  auto t2 = make(dir, k + 2);
  ASSERT_TRUE(t2->resume());
  t2->run_blocking();
  EXPECT_EQ(t2->stats()->iteration, k + 2);
  auto rows = MetricsLog::read_jsonl(dir + "/metrics.jsonl");
  ASSERT_EQ(rows.size(), static_cast<size_t>(k + 2));
  for (size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(rows[i].iteration, static_cast<int64_t>(i + 1));
  fs::remove_all(dir);
}
