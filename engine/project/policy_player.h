// PolicyPlayer: a trained policy acting in one env of the project's task with deterministic
// actions — the one play loop behind `grove play` / evaluation (evaluate_policy) and the
// studio's "play best". load_policy picks the checkpoint to play.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/env/env.h"
#include "engine/env/task_registry.h"
#include "engine/project/project_file.h"
#include "engine/project/reward_setup.h"

namespace grove::model { struct ModelSpec; }
namespace grove::learn { class Algorithm; }

namespace grove::project {

// The first checkpoint of `candidates` that loads (missing files are skipped, rejected ones
// named with their reason in `rejected`). algorithm is null when none loaded.
struct LoadedPolicy {
  std::shared_ptr<learn::Algorithm> algorithm;
  std::string path;       // the checkpoint used
  std::string meta;       // its metadata JSON (iteration, env_steps, ...)
  std::vector<std::string> rejected;
};
LoadedPolicy load_policy(const std::vector<std::string>& candidates);

class PolicyPlayer {
 public:
  // reward: the skill task's reward (null for tasks with their own); kept alive here.
  PolicyPlayer(const Project& project, std::shared_ptr<const model::ModelSpec> spec, std::shared_ptr<RunReward> reward,
               std::shared_ptr<learn::Algorithm> algorithm);
  // A new episode from `seed` (randomize: the task's small seeded pose perturbation).
  void reset(uint64_t seed, bool randomize = true);
  // One control step with the policy's deterministic action.
  env::StepResult step();
  env::Env& env() { return *env_; }
  const env::TaskConfig& task() const { return task_; }
  // The world's body states now ([bodies x body_state::kWidth]).
  std::vector<float> body_states() const;

 private:
  std::shared_ptr<RunReward> reward_;
  std::shared_ptr<learn::Algorithm> algorithm_;
  env::TaskConfig task_;
  std::unique_ptr<env::Env> env_;
  std::vector<float> obs_;
};

}  // namespace grove::project
