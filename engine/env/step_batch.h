// StepBatch and BatchReward: the torch-free contract between environments and
// reward programs. A VecEnv fills one StepBatch for all N envs after a step and
// hands it to a BatchReward once (reward/ implements BatchReward with TorchScript).
#pragma once

#include <string>
#include <vector>
#include "engine/model/body_state.h"

namespace grove::env {

// Row-major float32 arrays, batched over n envs, in model body / dof order.
struct StepBatch {
  int n = 0;
  int bodies = 0;
  int dofs = 0;
  std::vector<float> body_states;   // [n, bodies, kBodyStateWidth]: pos xyz, quat xyzw, linvel, angvel
  std::vector<float> dof_pos;       // [n, dofs]
  std::vector<float> dof_vel;       // [n, dofs]
  std::vector<float> contacts;      // [n, bodies] 1 = in contact
  std::vector<float> progress;      // [n] episode progress in [0, 1]
  void resize(int n_, int bodies_, int dofs_);
};

// Totals and named components, each [n].
struct RewardTerms {
  std::vector<float> total;
  std::vector<std::string> names;
  std::vector<std::vector<float>> values;
};

class BatchReward {
 public:
  virtual ~BatchReward() = default;
  virtual RewardTerms evaluate(const StepBatch& batch) = 0;
  virtual std::vector<std::string> component_names() const = 0;
  // Changes whenever the function itself changes (a program swapped in, a term added), so
  // that whatever was computed from it (plan/key_pose.h) can be recomputed; 0 = never.
  virtual int version() const { return 0; }
};

}  // namespace grove::env
