// Trainer: background thread, commands between iterations, snapshots, checkpoints,
// and resume == uninterrupted in deterministic mode.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "engine/learn/checkpoint.h"
#include "engine/learn/metrics_log.h"
#include "engine/learn/tensorboard_writer.h"
#include "engine/learn/trainer.h"
#include "test_envs.h"
#include "tests/wall_clock_metrics.h"

using namespace grove;
using namespace grove::learn;
namespace fs = std::filesystem;

namespace {

std::string temp_dir(const std::string& name) {
  auto d = fs::temp_directory_path() / ("grove_trainer_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d.string();
}

KeyValues ppo_kv() { return {{"net.hidden", "16,16"}, {"rollout_steps", "10"}, {"epochs", "2"}}; }
KeyValues dqn_kv() {
  return {{"net.hidden", "16,16"}, {"steps_per_iteration", "10"}, {"warmup_steps", "20"}, {"batch_size", "16"},
          {"replay_capacity", "1000"}, {"updates_per_iteration", "4"}, {"target_sync_steps", "8"}};
}

std::unique_ptr<Trainer> make_trainer(const std::string& algo, const KeyValues& kv, TrainerOptions opt) {
  set_torch_deterministic(1);
  return std::make_unique<Trainer>(make_algorithm(algo, kv, 2, 1, 11), test::make_vec<test::PointMassEnv>(3), opt);
}

bool wait_for(const std::function<bool()>& pred, double seconds = 20) {
  auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return pred();
}

// Everything of an iteration that must match exactly between runs (not timings).
std::vector<double> fingerprint(const IterationStats& s) {
  std::vector<double> f = {double(s.iteration), double(s.env_steps), double(s.episodes_finished),
                           s.mean_step_reward, s.mean_expert_reward};
  if (s.episodes_finished) f.push_back(s.mean_episode_return);
  for (auto& c : s.components) f.push_back(c.second);
  for (auto& d : s.diagnostics) f.push_back(d.second);
  return f;
}

}  // namespace

TEST(Trainer, RunsToLimitAndWritesLogs) {
  const std::string dir = temp_dir("limit");
  TrainerOptions opt;
  opt.run_dir = dir;
  opt.max_iterations = 6;
  opt.checkpoint_every = 4;
  opt.reward_source = "def reward(): pass";
  opt.project_hash = "abc123";
  auto t = make_trainer("ppo", ppo_kv(), opt);
  t->start();
  t->wait();
  auto s = t->stats();
  EXPECT_EQ(s->state, TrainerState::Finished) << s->error;
  EXPECT_EQ(s->iteration, 6);
  EXPECT_EQ(s->env_steps, 6 * 10 * 3);
  EXPECT_EQ(s->history.size(), 6u);
  EXPECT_GT(s->steps_per_second, 0);
  EXPECT_TRUE(s->has_expert);
  ASSERT_EQ(s->components.size(), 2u);
  EXPECT_DOUBLE_EQ(s->eta_seconds, 0.0);

  auto rows = MetricsLog::read_jsonl(dir + "/metrics.jsonl");
  ASSERT_EQ(rows.size(), 6u);
  bool has_pos = false;
  for (auto& kv : rows[0].values) has_pos |= kv.first == "reward/position";
  EXPECT_TRUE(has_pos);
  EXPECT_TRUE(fs::exists(dir + "/metrics.csv"));
  int event_files = 0;
  for (auto& e : fs::directory_iterator(dir + "/tensorboard")) {
    ++event_files;
    auto events = read_event_file(e.path().string());
    EXPECT_EQ(events.size(), 7u);  // file_version + 6
  }
  EXPECT_EQ(event_files, 1);
  // latest at 6 (final), prev at 4, best somewhere.
  CheckpointStore store(dir + "/checkpoints");
  auto latest = store.load_latest();
  ASSERT_TRUE(latest);
  EXPECT_EQ(latest->ckpt.meta["iteration"], 6);
  EXPECT_EQ(latest->ckpt.meta["project_hash"], "abc123");
  EXPECT_EQ(latest->ckpt.blobs.at("reward_program"), "def reward(): pass");
  EXPECT_TRUE(latest->ckpt.blobs.count("env_state"));
  EXPECT_EQ(load_checkpoint_file(store.previous_path()).meta["iteration"], 4);
  EXPECT_TRUE(fs::exists(store.best_path()));

  // A checkpoint rebuilds the policy for play: same actions as the trained algorithm.
  std::string meta;
  auto policy = load_algorithm_from_checkpoint(store.latest_path(), &meta);
  EXPECT_EQ(policy->name(), "ppo");
  EXPECT_EQ(policy->iterations(), 6);
  EXPECT_NE(meta.find("abc123"), std::string::npos);
  EXPECT_EQ(policy->act({0.3f, 0.1f}, 1, true), t->algorithm().act({0.3f, 0.1f}, 1, true));
  fs::remove_all(dir);
}

TEST(Trainer, PauseResumeStopAndCommandsBetweenIterations) {
  const std::string dir = temp_dir("commands");
  TrainerOptions opt;
  opt.run_dir = dir;
  opt.checkpoint_every = 0;
  auto t = make_trainer("ppo", ppo_kv(), opt);

  // The hooks run on the trainer thread, never during an iteration: record the
  // iteration counter they see and check it is consistent with the snapshots.
  std::vector<int64_t> weight_iters;
  std::map<std::string, double> last_weights;
  t->set_weights_hook([&](const std::map<std::string, double>& w) {
    weight_iters.push_back(t->stats()->iteration);
    last_weights = w;
  });
  std::vector<std::string> swapped;
  t->set_reward_swap_hook([&](const std::string& src) -> std::string {
    if (src == "bad") return "syntax error at line 1";
    swapped.push_back(src);
    return "";
  });
  t->start();
  ASSERT_TRUE(wait_for([&] { return t->stats()->iteration >= 2; }));
  t->pause();
  ASSERT_TRUE(wait_for([&] { return t->stats()->state == TrainerState::Paused; }));
  const int64_t paused_at = t->stats()->iteration;
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(t->stats()->iteration, paused_at);  // no progress while paused

  // Commands sent while paused are applied (in order) while paused.
  t->set_reward_weights({{"position", 2.0}});
  t->swap_reward_program("bad");
  t->swap_reward_program("def reward(): return 1");
  t->request_checkpoint();
  ASSERT_TRUE(wait_for([&] {
    for (auto& m : t->stats()->messages)
      if (m.find("checkpoint written") != std::string::npos) return true;
    return false;
  }));
  EXPECT_TRUE(fs::exists(dir + "/checkpoints/latest.ckpt"));
  EXPECT_EQ(t->stats()->iteration, paused_at);
  ASSERT_EQ(weight_iters.size(), 1u);
  EXPECT_EQ(weight_iters[0], paused_at);
  EXPECT_EQ(last_weights.at("position"), 2.0);
  ASSERT_EQ(swapped.size(), 1u);
  bool saw_reject = false;
  for (auto& m : t->stats()->messages) saw_reject |= m.find("syntax error at line 1") != std::string::npos;
  EXPECT_TRUE(saw_reject);

  t->resume_training();
  ASSERT_TRUE(wait_for([&] { return t->stats()->iteration >= paused_at + 2; }));
  EXPECT_EQ(t->stats()->state, TrainerState::Running);
  t->stop();
  auto s = t->stats();
  EXPECT_EQ(s->state, TrainerState::Stopped);
  EXPECT_FALSE(t->running());
  // Stop wrote a final checkpoint at the last iteration, with the swapped program and weights.
  auto ck = load_checkpoint_file(dir + "/checkpoints/latest.ckpt");
  EXPECT_EQ(ck.meta["iteration"].get<int64_t>(), s->iteration);
  EXPECT_EQ(ck.blobs.at("reward_program"), "def reward(): return 1");
  EXPECT_EQ(ck.meta["reward_weights"]["position"], 2.0);
  fs::remove_all(dir);
}

TEST(Trainer, SnapshotsAreConsistent) {
  TrainerOptions opt;  // no run dir: no files
  opt.max_iterations = 30;
  auto t = make_trainer("ppo", ppo_kv(), opt);
  t->start();
  int64_t last_iter = -1;
  while (true) {
    auto s = t->stats();
    // Each snapshot is internally consistent and never goes backwards.
    EXPECT_EQ(s->history.size(), static_cast<size_t>(s->iteration));
    EXPECT_EQ(s->env_steps, s->iteration * 30);
    if (!s->history.empty()) {
      EXPECT_EQ(s->history.back()->iteration, s->iteration);
      EXPECT_EQ(s->last.iteration, s->iteration);
    }
    EXPECT_GE(s->iteration, last_iter);
    last_iter = s->iteration;
    if (s->state == TrainerState::Finished || s->state == TrainerState::Failed) break;
  }
  t->wait();
  EXPECT_EQ(t->stats()->state, TrainerState::Finished);
}

// Acceptance 4: train N iterations uninterrupted vs k, stop, new objects, resume,
// N - k more; every metric of every iteration identical.
// Env-state hooks as an integrator would wire them (here over the test envs' own API).
void wire_env_hooks(Trainer& t, int* saves, int* loads) {
  t.set_env_state_hooks(
      [saves](env::VecEnv& v) {
        ++*saves;
        std::string out;
        for (int i = 0; i < v.num_envs(); ++i) {
          std::string s = dynamic_cast<ResumableEnv&>(v.env(i)).save_env_state();
          out += std::to_string(s.size()) + ":" + s;
        }
        return out;
      },
      [loads](env::VecEnv& v, const std::string& state) {
        ++*loads;
        size_t pos = 0;
        for (int i = 0; i < v.num_envs(); ++i) {
          const size_t colon = state.find(':', pos);
          const size_t n = std::stoul(state.substr(pos, colon - pos));
          dynamic_cast<ResumableEnv&>(v.env(i)).load_env_state(state.substr(colon + 1, n));
          pos = colon + 1 + n;
        }
      });
}

void check_resume_equals_uninterrupted(const std::string& algo, const KeyValues& kv, bool hooks = false) {
  const int N = 8, K = 3;
  const std::string dir_a = temp_dir("resume_a_" + algo), dir_b = temp_dir("resume_b_" + algo);
  std::vector<std::vector<double>> full, split;
  {
    TrainerOptions opt;
    opt.run_dir = dir_a;
    opt.max_iterations = N;
    auto t = make_trainer(algo, kv, opt);
    t->run_blocking();
    for (auto& s : t->stats()->history) full.push_back(fingerprint(*s));
  }
  {
    TrainerOptions opt;
    opt.run_dir = dir_b;
    opt.max_iterations = K;
    auto t = make_trainer(algo, kv, opt);
    int saves = 0, loads = 0;
    if (hooks) wire_env_hooks(*t, &saves, &loads);
    t->run_blocking();
    if (hooks) {
      EXPECT_GT(saves, 0);
    }
    for (auto& s : t->stats()->history) split.push_back(fingerprint(*s));
  }
  {
    TrainerOptions opt;
    opt.run_dir = dir_b;
    opt.max_iterations = N;
    // Fresh objects; a different construction seed proves nothing leaks from it.
    set_torch_deterministic(77);
    auto t = std::make_unique<Trainer>(make_algorithm(algo, kv, 2, 1, 4242), test::make_vec<test::PointMassEnv>(3), opt);
    int saves = 0, loads = 0;
    if (hooks) wire_env_hooks(*t, &saves, &loads);
    std::string report;
    ASSERT_TRUE(t->resume(&report)) << report;
    if (hooks) {
      EXPECT_EQ(loads, 1);
    }
    EXPECT_EQ(t->stats()->iteration, K);
    EXPECT_EQ(t->stats()->history.size(), static_cast<size_t>(K));
    t->run_blocking();
    auto h = t->stats()->history;
    ASSERT_EQ(h.size(), static_cast<size_t>(N));
    for (size_t i = K; i < h.size(); ++i) split.push_back(fingerprint(*h[i]));
  }
  ASSERT_EQ(full.size(), split.size());
  for (size_t i = 0; i < full.size(); ++i) EXPECT_EQ(full[i], split[i]) << "iteration " << i + 1;
  // The metrics log of the resumed run has N rows, the same iterations.
  auto rows_a = MetricsLog::read_jsonl(dir_a + "/metrics.jsonl"), rows_b = MetricsLog::read_jsonl(dir_b + "/metrics.jsonl");
  ASSERT_EQ(rows_b.size(), static_cast<size_t>(N));
  for (int i = 0; i < N; ++i) {
    EXPECT_EQ(rows_b[i].iteration, i + 1);
    for (size_t k = 0; k < rows_a[i].values.size(); ++k) {
      const auto& name = rows_a[i].values[k].first;
      if (grove::test::is_wall_clock_metric(name)) continue;
      const double va = rows_a[i].values[k].second, vb = rows_b[i].values[k].second;
      if (std::isnan(va)) EXPECT_TRUE(std::isnan(vb)) << name;
      else EXPECT_EQ(va, vb) << name << " iteration " << i + 1;
    }
  }
  fs::remove_all(dir_a);
  fs::remove_all(dir_b);
}

TEST(Trainer, ResumeEqualsUninterruptedPpo) { check_resume_equals_uninterrupted("ppo", ppo_kv()); }
TEST(Trainer, ResumeEqualsUninterruptedDqn) { check_resume_equals_uninterrupted("dqn", dqn_kv()); }
TEST(Trainer, ResumeEqualsUninterruptedThroughEnvHooks) { check_resume_equals_uninterrupted("ppo", ppo_kv(), true); }

TEST(Trainer, CorruptLatestFallsBackToPrevious) {
  const std::string dir = temp_dir("corrupt");
  TrainerOptions opt;
  opt.run_dir = dir;
  opt.max_iterations = 4;
  opt.checkpoint_every = 2;
  make_trainer("ppo", ppo_kv(), opt)->run_blocking();  // latest @4, prev @2
  // Flip one byte in the middle of latest.
  const std::string latest = dir + "/checkpoints/latest.ckpt";
  std::string b = read_file_bytes(latest);
  b[b.size() / 2] ^= 0x40;
  std::ofstream(latest, std::ios::binary | std::ios::trunc) << b;

  opt.max_iterations = 5;
  auto t = make_trainer("ppo", ppo_kv(), opt);
  std::string report;
  ASSERT_TRUE(t->resume(&report));
  EXPECT_NE(report.find(latest), std::string::npos) << report;
  EXPECT_NE(report.find("rejected"), std::string::npos) << report;
  EXPECT_EQ(t->stats()->iteration, 2);  // from latest.prev
  t->run_blocking();
  EXPECT_EQ(t->stats()->iteration, 5);

  // Another algorithm cannot resume this run.
  auto other = std::make_unique<Trainer>(make_algorithm("dqn", dqn_kv(), 2, 1, 1), test::make_vec<test::PointMassEnv>(3), opt);
  EXPECT_THROW(other->resume(), std::runtime_error);
  fs::remove_all(dir);
}

// A hash mismatch asks the project which settings differ: none (a key only added) resumes,
// a changed value refuses and the message names it; without the callback any mismatch refuses.
TEST(Trainer, ProjectMismatchIsJudgedKeyByKey) {
  const std::string dir = temp_dir("project_diff");
  TrainerOptions opt;
  opt.run_dir = dir;
  opt.max_iterations = 2;
  opt.checkpoint_every = 1;
  opt.project_hash = "hash-a";
  opt.project_settings = "stored settings";
  make_trainer("ppo", ppo_kv(), opt)->run_blocking();

  opt.max_iterations = 3;
  opt.project_hash = "hash-b";
  std::string seen;
  opt.project_differences = [&](const std::string& stored) {
    seen = stored;
    return std::vector<std::string>{};
  };
  auto compatible = make_trainer("ppo", ppo_kv(), opt);
  ASSERT_TRUE(compatible->resume());
  EXPECT_EQ(seen, "stored settings");
  EXPECT_EQ(compatible->stats()->iteration, 2);

  opt.project_differences = [](const std::string&) { return std::vector<std::string>{"sim.seed: 1 -> 2"}; };
  try {
    make_trainer("ppo", ppo_kv(), opt)->resume();
    FAIL() << "a changed setting must refuse the resume";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("sim.seed: 1 -> 2"), std::string::npos) << e.what();
  }
  opt.project_differences = nullptr;
  EXPECT_THROW(make_trainer("ppo", ppo_kv(), opt)->resume(), std::runtime_error);
  fs::remove_all(dir);
}

// `best` is kept in memory when the smoothed return improves and written with the next
// `latest`, not on every improving iteration; what lands on disk is the best iteration's state.
TEST(Trainer, BestIsWrittenAtCheckpointCadence) {
  const std::string dir = temp_dir("best_cadence");
  TrainerOptions opt;
  opt.run_dir = dir;
  opt.max_iterations = 12;
  opt.checkpoint_every = 10;
  auto t = make_trainer("ppo", ppo_kv(), opt);
  const std::string best = dir + "/checkpoints/best.ckpt";
  std::vector<bool> on_disk;
  std::vector<double> smoothed;
  t->set_iteration_hook([&](const TrainerStats& s) {
    on_disk.push_back(fs::exists(best));
    smoothed.push_back(s.smoothed_return);
  });
  t->run_blocking();
  ASSERT_EQ(on_disk.size(), 12u);
  // Episodes (and so a best) appear well before the first checkpoint at iteration 10.
  ASSERT_TRUE(std::isfinite(smoothed[5])) << "episodes must finish early for the test to mean anything";
  for (int i = 0; i < 9; ++i) EXPECT_FALSE(on_disk[i]) << "iteration " << i + 1;
  EXPECT_TRUE(on_disk[9]);  // written with latest at iteration 10
  ASSERT_TRUE(fs::exists(best));
  const Checkpoint c = load_checkpoint_file(best);
  double top = -1e300;
  for (double v : smoothed)
    if (std::isfinite(v)) top = std::max(top, v);
  EXPECT_DOUBLE_EQ(c.meta["best_smoothed_return"].get<double>(), top);
  EXPECT_DOUBLE_EQ(c.meta["smoothed_return"].get<double>(), top);  // the state of the best iteration
  fs::remove_all(dir);
}

TEST(Trainer, ResumeWithoutCheckpointStartsFresh) {
  TrainerOptions opt;
  opt.run_dir = temp_dir("fresh");
  opt.max_iterations = 1;
  auto t = make_trainer("ppo", ppo_kv(), opt);
  EXPECT_FALSE(t->resume());
  t->run_blocking();
  EXPECT_EQ(t->stats()->iteration, 1);
  fs::remove_all(opt.run_dir);
}
