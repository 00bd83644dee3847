// TEMPORARY stand-in for StepBatch::resize until engine/env defines it (see
// engine/learn/CMakeLists.txt).
#include "engine/env/step_batch.h"

namespace grove::env {

void StepBatch::resize(int n_, int bodies_, int dofs_) {
  n = n_;
  bodies = bodies_;
  dofs = dofs_;
  body_states.assign(static_cast<size_t>(n) * bodies * 13, 0.0f);
  dof_pos.assign(static_cast<size_t>(n) * dofs, 0.0f);
  dof_vel.assign(static_cast<size_t>(n) * dofs, 0.0f);
  contacts.assign(static_cast<size_t>(n) * bodies, 0.0f);
  progress.assign(n, 0.0f);
}

}  // namespace grove::env
