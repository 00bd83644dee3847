// grove train / --resume / play through the binary (GROVE_CLI) on the cartpole DQN
// project: resume continues the iteration counter, kill -9 then --resume works,
// corrupt checkpoints are rejected with a clear message and the previous good one
// is used, and deterministic mode repeats its metrics.
#include <gtest/gtest.h>

#include <cstdlib>

#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <thread>

#include "tests/app/cli_test_util.h"

using namespace grove::clitest;

namespace {

// A fast cartpole DQN project: a checkpoint every iteration, small warm-up.
fs::path fast_dqn(const fs::path& dir) {
  return project_copy("cartpole_dqn", dir,
                      {{"checkpoint_every = 10", "checkpoint_every = 1"},
                       {"eval_episodes = 5", "eval_episodes = 1"},
                       {"warmup_steps = 500", "warmup_steps = 128"}});
}

std::string train(const fs::path& project, const fs::path& out, int iterations, const std::string& extra = "") {
  return "train '" + project.string() + "' -q --no-video --iterations " + std::to_string(iterations) + " --out '" +
         out.string() + "' " + extra;
}

// Column `name` of metrics.csv as text.
std::vector<std::string> column(const fs::path& csv, const std::string& name) {
  std::vector<std::string> out;
  std::ifstream in(csv);
  std::string line;
  int idx = -1;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
    if (idx < 0) {
      for (size_t i = 0; i < cells.size(); ++i)
        if (cells[i] == name) idx = static_cast<int>(i);
      if (idx < 0) return out;
      continue;
    }
    if (idx < static_cast<int>(cells.size())) out.push_back(cells[idx]);
  }
  return out;
}

// grove train exits 1 when a skill check of the (short) training failed: still a finished run.
::testing::AssertionResult finished(const CliResult& r) {
  if ((r.code == 0 || r.code == 1) && r.output.find("  run:") != std::string::npos)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "exit " << r.code << "\n" << r.output;
}

// `grove train PROJECT --iterations 100000 --out RUNS` in the background, its output to
// /dev/null; the caller ends it. -1 when fork failed.
pid_t start_long_training(const fs::path& proj, const fs::path& runs) {
  pid_t pid = fork();
  if (pid == 0) {
    ::chdir(source_root().c_str());
    FILE* devnull = std::fopen("/dev/null", "w");
    if (devnull) ::dup2(fileno(devnull), 1), ::dup2(fileno(devnull), 2);
    ::execl(GROVE_CLI, GROVE_CLI, "train", proj.c_str(), "-q", "--no-video", "--iterations", "100000", "--out",
            runs.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

// The run folder under `runs` for which ready(folder) holds, polled every 50 ms for up to
// five minutes (the sanitizer build starts slowly); empty when none got there.
fs::path wait_for_run(const fs::path& runs, const std::function<bool(const fs::path&)>& ready) {
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - t0 < std::chrono::minutes(5)) {
    for (const auto& e : fs::directory_iterator(runs))
      if (ready(e.path())) return e.path();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return {};
}

void flip_byte(const fs::path& p, size_t from_end) {
  std::string bytes = read_text(p);
  ASSERT_GT(bytes.size(), from_end);
  bytes[bytes.size() - from_end] ^= 0x5a;
  write_text(p, bytes);
}

}  // namespace

TEST(CliTrain, ResumeContinuesTheIterationCounter) {
  fs::path dir = temp_dir("train");
  fs::path proj = fast_dqn(dir);
  CliResult a = run_grove(train(proj, dir / "runs", 3));
  ASSERT_TRUE(finished(a));
  fs::path run = only_run(dir / "runs");
  ASSERT_TRUE(fs::exists(run / "checkpoints/latest.ckpt")) << a.output;
  EXPECT_EQ(column(run / "metrics.csv", "iteration"), (std::vector<std::string>{"1", "2", "3"}));

  CliResult b = run_grove(train(proj, dir / "runs", 6, "--resume '" + run.string() + "'"));
  ASSERT_TRUE(finished(b));
  EXPECT_NE(b.output.find("resumed from"), std::string::npos) << b.output;
  EXPECT_NE(b.output.find("at iteration 3"), std::string::npos) << b.output;
  EXPECT_EQ(column(run / "metrics.csv", "iteration"), (std::vector<std::string>{"1", "2", "3", "4", "5", "6"}));
  auto steps = column(run / "metrics.csv", "env_steps");
  ASSERT_EQ(steps.size(), 6u);
  EXPECT_EQ(std::stoll(steps[5]), 6 * std::stoll(steps[0]));  // 4 envs x 32 steps per iteration
  EXPECT_TRUE(fs::exists(run / "report.json"));

  // grove play on the run: its best (else latest) checkpoint, evaluation, the balance check.
  CliResult p = run_grove("play '" + run.string() + "' -q --episodes 2");
  EXPECT_TRUE(p.code == 0 || p.code == 1) << p.output;
  EXPECT_NE(p.output.find("eval_mean_return"), std::string::npos) << p.output;
  EXPECT_NE(p.output.find("balance"), std::string::npos) << p.output;
  CliResult v = run_grove("play '" + (run / "checkpoints/latest.ckpt").string() + "' -q --episodes 1 --video --out '" +
                      (dir / "play").string() + "'");
  EXPECT_TRUE(v.code == 0 || v.code == 1) << v.output;
  EXPECT_TRUE(fs::exists(dir / "play/report.json")) << v.output;
  EXPECT_TRUE(fs::exists(dir / "play/plots/return.png")) << v.output;
  fs::remove_all(dir);
}

// Resume checks the settings that shape training, not names, outputs or budgets.
TEST(CliTrain, ResumeAcceptsOutputChangesAndRefusesDynamicsChanges) {
  fs::path dir = temp_dir("train_hash");
  fs::path proj = fast_dqn(dir);
  ASSERT_TRUE(finished(run_grove(train(proj, dir / "runs", 2))));
  fs::path run = only_run(dir / "runs");
  std::string text = read_text(proj);
  auto replace = [](std::string s, const std::string& from, const std::string& to) {
    const size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? s : s.replace(at, from.size(), to);
  };
  std::string cosmetic = replace(text, "description = \"cartpole balance (DQN)\"", "description = \"renamed\"");
  cosmetic = replace(cosmetic, "eval_episodes = 1", "eval_episodes = 2");
  cosmetic = replace(cosmetic, "video = true", "video = false");
  write_text(proj, cosmetic);
  CliResult b = run_grove(train(proj, dir / "runs", 3, "--resume '" + run.string() + "'"));
  ASSERT_TRUE(finished(b));
  EXPECT_NE(b.output.find("resumed from"), std::string::npos) << b.output;

  write_text(proj, replace(cosmetic, "seed = 1", "seed = 2"));
  CliResult c = run_grove(train(proj, dir / "runs", 4, "--resume '" + run.string() + "'"));
  EXPECT_NE(c.code, 0);
  EXPECT_NE(c.output.find("belongs to another project"), std::string::npos) << c.output;
  EXPECT_NE(c.output.find("sim.seed: 1 -> 2"), std::string::npos) << c.output;
  fs::remove_all(dir);
}

// With Debian's reference BLAS forced in, training says it will be slow (and still runs).
TEST(CliTrain, WarnsWhenLibTorchGetsTheReferenceBlas) {
  const fs::path ref = "/usr/lib/x86_64-linux-gnu/blas/libblas.so.3";
  if (!fs::exists(ref)) GTEST_SKIP() << "no reference BLAS at " << ref;
  fs::path dir = temp_dir("train_blas");
  fs::path proj = fast_dqn(dir);
  const char* old = std::getenv("LD_LIBRARY_PATH");
  const std::string saved = old ? old : "";
  setenv("LD_LIBRARY_PATH", ref.parent_path().c_str(), 1);
  CliResult r = run_grove(train(proj, dir / "runs", 1));
  if (old) setenv("LD_LIBRARY_PATH", saved.c_str(), 1);
  else unsetenv("LD_LIBRARY_PATH");
  EXPECT_TRUE(finished(r));
  EXPECT_NE(r.output.find("reference BLAS"), std::string::npos) << r.output;
  // The normal environment gets no such warning.
  CliResult n = run_grove(train(proj, dir / "runs2", 1));
  EXPECT_EQ(n.output.find("reference BLAS"), std::string::npos) << n.output;
  fs::remove_all(dir);
}

TEST(CliTrain, CorruptCheckpointsAreRejectedAndThePreviousOneUsed) {
  fs::path dir = temp_dir("corrupt");
  fs::path proj = fast_dqn(dir);
  CliResult a = run_grove(train(proj, dir / "runs", 4));
  ASSERT_TRUE(finished(a));
  fs::path run = only_run(dir / "runs");
  fs::path latest = run / "checkpoints/latest.ckpt", prev = run / "checkpoints/latest.prev.ckpt";
  ASSERT_TRUE(fs::exists(latest) && fs::exists(prev));

  // A flipped byte in the payload: the SHA-256 manifest catches it.
  flip_byte(latest, 100);
  CliResult b = run_grove(train(proj, dir / "runs", 6, "--resume '" + run.string() + "'"));
  ASSERT_TRUE(finished(b));
  EXPECT_NE(b.output.find(latest.string()), std::string::npos) << b.output;
  EXPECT_NE(b.output.find("resumed from"), std::string::npos) << b.output;
  EXPECT_NE(b.output.find("latest.prev.ckpt at iteration"), std::string::npos) << b.output;
  EXPECT_EQ(column(run / "metrics.csv", "iteration").size(), 6u);

  // A truncated file (a crash mid-write outside the atomic writer).
  std::string bytes = read_text(latest);
  write_text(latest, bytes.substr(0, bytes.size() / 2));
  CliResult c = run_grove(train(proj, dir / "runs", 7, "--resume '" + run.string() + "'"));
  ASSERT_TRUE(finished(c));
  EXPECT_NE(c.output.find(latest.string()), std::string::npos) << c.output;
  EXPECT_NE(c.output.find("latest.prev.ckpt at iteration"), std::string::npos) << c.output;

  // grove play names the corrupt file and falls back.
  flip_byte(latest, 50);
  CliResult p = run_grove("play '" + latest.string() + "' -q --episodes 1");
  EXPECT_TRUE(p.code == 0 || p.code == 1) << p.output;
  EXPECT_NE(p.output.find("rejected checkpoint"), std::string::npos) << p.output;
  EXPECT_NE(p.output.find(latest.string()), std::string::npos) << p.output;
  EXPECT_NE(p.output.find("eval_mean_return"), std::string::npos) << p.output;
  fs::remove_all(dir);
}

TEST(CliTrain, KillNineDuringTrainingThenResume) {
  fs::path dir = temp_dir("kill");
  fs::path proj = fast_dqn(dir);
  fs::path runs = dir / "runs";
  fs::create_directories(runs);
  const pid_t pid = start_long_training(proj, runs);
  ASSERT_GE(pid, 0);
  // Wait for the first checkpoint, then a little more training, then SIGKILL.
  const fs::path run =
      wait_for_run(runs, [](const fs::path& r) { return fs::exists(r / "checkpoints/latest.prev.ckpt"); });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_FALSE(run.empty()) << "no checkpoint within 5 minutes";
  ASSERT_TRUE(WIFSIGNALED(status));
  size_t rows_at_kill = column(run / "metrics.csv", "iteration").size();
  ASSERT_GE(rows_at_kill, 2u);

  int target = static_cast<int>(rows_at_kill) + 3;
  CliResult b = run_grove(train(proj, runs, target, "--resume '" + run.string() + "'"));
  ASSERT_TRUE(finished(b));
  EXPECT_NE(b.output.find("resumed from"), std::string::npos) << b.output;
  auto it = column(run / "metrics.csv", "iteration");
  ASSERT_EQ(it.size(), static_cast<size_t>(target));
  for (int i = 0; i < target; ++i) EXPECT_EQ(it[i], std::to_string(i + 1));
  // No temp file of the killed writer survives the next start.
  for (const auto& e : fs::directory_iterator(run / "checkpoints"))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
  fs::remove_all(dir);
}

TEST(CliTrain, DeterministicModeRepeatsItsMetrics) {
  fs::path dir = temp_dir("det");
  fs::path proj = fast_dqn(dir);
  ASSERT_TRUE(finished(run_grove(train(proj, dir / "a", 5))));
  ASSERT_TRUE(finished(run_grove(train(proj, dir / "b", 5))));
  auto a = deterministic_metrics(only_run(dir / "a") / "metrics.csv");
  auto b = deterministic_metrics(only_run(dir / "b") / "metrics.csv");
  ASSERT_EQ(a.size(), 5u);
  EXPECT_EQ(a, b);
  fs::remove_all(dir);
}

// Needs exact env restore in checkpoints (VecEnv::save_state/load_state wired into
// solve_rl through Trainer::set_env_state_hooks).
TEST(CliTrain, ResumedRunEndsWithTheUninterruptedRunsMetrics) {
  fs::path dir = temp_dir("exact");
  fs::path proj = fast_dqn(dir);
  ASSERT_TRUE(finished(run_grove(train(proj, dir / "straight", 6))));
  ASSERT_TRUE(finished(run_grove(train(proj, dir / "split", 3))));
  fs::path split = only_run(dir / "split");
  CliResult r = run_grove(train(proj, dir / "split", 6, "--resume '" + split.string() + "'"));
  ASSERT_TRUE(finished(r));
  EXPECT_EQ(r.output.find("not bit-exact"), std::string::npos) << r.output;
  auto a = deterministic_metrics(only_run(dir / "straight") / "metrics.csv");
  auto b = deterministic_metrics(split / "metrics.csv");
  ASSERT_EQ(a.size(), 6u);
  EXPECT_EQ(a, b);
  fs::remove_all(dir);
}

// Issue #21: when every checkpoint is corrupt, --resume starts fresh but keeps the old run's
// metrics (metrics.before-fresh-start-1.*) instead of overwriting them.
TEST(CliTrain, AllCheckpointsCorruptStartsFreshAndKeepsTheOldMetrics) {
  fs::path dir = temp_dir("allcorrupt");
  fs::path proj = fast_dqn(dir);
  ASSERT_TRUE(finished(run_grove(train(proj, dir / "runs", 4))));
  fs::path run = only_run(dir / "runs");
  const std::string old_metrics = read_text(run / "metrics.csv");
  ASSERT_EQ(column(run / "metrics.csv", "iteration").size(), 4u);
  int corrupted = 0;
  for (const auto& e : fs::directory_iterator(run / "checkpoints"))
    if (e.path().extension() == ".ckpt") flip_byte(e.path(), 100), ++corrupted;
  ASSERT_GE(corrupted, 2);

  CliResult b = run_grove(train(proj, dir / "runs", 3, "--resume '" + run.string() + "'"));
  ASSERT_TRUE(finished(b));
  EXPECT_NE(b.output.find("starting fresh"), std::string::npos) << b.output;
  EXPECT_NE(b.output.find("kept the earlier metrics as"), std::string::npos) << b.output;
  EXPECT_EQ(read_text(run / "metrics.before-fresh-start-1.csv"), old_metrics);
  EXPECT_TRUE(fs::exists(run / "metrics.before-fresh-start-1.jsonl"));
  const auto fresh = column(run / "metrics.csv", "iteration");
  ASSERT_EQ(fresh.size(), 3u);  // the fresh run's own iterations 1..3, not appended to the old 4
  EXPECT_EQ(fresh.front(), "1");
  fs::remove_all(dir);
}

// Issue #21: a second `grove train --resume RUN` while the first still trains into RUN raced it
// on the checkpoints. Now it is refused at once: exit 4, naming the process that holds the folder.
TEST(CliTrain, SecondWriterOfARunFolderIsRefusedNamingTheHolder) {
  fs::path dir = temp_dir("lock");
  fs::path proj = fast_dqn(dir);
  fs::path runs = dir / "runs";
  fs::create_directories(runs);
  const pid_t pid = start_long_training(proj, runs);
  ASSERT_GE(pid, 0);
  // The first writer holds RUN/run.lock (its record names the process) once it trains.
  const std::string holder = "process " + std::to_string(pid) + " (grove train";
  const fs::path run = wait_for_run(runs, [&](const fs::path& r) {
    return fs::exists(r / "checkpoints/latest.ckpt") && read_text(r / "run.lock").rfind(holder, 0) == 0;
  });
  CliResult second;
  if (!run.empty()) second = run_grove(train(proj, runs, 3, "--resume '" + run.string() + "'"));
  const bool first_still_running = ::waitpid(pid, nullptr, WNOHANG) == 0;
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  ASSERT_FALSE(run.empty()) << "the first writer made no checkpoint within 5 minutes";
  ASSERT_TRUE(first_still_running) << "the first writer ended before the second one started";
  EXPECT_EQ(second.code, 4) << second.output;
  EXPECT_NE(second.output.find(run.string() + ": the run folder is in use by " + holder), std::string::npos)
      << second.output;
  EXPECT_EQ(second.output.find("cannot rename"), std::string::npos) << second.output;

  // The kernel dropped the killed holder's lock: the folder can be resumed again.
  CliResult third = run_grove(train(proj, runs, 1, "--resume '" + run.string() + "'"));
  EXPECT_NE(third.code, 4) << third.output;
  EXPECT_EQ(third.output.find("in use by"), std::string::npos) << third.output;
  fs::remove_all(dir);
}
