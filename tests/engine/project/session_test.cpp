// The engine session (engine/project/session.h) is the studio's path; run_project is the
// CLI's. Trained from the same project they must optimise the same reward with the same
// settings: identical metrics for every deterministic iteration. Also the session's weights,
// program swap and play loop, and the run folder's layout.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include <unistd.h>

#include "engine/learn/metrics_log.h"
#include "engine/learn/trainer.h"
#include "engine/project/project_file.h"
#include "engine/project/run_folder.h"
#include "engine/project/run_pipeline.h"
#include "engine/project/session.h"
#include "engine/project/training.h"
#include "tests/temp_cleanup.h"
#include "tests/wall_clock_metrics.h"
#include "engine/model/body_state.h"

namespace grove::project {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  explicit TempDir(const std::string& name)
      : dir(fs::temp_directory_path() / ("grove_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    test::TempCleanup::remove_at_exit(dir);
  }
  const fs::path& path() const { return dir; }
  fs::path dir;
};

// The quickstart, trained with PPO on a small budget (2 envs, short rollouts).
Project small_training(const fs::path& dir) {
  Project p = load_project(std::string(GROVE_SOURCE_DIR) + "/projects/quickstart.toml");
  p.model.path = p.resolve(p.model.path);
  p.output.dir = (dir / "runs").string();
  p.output.video = false;
  p.solver.name = "ppo";
  p.solver.iterations = 3;
  p.solver.eval_episodes = 1;
  p.solver.ppo.rollout_steps = 16;
  p.solver.ppo.minibatches = 2;
  p.solver.ppo.epochs = 2;
  p.sim.num_envs = 2;
  p.sim.deterministic = true;
  p.task.episode_seconds = 1.0;
  p.file = (dir / "project.toml").string();
  return p;
}

// Every logged value except the wall-clock ones (throughput, phase times).
std::vector<std::vector<std::pair<std::string, double>>> metrics(const std::string& run_dir) {
  std::vector<std::vector<std::pair<std::string, double>>> out;
  for (const auto& row : learn::MetricsLog::read_jsonl(RunFolder(run_dir).metrics_jsonl())) {
    std::vector<std::pair<std::string, double>> v{{"iteration", double(row.iteration)},
                                                  {"env_steps", double(row.env_steps)}};
    for (const auto& kv : row.values)
      if (!grove::test::is_wall_clock_metric(kv.first)) v.push_back(kv);
    out.push_back(std::move(v));
  }
  return out;
}

void wait_for(Training& t) {
  for (int i = 0; i < 6000 && t.running(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  t.wait();
}

TEST(Session, StudioSessionAndRunProjectTrainIdentically) {
  TempDir tmp("session_same");
  const fs::path dir = tmp.path();
  Project p = small_training(dir);

  // The studio's way: a session authors, changes two weights, trains in the background.
  Session s(p);
  reward::AuthorResult a = s.author();
  ASSERT_TRUE(a.ok) << a.message;
  ASSERT_TRUE(s.set_program(a.source, a.author, a.provenance).ok);
  ASSERT_FALSE(s.components().empty());
  s.set_weight("language", 0.5);
  s.set_weight("language/" + s.components().front(), 2.5);
  Training& t = s.start_training(3);
  wait_for(t);
  ASSERT_EQ(t.stats()->state, learn::TrainerState::Finished) << t.stats()->error;
  const auto studio = metrics(s.run_dir());
  ASSERT_EQ(studio.size(), 3u);

  // Saved and run headless like `grove run saved.toml`.
  const std::string saved = (dir / "saved.toml").string();
  save_project(s.project(), saved);
  Project q = load_project(saved);
  EXPECT_DOUBLE_EQ(q.reward.w_language, 0.5);
  RunOptions o;
  o.runs_root = (dir / "cli").string();
  RunResult r = run_project(q, o);
  const auto cli = metrics(r.run_dir);
  ASSERT_EQ(cli.size(), studio.size());
  for (size_t i = 0; i < cli.size(); ++i) {
    ASSERT_EQ(cli[i].size(), studio[i].size()) << "iteration " << i;
    for (size_t k = 0; k < cli[i].size(); ++k) {
      EXPECT_EQ(cli[i][k].first, studio[i][k].first);
      const double a = cli[i][k].second, b = studio[i][k].second;
      EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b)))
          << cli[i][k].first << " at iteration " << i << ": grove run " << a << ", studio session " << b;
    }
  }
  // The weights really changed the reward: a run without them differs.
  Project plain = load_project(saved);
  plain.reward.w_language = 1.0;
  plain.reward.component_weights.clear();
  o.runs_root = (dir / "plain").string();
  const auto other = metrics(run_project(plain, o).run_dir);
  bool differs = false;
  for (size_t i = 0; i < other.size() && i < cli.size(); ++i)
    for (size_t k = 0; k < other[i].size() && k < cli[i].size(); ++k)
      differs |= other[i][k].first == "step_reward" && other[i][k].second != cli[i][k].second;
  EXPECT_TRUE(differs) << "the weights left step_reward unchanged";

  // Play: the session's loop over the best checkpoint of its run folder.
  EXPECT_NE(s.start_play(s.run_dir()).find("best.ckpt"), std::string::npos);
  uint64_t version = 0;
  std::vector<float> states;
  std::string error;
  for (int i = 0; i < 200 && !s.play_snapshot(&version, &states, &error); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  s.stop_play();
  EXPECT_TRUE(error.empty()) << error;
  EXPECT_EQ(states.size(), s.spec()->bodies.size() * model::kBodyStateWidth);
}

TEST(Session, RejectsWhatItCannotDo) {
  TempDir tmp("session_reject");
  Project p = small_training(tmp.path());
  Session s(p);
  EXPECT_THROW(s.start_training(1), ProjectError);  // no program yet
  EXPECT_THROW(s.set_weight("nonsense", 1.0), std::invalid_argument);
  reward::ValidationResult v = s.set_program("def broken(:\n", "untrusted", "test");
  EXPECT_FALSE(v.ok);
  EXPECT_FALSE(s.has_program());
  EXPECT_THROW(s.start_play(s.run_dir()), ProjectError);  // nothing trained
  Project bad = p;
  bad.model.path = (tmp.path() / "no_such_model.xml").string();
  try {
    Session missing(bad);
    FAIL() << "a missing model was accepted";
  } catch (const ProjectError& e) {
    EXPECT_NE(std::string(e.what()).find("model.path"), std::string::npos) << e.what();
  }
}

// The run folder's layout is the Trainer's: what it writes is where RunFolder reads.
TEST(RunFolder, NamesWhatTheTrainerAndRunsWrite) {
  TempDir tmp("session_folder");
  Project p = small_training(tmp.path());
  p.solver.iterations = 1;
  RunOptions o;
  o.runs_root = (tmp.path() / "runs").string();
  RunResult r = run_project(p, o);
  const RunFolder f(r.run_dir);
  for (const std::string& path : {f.project_file(), f.reward_program(1), f.metrics_csv(), f.metrics_jsonl(),
                                  f.result_states(), f.latest_checkpoint()})
    EXPECT_TRUE(fs::exists(path)) << path;
  EXPECT_EQ(f.latest_reward_program(), f.reward_program(1));
  EXPECT_EQ(RunFolder::studio_dir(p), (fs::path(p.resolve(p.output.dir)) / "studio-quickstart").string());
  EXPECT_EQ(RunFolder(tmp.path().string()).latest_reward_program(), "");
}

}  // namespace
}  // namespace grove::project
