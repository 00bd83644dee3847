// Parts: the background Trainer (engine/learn/trainer.h): start for N iterations, pause,
// resume, stop (with a checkpoint), stats snapshots into the Training panel, play best.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "app/studio/commands.h"
#include "app/studio/parts.h"
#include "engine/env/weighted_reward.h"
#include "engine/project/run_configs.h"
#include "engine/reward/combined_reward.h"
#include "engine/env/task_registry.h"
#include "engine/env/vec_env.h"
#include "engine/learn/hyperparams.h"
#include "engine/learn/trainer.h"
#include "engine/reward/reward_program.h"

namespace grove::studio {
namespace {

TrainingView::Phase phase_of(learn::TrainerState s) {
  using P = TrainingView::Phase;
  switch (s) {
    case learn::TrainerState::Idle: return P::Idle;
    case learn::TrainerState::Running: return P::Running;
    case learn::TrainerState::Paused: return P::Paused;
    case learn::TrainerState::Finished: return P::Done;
    case learn::TrainerState::Stopped: return P::Done;
    case learn::TrainerState::Failed: return P::Failed;
  }
  return P::Idle;
}

}  // namespace

void Parts::train_start(const project::Project& p, int iterations, StudioState& st) {
  if (source_.empty()) throw std::runtime_error("no reward yet: author one first");
  if (trainer_ && trainer_->running()) throw std::runtime_error("training is already running");
  stop_play();
  auto& tv = st.training;
  // The project's task through the task registry; every env gets its own program instance
  // (TorchScript modules are used by one thread at a time) behind the studio's weights.
  train_rewards_.clear();
  for (int i = 0; i < std::max(1, tv.num_envs); ++i) train_rewards_.push_back(make_reward());
  // The task exactly as `grove run` builds it (run_configs.h); each env gets its reward below.
  env::TaskConfig tc = project::task_config(p, spec_, train_rewards_.front().combined);
  env::VecEnvOptions vo;
  vo.num_envs = std::max(1, tv.num_envs);
  vo.workers = std::max(1, p.sim.workers);
  vo.deterministic = p.sim.deterministic;
  std::vector<std::shared_ptr<env::BatchReward>> envs_reward;
  std::vector<std::shared_ptr<env::WeightedReward>> rewards;
  for (auto& r : train_rewards_) {
    envs_reward.push_back(r.combined);
    rewards.push_back(r.weighted);
  }
  auto venv = std::make_unique<env::VecEnv>(
      [tc, envs_reward](int i) {
        env::TaskConfig c = tc;
        c.reward = envs_reward[static_cast<size_t>(i) % envs_reward.size()];
        return env::make_task(c);
      },
      vo);
  // Solver settings: the learning rate and the per-env steps of an iteration, under the
  // key names of the chosen solver.
  learn::KeyValues kv;
  char lr[32];
  std::snprintf(lr, sizeof lr, "%.9g", tv.learning_rate);
  std::string steps = std::to_string(std::max(1, tv.steps_per_iteration));
  if (tv.solver == "ppo") {
    kv["learning_rate"] = lr;
    kv["rollout_steps"] = steps;
  } else if (tv.solver == "sac") {
    kv["actor_lr"] = lr;
    kv["critic_lr"] = lr;
    kv["steps_per_iteration"] = steps;
  } else {
    kv["learning_rate"] = lr;
    kv["steps_per_iteration"] = steps;
  }
  auto algo = learn::make_algorithm(tv.solver, kv, venv->obs_dim(), venv->act_dim(),
                                    static_cast<uint64_t>(p.sim.seed));
  learn::TrainerOptions o;
  o.max_iterations = iterations;
  o.seed = static_cast<uint64_t>(p.sim.seed);
  o.reward_source = source_;
  o.reward_weights = weight_of_;
  o.checkpoint_every = 5;
  // Runs go beside the project's other runs: <output.dir>/studio-<name>.
  o.run_dir = (std::filesystem::path(p.resolve(p.output.dir)) / ("studio-" + p.name)).string();
  trainer_.reset();
  trainer_ = std::make_unique<learn::Trainer>(std::move(algo), std::move(venv), o);
  trainer_->set_weights_hook([rewards](const std::map<std::string, double>& w) {
    for (auto& r : rewards) r->set_weights(w);
  });
  reward::RewardModelInfo info = info_;
  trainer_->set_reward_swap_hook([rewards, info](const std::string& source) -> std::string {
    try {
      // One sandbox child for all envs (its calls are serialised).
      std::shared_ptr<env::BatchReward> program(reward::RewardProgram::create_sandboxed(source, info).release());
      for (auto& r : rewards) r->swap_program(program);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  });
  trainer_->start();
  project_.solver.name = tv.solver;
  if (iterations > 0) project_.solver.iterations = iterations;
  train_target_ = iterations;
  trainer_seen_ = -1;
  trainer_messages_ = 0;
  tv.phase = TrainingView::Phase::Running;
  tv.iteration = 0;
  tv.target_iterations = iterations;
  tv.run_dir = o.run_dir;
  tv.returns.clear();
  tv.components.clear();
  log_(Level::Info, "training " + tv.solver + (iterations ? " for " + std::to_string(iterations) + " iterations" : "") +
                        " into " + o.run_dir);
}

void Parts::train_control(int op, bool checkpoint, StudioState& st) {
  if (!trainer_) throw std::runtime_error("no training run");
  if (op == TrainControl::Pause) trainer_->pause();
  if (op == TrainControl::Resume) trainer_->resume_training();
  if (op == TrainControl::Stop) {
    st.training.phase = TrainingView::Phase::Stopping;
    stop_training(checkpoint);
  }
}

// Stop = finish the iteration, write a checkpoint, join (the Trainer's promise).
void Parts::stop_training(bool checkpoint) {
  if (!trainer_ || !trainer_->running()) return;
  if (checkpoint) trainer_->request_checkpoint();
  trainer_->stop();
  log_(Level::Info, "training stopped" + std::string(checkpoint ? " (checkpoint written)" : ""));
}

// The best checkpoint (else the latest) acting deterministically in one env of the task.
void Parts::play_best(StudioState& st) {
  if (trainer_ && trainer_->running()) {
    if (train_target_ > 0 && st.training.iteration >= train_target_) trainer_->wait();  // ending by itself
    else throw std::runtime_error("play best: stop training first");
  }
  namespace fs = std::filesystem;
  fs::path dir = fs::path(st.training.run_dir) / "checkpoints";
  std::string path;
  for (const char* name : {"best.ckpt", "latest.ckpt"})
    if (path.empty() && fs::exists(dir / name)) path = (dir / name).string();
  if (path.empty()) throw std::runtime_error("play best: no checkpoint in " + dir.string());
  std::shared_ptr<learn::Algorithm> algo(learn::load_algorithm_from_checkpoint(path).release());
  stop_play();
  stop_preview();
  preview_on_ = false;
  st.preview.on = false;
  env::TaskConfig tc = project::task_config(project_, spec_, make_reward().combined);
  std::shared_ptr<env::Env> e(env::make_task(tc).release());
  double dt = 1.0 / project_.sim.control_hz;
  play_stop_ = false;
  play_ = std::thread([this, algo, e, dt] {
    try {
      env::Info info;
      std::vector<float> obs = e->reset(static_cast<uint64_t>(project_.sim.seed), env::ResetOptions{false}, &info);
      auto next = std::chrono::steady_clock::now();
      while (!play_stop_) {
        env::StepResult r = e->step(algo->act(obs, 1, true));
        obs = r.obs;
        if (r.terminated || r.truncated) obs = e->reset(static_cast<uint64_t>(project_.sim.seed), env::ResetOptions{false}, &info);
        {
          std::lock_guard<std::mutex> lock(play_mu_);
          play_states_ = e->world().body_states();
          ++play_version_;
        }
        next += std::chrono::microseconds(static_cast<int64_t>(dt * 1e6));
        std::this_thread::sleep_until(next);
      }
    } catch (const std::exception& ex) {
      std::lock_guard<std::mutex> lock(play_mu_);
      play_error_ = ex.what();
    }
  });
  log_(Level::Info, "playing " + path);
}

void Parts::stop_play() {
  play_stop_ = true;
  if (play_.joinable()) play_.join();
}

void Parts::poll_training(StudioState& st) {
  {
    std::lock_guard<std::mutex> lock(play_mu_);
    if (play_version_ != play_seen_ && !play_states_.empty()) {
      play_seen_ = play_version_;
      st.viewport.body_states = play_states_;
      st.viewport.source = "policy";
      ++st.viewport.version;
    }
    if (!play_error_.empty()) {
      log_(Level::Error, "play best: " + play_error_);
      play_error_.clear();
    }
  }
  if (!trainer_) return;
  auto s = trainer_->stats();
  if (!s) return;
  auto& tv = st.training;
  tv.phase = phase_of(s->state);
  tv.iteration = s->iteration;
  tv.env_steps = s->env_steps;
  tv.elapsed_s = s->elapsed_seconds;
  tv.eta_s = s->eta_seconds;
  tv.progress = train_target_ > 0 ? std::min(1.0, double(s->iteration) / train_target_) : 0.0;
  tv.status = s->error.empty() ? std::string(learn::to_string(s->state)) : s->error;
  if (s->iteration == trainer_seen_) return;
  // New iterations: append their rows to the curves.
  for (const auto& row : s->history) {
    if (!row || row->iteration <= trainer_seen_) continue;
    const learn::IterationStats& it = *row;
    tv.returns.push(std::isfinite(it.mean_episode_return) ? static_cast<float>(it.mean_episode_return)
                                                          : static_cast<float>(it.mean_step_reward));
    for (const auto& [name, value] : it.components) {
      ComponentView* c = nullptr;
      for (auto& x : tv.components)
        if (x.name == name) c = &x;
      if (!c) {
        tv.components.push_back(ComponentView{name, 1.0, Ring(600)});
        c = &tv.components.back();
      }
      c->values.push(static_cast<float>(value));
    }
  }
  trainer_seen_ = s->iteration;
  for (; trainer_messages_ < s->messages.size(); ++trainer_messages_)
    log_(Level::Info, "trainer: " + s->messages[trainer_messages_]);
  if (!s->last_checkpoint.empty()) {
    bool known = false;
    for (auto& c : tv.checkpoints) known |= c.path == s->last_checkpoint && c.iteration == s->iteration;
    if (!known) {
      CheckpointView c;
      c.path = s->last_checkpoint;
      c.iteration = s->iteration;
      c.score = s->smoothed_return;
      c.best = c.path.find("best") != std::string::npos;
      tv.checkpoints.push_back(c);
    }
  }
}

}  // namespace grove::studio
