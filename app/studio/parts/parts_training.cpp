// Parts: the session's training (engine/project/training.h): start for N iterations, pause,
// resume, stop (with a checkpoint), stats snapshots into the Training panel, play best.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "app/studio/core/commands.h"
#include "app/studio/parts/parts.h"
#include "engine/learn/trainer.h"
#include "engine/project/session.h"
#include "engine/project/training.h"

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

// What the Training panel shows is the session project's solver section: the same
// values "save" writes and `grove run` of the saved file trains with.
void Parts::show_training_settings(StudioState& st) {
  const project::Project& p = project();
  auto& tv = st.training;
  tv.solver = p.solver.name;
  tv.num_envs = p.sim.num_envs;
  tv.iterations = p.solver.iterations;
  if (p.solver.name == "ppo") {
    tv.learning_rate = p.solver.ppo.learning_rate;
    tv.steps_per_iteration = p.solver.ppo.rollout_steps;
  } else if (p.solver.name == "sac") {
    tv.learning_rate = p.solver.sac.actor_lr;
    tv.steps_per_iteration = p.solver.sac.steps_per_iteration;
  } else if (p.solver.name == "dqn") {
    tv.learning_rate = p.solver.dqn.learning_rate;
    tv.steps_per_iteration = p.solver.dqn.steps_per_iteration;
  } else {  // mpc plans; it has no learning rate
    tv.learning_rate = 0.0;
    tv.steps_per_iteration = 0;
  }
  ++tv.settings_version;
}

void Parts::train_settings(const TrainSettings& c, StudioState& st) {
  if (!session_) throw std::runtime_error("no project open");
  if (session_->training() && session_->training()->running())
    throw std::runtime_error("training settings are locked while a run is going");
  project::Project& sp = session_->edit_project();
  if (!c.solver.empty()) {
    bool known = false;
    for (const auto& s : st.training.solvers) known |= s == c.solver;
    if (!known) throw std::runtime_error("unknown solver '" + c.solver + "' (mpc, ppo, sac or dqn)");
    sp.solver.name = c.solver;
  }
  if (c.num_envs > 0) sp.sim.num_envs = c.num_envs;
  if (c.iterations > 0) sp.solver.iterations = c.iterations;
  const std::string& s = sp.solver.name;
  if (c.learning_rate > 0 && std::isfinite(c.learning_rate)) {
    if (s == "ppo") sp.solver.ppo.learning_rate = c.learning_rate;
    if (s == "sac") sp.solver.sac.actor_lr = sp.solver.sac.critic_lr = c.learning_rate;
    if (s == "dqn") sp.solver.dqn.learning_rate = c.learning_rate;
  }
  if (c.steps_per_iteration > 0) {
    if (s == "ppo") sp.solver.ppo.rollout_steps = c.steps_per_iteration;
    if (s == "sac") sp.solver.sac.steps_per_iteration = c.steps_per_iteration;
    if (s == "dqn") sp.solver.dqn.steps_per_iteration = c.steps_per_iteration;
  }
  show_training_settings(st);
}

// The session's project already holds the panel's settings (train_settings); the session
// assembles the run.
void Parts::train_start(const project::Project& p, int iterations, StudioState& st) {
  if (!session_) throw std::runtime_error("no project open");
  if (!session_->has_program() && project().task.name == "skill")
    throw std::runtime_error("no reward yet: author one first");
  if (session_->training() && session_->training()->running()) throw std::runtime_error("training is already running");
  auto& tv = st.training;
  project::Project& sp = session_->edit_project();
  sp.task.instruction = p.task.instruction;
  if (sp.solver.name == "mpc")
    throw std::runtime_error("the project's solver is mpc, which plans live in the Preview and does not train: "
                             "choose ppo, sac or dqn in the Training panel (script: solver ppo)");
  // A run of N iterations leaves the project's [solver] iterations as they are.
  if (sp.scorer.enabled)
    log_(Level::Warning, "training in the studio has no vision term R_V (the scorer needs the render thread); "
                         "`grove run` of the saved project adds it; the rewards differ by w_vision R_V");
  project::Training* t = nullptr;
  try {
    t = &session_->start_training(iterations > 0 ? iterations : -1);
  } catch (const project::ProjectError& e) {
    throw std::runtime_error(e.what());
  }
  trainer_seen_ = -1;
  trainer_messages_ = 0;
  tv.phase = TrainingView::Phase::Running;
  tv.iteration = 0;
  tv.target_iterations = iterations;
  tv.run_dir = t->run_dir();
  tv.returns.clear();
  tv.components.clear();
  show_training_settings(st);
  log_(Level::Info, "training " + tv.solver + (iterations ? " for " + std::to_string(iterations) + " iterations" : "") +
                        " into " + tv.run_dir);
}

void Parts::train_control(int op, bool checkpoint, StudioState& st) {
  project::Training* t = session_ ? session_->training() : nullptr;
  if (!t) throw std::runtime_error("no training run");
  if (op == TrainControl::Pause) t->pause();
  if (op == TrainControl::Resume) t->resume_training();
  if (op == TrainControl::Stop) {
    st.training.phase = TrainingView::Phase::Stopping;
    const bool was = t->running();
    t->stop(checkpoint);
    if (was) log_(Level::Info, "training stopped" + std::string(checkpoint ? " (checkpoint written)" : ""));
  }
}

// The best checkpoint (else the latest) acting deterministically in one env of the task.
void Parts::play_best(StudioState& st) {
  if (!session_) throw std::runtime_error("no project open");
  project::Training* t = session_->training();
  if (t && t->running()) {
    if (t->target_iterations() > 0 && st.training.iteration >= t->target_iterations()) t->wait();  // ending by itself
    else throw std::runtime_error("play best: stop training first");
  }
  std::string run = st.training.run_dir.empty() ? session_->run_dir() : st.training.run_dir;
  std::string used;
  try {
    used = session_->start_play(run);
  } catch (const project::ProjectError& e) {
    throw std::runtime_error(e.what());
  }
  preview_on_ = false;
  st.preview.on = false;
  log_(Level::Info, "playing " + used);
}

void Parts::poll_training(StudioState& st) {
  if (!session_) return;
  {
    std::vector<float> states;
    std::string error;
    if (session_->play_snapshot(&play_seen_, &states, &error)) {
      st.viewport.body_states = std::move(states);
      st.viewport.contact_points.clear();  // the play snapshot carries states only
      st.viewport.source = "policy";
      ++st.viewport.version;
    }
    if (!error.empty()) log_(Level::Error, "play best: " + error);
  }
  project::Training* trainer = session_->training();
  if (!trainer) return;
  const int64_t target = trainer->target_iterations();
  auto s = trainer->stats();
  if (!s) return;
  auto& tv = st.training;
  tv.phase = phase_of(s->state);
  tv.iteration = s->iteration;
  tv.env_steps = s->env_steps;
  tv.elapsed_s = s->elapsed_seconds;
  tv.eta_s = s->eta_seconds;
  tv.progress = target > 0 ? std::min(1.0, double(s->iteration) / target) : 0.0;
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
