// Body-state batches for dry runs, evaluation and scripted test trajectories.
//
// pose_states() is a small forward kinematics over a RewardModelInfo: each body keeps
// its rest offset from its parent, rotated by the parent's world rotation; each body
// adds a local rotation (axis-angle, radians, in the parent's frame at rest). It only
// needs the names and rest positions, so it works for any loaded model without the
// simulator. Layout of the output: engine/model/body_state.h [bodies x kBodyStateWidth] (pos, quat xyzw, linvel, angvel).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "engine/model/body_state.h"
#include "engine/env/step_batch.h"
#include "engine/reward/program/reward_inputs.h"

namespace grove::reward {

struct Pose {
  std::array<double, 3> root_pos{0, 0, 0};       // offset added to the rest root position
  std::array<double, 3> root_rotvec{0, 0, 0};    // rotation of the whole body about the root
  std::vector<std::array<double, 3>> local;      // per body axis-angle, empty = rest
};

// [bodies x kBodyStateWidth] body states of a pose; velocities from (next - pose) / dt when next is given.
std::vector<float> pose_states(const RewardModelInfo& info, const Pose& pose, const Pose* next = nullptr,
                               double dt = 1.0 / 30.0);

// Puts `states` ([bodies x kBodyStateWidth]) into row `row` of `batch` (which must be sized).
void set_batch_row(env::StepBatch& batch, int row, const std::vector<float>& states, float progress);
// Sizes all arrays of a StepBatch (zero-filled).
void size_batch(env::StepBatch& batch, int n, int bodies, int dofs);

// A batch of n plausible random states (seeded): random joint rotations up to ~35 degrees,
// random heading, root height jitter, velocities from a random next pose, feet contacts,
// progress uniform in [0, 1]. Used for validation dry runs when no real states are given.
env::StepBatch dry_batch(const RewardModelInfo& info, int n, uint64_t seed);

}  // namespace grove::reward
