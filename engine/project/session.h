// Session: one project's engine work, for both front ends. Author a reward for the
// instruction, preview it with the planner, train a policy, play and evaluate it — built
// from the Project and nothing else, so a studio session and `grove run` of the project it
// saves optimise the same reward with the same settings (tests/engine/project/session_test.cpp
// and tests/app/studio_session_test.cpp prove it on the metrics of deterministic iterations).
//
//   the CLI:    run_project (run_pipeline.h) — the blocking run: setup_reward, then
//               Training::run_blocking or the planner, then evaluation, all on one thread.
//   the studio: a Session held by its worker thread — start / pause / stop / stats of the
//               preview, the training and the play loop, each on its own thread, publishing
//               snapshots the UI copies.
// The pieces (reward_setup.h, training.h, policy_player.h, run_configs.h) are the same for
// both; a front end keeps only presentation. Not thread-safe: one thread calls a Session.
#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "engine/plan/preview.h"
#include "engine/project/project_file.h"
#include "engine/project/reward_setup.h"
#include "engine/project/run_observer.h"
#include "engine/reward/author/reward_author.h"
#include "engine/reward/program/reward_inputs.h"
#include "engine/reward/program/validate_program.h"

namespace grove::model { struct ModelSpec; }

namespace grove::project {

class Training;
class PolicyPlayer;

class Session {
 public:
  // Loads the project's model (ProjectError naming model.path and the reason).
  explicit Session(const Project& project);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // The project as the session now has it (instruction, author, weights, solver settings):
  // what "save" writes and what the next preview or training starts from.
  const Project& project() const { return project_; }
  Project& edit_project() { return project_; }
  std::shared_ptr<const model::ModelSpec> spec() const { return spec_; }
  const reward::RewardModelInfo& reward_info() const { return info_; }
  // <output.dir>/studio-<name>: where the studio's runs, renders and LLM transcript go.
  std::string run_dir() const;

  // --- the reward -------------------------------------------------------------------
  // The project's author (reward.author, [llm]) for task.instruction; the LLM transcript goes
  // to run_dir(). A refusal comes back in the result (ok = false), not as an exception.
  reward::AuthorResult author();
  // Validates `source` in the sandbox; when it passes it becomes the session's program
  // (author "offline" runs in process, anything else in a sandbox child) and goes into the
  // preview and the running training. The result says why it failed otherwise.
  reward::ValidationResult set_program(const std::string& source, const std::string& author,
                                       const std::string& provenance);
  bool has_program() const { return !source_.empty(); }
  const std::string& source() const { return source_; }
  const std::string& program_author() const { return author_; }
  const std::vector<std::string>& components() const { return components_; }
  // "language" | "vision" | "task" | "assist" | "posture": the combined reward's weights
  // ([reward] w_*); "language/<component>": a program component's weight
  // ([reward.component_weights]). Into the project, the preview and the training. Throws
  // std::invalid_argument for any other name.
  void set_weight(const std::string& name, double weight);
  double weight(const std::string& name) const;
  // The reward every consumer evaluates: the program with the project's component weights,
  // combined weights, posture layer and expert "task" term (as run_project builds it).
  std::shared_ptr<RunReward> make_reward(RunObserver* observer = nullptr) const;

  // --- preview (plan/preview.h) ---------------------------------------------------------
  // The planner as `grove run` configures it (run_configs.h); callers adjust presentation
  // (real-time pacing, the panel's rollouts and horizon) before start_preview.
  plan::PreviewConfig preview_config() const;
  plan::Preview& start_preview(const plan::PreviewConfig& config);
  plan::Preview* preview() { return preview_.get(); }
  void stop_preview();

  // --- training (training.h) ------------------------------------------------------------
  // iterations > 0: that many; 0: solver.iterations; < 0: until stopped. Into run_dir().
  Training& start_training(int64_t iterations);
  Training* training() { return training_.get(); }
  void stop_training(bool checkpoint);

  // --- play (policy_player.h) -----------------------------------------------------------
  // The best checkpoint (else latest, else the previous one) of `run_folder` acting in one
  // env of the task, paced to real time on its own thread; restarts each episode from
  // sim.seed. Returns the checkpoint used; ProjectError when none loads.
  std::string start_play(const std::string& run_folder);
  void stop_play();
  // The latest body states of the play loop when they changed since `*version`; the error
  // that stopped it, if any.
  bool play_snapshot(uint64_t* version, std::vector<float>* body_states, std::string* error);

  // Stops play, training (with a checkpoint) and preview.
  void shutdown();

 private:
  void focus(plan::Preview& p) const;

  Project project_;
  std::shared_ptr<const model::ModelSpec> spec_;
  reward::RewardModelInfo info_;
  std::string source_, author_, provenance_;
  std::vector<std::string> components_;

  std::shared_ptr<RunReward> preview_reward_;
  std::unique_ptr<plan::Preview> preview_;
  std::unique_ptr<Training> training_;

  std::thread play_;
  std::atomic<bool> play_stop_{false};
  std::mutex play_mu_;
  std::vector<float> play_states_;
  uint64_t play_version_ = 0;
  std::string play_error_;
};

}  // namespace grove::project
