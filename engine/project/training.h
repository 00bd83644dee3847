// Training: the one assembly of a project's reinforcement-learning run, for `grove run` /
// `grove train` (blocking) and the studio (background, with pause / stop / stats).
//
// From the project alone it builds: the VecEnv of the task (sim.num_envs, sim.workers,
// sim.deterministic), LibTorch's determinism, the algorithm with the solver's section
// ([solver.ppo] / [solver.sac] / [solver.dqn]), the trainer options (solver.iterations,
// solver.checkpoint_every, sim.seed, the settings a resume must agree on), the exact-resume
// env-state hooks, the weights hook, the reward-swap hook and the reward-regeneration driver
// of seed 000 C.1 (with a vision scorer and reward.regenerate). Whoever starts a run with the
// same project and reward gets the same trajectory in deterministic mode.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "engine/learn/distributed/dist_options.h"
#include "engine/project/project_file.h"
#include "engine/project/reward_setup.h"
#include "engine/project/run_observer.h"
#include "engine/project/run_result.h"

namespace grove::model { struct ModelSpec; }
namespace grove::learn { class Algorithm; class Trainer; struct TrainerStats; }

namespace grove::project {

class RegenerationDriver;

struct TrainingOptions {
  std::string run_dir;     // "" = write nothing (tests)
  bool resume = false;     // continue from run_dir/checkpoints (call before start / run_blocking)
  int64_t iterations = 0;  // overrides solver.iterations when > 0; < 0 = no limit (the studio's "until stopped")
  // world_size > 1: this process is one rank of a distributed PPO run (DD-PPO over Gloo);
  // sim.num_envs is the total over all ranks, each rank steps num_envs / world_size of them.
  // Only rank 0 should have a run_dir. The constructor waits for every rank to join.
  learn::DistOptions dist;
};

class Training {
 public:
  // reward: the skill task's reward (null for tasks with their own); it lives as long as the
  // Training and receives weight changes and program swaps. Throws ProjectError naming the
  // project's solver section when the algorithm rejects its settings.
  Training(const Project& project, std::shared_ptr<const model::ModelSpec> spec, std::shared_ptr<RunReward> reward,
           const TrainingOptions& options, RunObserver* observer = nullptr);
  ~Training();
  Training(const Training&) = delete;
  Training& operator=(const Training&) = delete;

  // Resume from the run folder's checkpoints (options.resume); messages go to the result.
  void resume(RunResult& result);
  // The CLI: run to the budget on this thread; ProjectError when training failed.
  void run_blocking();
  // The studio: the same run on the trainer's background thread.
  void start();
  void pause();
  void resume_training();
  void stop(bool checkpoint);  // finish the iteration, checkpoint (when asked), join
  void wait();                 // join a run that ends by itself
  bool running() const;
  std::shared_ptr<const learn::TrainerStats> stats() const;

  // Weights between iterations: "language" | "vision" | "task" | "assist" | "posture" (the
  // combined reward's) and "language/<component>" (the program's component weights).
  void set_weights(const std::map<std::string, double>& weights);
  // A new program between iterations (compiled in process for author "offline", in a sandbox
  // otherwise); errors come back in the trainer's messages and the old program stays.
  void swap_program(const std::string& source, const std::string& author);

  learn::Algorithm& algorithm();
  const std::string& run_dir() const { return options_.run_dir; }
  int64_t target_iterations() const { return target_; }

  // After the run: curves, statistics, messages and the reward versions into result.
  void collect(RunResult& result) const;

 private:
  Project project_;
  std::shared_ptr<const model::ModelSpec> spec_;
  std::shared_ptr<RunReward> reward_;
  TrainingOptions options_;
  RunObserver* observer_;
  int64_t target_ = 0;
  std::unique_ptr<RegenerationDriver> regen_;
  std::unique_ptr<learn::Trainer> trainer_;
  std::string swap_author_ = "untrusted";  // the author of the program being swapped in
  double wall_seconds_ = 0.0;
};

// What a distributed run needs of the project (ppo; sim.num_envs divisible by the world
// size); throws ProjectError naming the key. Nothing to check for one process.
void check_distributed(const Project& project, const learn::DistOptions& dist);

// The weights map a trainer stores in its checkpoints and hands to set_weights: the combined
// reward's five weights and every component weight of [reward.component_weights].
std::map<std::string, double> training_weights(const Project& project);

}  // namespace grove::project
