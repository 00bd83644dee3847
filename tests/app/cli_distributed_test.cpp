// Distributed PPO through the binary (GROVE_CLI), two real processes on this machine
// rendezvousing over a TCPStore on 127.0.0.1 with torch.distributed's Gloo engine: the
// 2-rank learning curve matches the 1-process run of the same total batch, a 2-rank run
// repeats its numbers, a killed rank stops the other with an error naming it, and every
// rank started again with --resume continues from rank 0's last checkpoint.
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "engine/learn/distributed/dist_options.h"
#include "tests/app/cli_test_util.h"
#include "tests/sanitizer_slowdown.h"

extern char** environ;

using namespace grove::clitest;
using grove::test::scaled_seconds;  // wall-clock bounds: Release values, scaled under ASan

namespace {

// `grove ARGS > log 2>&1` in the background, from the repository root.
pid_t spawn_grove(const std::string& args, const fs::path& log) {
  const std::string cmd = "cd '" + source_root().string() + "' && exec '" + GROVE_CLI + "' " + args + " > '" +
                          log.string() + "' 2>&1";
  const char* argv[] = {"/bin/sh", "-c", cmd.c_str(), nullptr};
  pid_t pid = -1;
  if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ) != 0) return -1;
  return pid;
}

// Exit code, or -1 when `pid` is still running after `seconds` (then it is killed).
int wait_exit(pid_t pid, double seconds, double* took = nullptr) {
  const auto t0 = std::chrono::steady_clock::now();
  for (;;) {
    int st = 0;
    if (::waitpid(pid, &st, WNOHANG) == pid) {
      if (took) *took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    }
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > seconds) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &st, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

std::string train_args(const fs::path& proj, const fs::path& out, int rank, int world, int port,
                       const std::string& extra = "") {
  return "train '" + proj.string() + "' -q --no-video --out '" + out.string() + "' --rank " + std::to_string(rank) +
         " --world-size " + std::to_string(world) + " --master 127.0.0.1:" + std::to_string(port) + " " + extra;
}

struct Job {
  int code0 = -1, code1 = -1;
  std::string log0, log1;
};

// Both ranks of a 2-rank job; waits for both.
Job run_two(const fs::path& proj, const fs::path& out, const fs::path& logs, const std::string& extra = "",
            double timeout = 400) {
  fs::create_directories(logs);
  const int port = grove::learn::free_loopback_port();
  pid_t p0 = spawn_grove(train_args(proj, out, 0, 2, port, extra), logs / "rank0.log");
  pid_t p1 = spawn_grove(train_args(proj, out, 1, 2, port, extra), logs / "rank1.log");
  Job j;
  j.code0 = wait_exit(p0, scaled_seconds(timeout));
  j.code1 = wait_exit(p1, scaled_seconds(60.0));
  j.log0 = read_text(logs / "rank0.log");
  j.log1 = read_text(logs / "rank1.log");
  return j;
}

std::vector<double> numbers(const fs::path& csv, const std::string& col) {
  std::vector<double> v;
  for (const auto& row : deterministic_metrics(csv)) {
    auto it = row.find(col);
    v.push_back(it == row.end() || it->second.empty() ? NAN : std::atof(it->second.c_str()));
  }
  return v;
}

double mean_of(const std::vector<double>& v, size_t from, size_t to) {
  double s = 0;
  int n = 0;
  for (size_t i = from; i < to && i < v.size(); ++i)
    if (std::isfinite(v[i])) s += v[i], ++n;
  return n ? s / n : NAN;
}

bool ran(int code) { return code == 0 || code == 1; }  // 1 = a skill check of the short run failed

}  // namespace

// Same total batch (4 envs x 64 steps), one process vs two ranks of 2 envs: both learn (the
// episode return grows) and the curves agree within noise; env steps count both ranks.
TEST(CliDistributed, TwoRanksLearnLikeOneProcess) {
  fs::path dir = temp_dir("dist_curve");
  const int iters = 16;
  fs::path proj = cartpole_ppo_project(dir, iters);
  CliResult one = run_grove("train '" + proj.string() + "' -q --no-video --out '" + (dir / "one").string() + "'");
  ASSERT_TRUE(ran(one.code)) << one.output;
  Job two = run_two(proj, dir / "two", dir / "logs");
  ASSERT_TRUE(ran(two.code0)) << two.log0;
  ASSERT_EQ(two.code1, 0) << two.log1;
  EXPECT_NE(two.log1.find("rank 1 of 2: trained to iteration " + std::to_string(iters)), std::string::npos) << two.log1;
  // Rank 1 writes nothing: one run folder, rank 0's.
  fs::path run1 = only_run(dir / "one"), run2 = only_run(dir / "two");
  const auto steps1 = numbers(run1 / "metrics.csv", "env_steps"), steps2 = numbers(run2 / "metrics.csv", "env_steps");
  ASSERT_EQ(steps1.size(), size_t(iters));
  ASSERT_EQ(steps2.size(), size_t(iters));
  EXPECT_EQ(steps2.back(), steps1.back());  // 4 x 64 per iteration in both
  const auto r1 = numbers(run1 / "metrics.csv", "episode_return"), r2 = numbers(run2 / "metrics.csv", "episode_return");
  const double early1 = mean_of(r1, 0, 3), late1 = mean_of(r1, iters - 4, iters);
  const double early2 = mean_of(r2, 0, 3), late2 = mean_of(r2, iters - 4, iters);
  EXPECT_GT(late1, 1.5 * early1) << "the one-process run did not learn";
  EXPECT_GT(late2, 1.5 * early2) << "the two-rank run did not learn";
  EXPECT_NEAR(late2, late1, 0.3 * late1) << "late returns: 1 process " << late1 << ", 2 ranks " << late2;
  // The distributed diagnostics are logged by rank 0 (full rollouts: no preemption asked for).
  const auto rollout = numbers(run2 / "metrics.csv", "train/rollout_steps");
  ASSERT_EQ(rollout.size(), size_t(iters));
  EXPECT_EQ(rollout.back(), 64.0);
  EXPECT_NE(read_text(run2 / "metrics.csv").find("train/allreduce_seconds"), std::string::npos);
  fs::remove_all(dir);
}

// Same seed and world size: the same numbers (the all-reduce sums in the same order everywhere).
TEST(CliDistributed, TwoRankRunRepeatsItsNumbers) {
  fs::path dir = temp_dir("dist_repeat");
  fs::path proj = cartpole_ppo_project(dir, 4);
  Job a = run_two(proj, dir / "a", dir / "la");
  Job b = run_two(proj, dir / "b", dir / "lb");
  ASSERT_TRUE(ran(a.code0) && ran(b.code0)) << a.log0 << b.log0;
  const auto ma = deterministic_metrics(only_run(dir / "a") / "metrics.csv");
  const auto mb = deterministic_metrics(only_run(dir / "b") / "metrics.csv");
  ASSERT_EQ(ma.size(), 4u);
  EXPECT_EQ(ma, mb);
  fs::remove_all(dir);
}

// kill -9 of rank 1 mid-run: rank 0 stops within 30 s (scaled under ASan), exit 4, naming
// rank 1. Then both ranks started again with --resume continue from rank 0's last checkpoint
// to the budget; a resume with another world size is refused.
TEST(CliDistributed, KilledRankStopsTheOtherAndResumeContinues) {
  fs::path dir = temp_dir("dist_kill");
  const int iters = 400;
  fs::path proj = cartpole_ppo_project(dir, iters);
  fs::create_directories(dir / "logs");
  const int port = grove::learn::free_loopback_port();
  pid_t p0 = spawn_grove(train_args(proj, dir / "runs", 0, 2, port, "--peer-timeout 5"), dir / "logs/r0.log");
  pid_t p1 = spawn_grove(train_args(proj, dir / "runs", 1, 2, port, "--peer-timeout 5"), dir / "logs/r1.log");
  // Wait for a checkpoint (every 2 iterations), then kill rank 1.
  fs::path run;
  const int polls = 4 * scaled_seconds(300);  // every 250 ms for up to 300 s (scaled under ASan)
  for (int i = 0; i < polls && run.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
    if (!fs::exists(dir / "runs")) continue;
    for (const auto& e : fs::directory_iterator(dir / "runs"))
      if (fs::exists(e.path() / "checkpoints/latest.ckpt")) run = e.path();
  }
  ASSERT_FALSE(run.empty()) << read_text(dir / "logs/r0.log");
  ::kill(p1, SIGKILL);
  double took = 0;
  const double stop_bound = scaled_seconds(30.0);
  const int code0 = wait_exit(p0, stop_bound, &took);
  wait_exit(p1, scaled_seconds(5.0));
  const std::string log0 = read_text(dir / "logs/r0.log");
  ASSERT_NE(code0, -1) << "rank 0 still running " << stop_bound << " s after rank 1 was killed:\n" << log0;
  EXPECT_EQ(code0, 4) << log0;
  EXPECT_NE(log0.find("rank 1 stopped"), std::string::npos) << log0;
  EXPECT_NE(log0.find("--resume"), std::string::npos) << log0;
  std::cout << "rank 0 stopped " << took << " s after rank 1 was killed\n";

  // The checkpoint the resume must continue from.
  const auto before = numbers(run / "metrics.csv", "iteration");
  ASSERT_FALSE(before.empty());
  const int target = static_cast<int>(before.back()) + 4;
  const std::string resume = "--resume '" + run.string() + "' --iterations " + std::to_string(target);

  // Another world size is refused (rank 0 alone, world size 1).
  CliResult wrong = run_grove("train '" + proj.string() + "' -q --no-video " + resume);
  EXPECT_NE(wrong.code, 0);
  EXPECT_NE(wrong.output.find("written by a run of 2 rank(s); this run has 1"), std::string::npos) << wrong.output;

  Job again = run_two(proj, dir / "runs", dir / "logs2", resume);
  ASSERT_TRUE(ran(again.code0)) << again.log0;
  EXPECT_EQ(again.code1, 0) << again.log1;
  EXPECT_NE(again.log0.find("resumed from"), std::string::npos) << again.log0;
  EXPECT_NE(again.log1.find("trained to iteration " + std::to_string(target)), std::string::npos) << again.log1;
  const auto after = numbers(run / "metrics.csv", "iteration");
  ASSERT_FALSE(after.empty());
  EXPECT_EQ(after.back(), target);
  // Iterations are contiguous: the log was cut back to the checkpoint and continued.
  for (size_t i = 0; i < after.size(); ++i) EXPECT_EQ(after[i], double(i + 1));
  fs::remove_all(dir);
}

// Bad distributed settings are usage / project errors, before any rendezvous.
TEST(CliDistributed, RejectsBadSettingsClearly) {
  fs::path dir = temp_dir("dist_bad");
  fs::path proj = cartpole_ppo_project(dir, 2);
  CliResult rank = run_grove("train '" + proj.string() + "' -q --rank 2 --world-size 2");
  EXPECT_EQ(rank.code, 2) << rank.output;
  EXPECT_NE(rank.output.find("rank 2 is outside [0, 2)"), std::string::npos) << rank.output;
  CliResult master = run_grove("train '" + proj.string() + "' -q --world-size 2 --master host:notaport");
  EXPECT_EQ(master.code, 2) << master.output;
  EXPECT_NE(master.output.find("--master port"), std::string::npos) << master.output;
  CliResult split = run_grove("train '" + proj.string() + "' -q --world-size 3 --out '" + (dir / "r").string() + "'");
  EXPECT_EQ(split.code, 3) << split.output;
  EXPECT_NE(split.output.find("sim.num_envs = 4 is not divisible by the world size 3"), std::string::npos)
      << split.output;
  CliResult sac = run_grove("train '" + proj.string() + "' -q --solver sac --world-size 2 --out '" + (dir / "r").string() + "'");
  EXPECT_EQ(sac.code, 3) << sac.output;
  EXPECT_NE(sac.output.find("implemented for ppo only"), std::string::npos) << sac.output;
  fs::remove_all(dir);
}
