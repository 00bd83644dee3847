#include "engine/env/step_batch.h"

#include <algorithm>

#include "engine/model/body_state.h"

namespace grove::env {

void StepBatch::resize(int n_, int bodies_, int dofs_) {
  n = std::max(0, n_);
  bodies = std::max(0, bodies_);
  dofs = std::max(0, dofs_);
  body_states.assign(static_cast<size_t>(n) * bodies * model::kBodyStateWidth, 0.0f);
  dof_pos.assign(static_cast<size_t>(n) * dofs, 0.0f);
  dof_vel.assign(static_cast<size_t>(n) * dofs, 0.0f);
  contacts.assign(static_cast<size_t>(n) * bodies, 0.0f);
  progress.assign(static_cast<size_t>(n), 0.0f);
}

}  // namespace grove::env
