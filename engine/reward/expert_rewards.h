// Expert rewards for the benchmark tasks (seed 000 C.2), tracked independently of the
// training reward to compute the reward distance:
//   ant_forward:   r = forward velocity of the root body (world +x by default)
//   humanoid_bow:  r = exp(-((a - 90 deg) / 30 deg)^2), a the angle between the spine
//                  (torso -> head, else pelvis -> head) and the thighs
//                  (hip -> knee, both legs averaged): 180 standing, 90 at a right-angle bow.
#pragma once

#include <memory>
#include <string>

#include "engine/env/step_batch.h"
#include "engine/reward/program/reward_inputs.h"

namespace grove::reward {

std::unique_ptr<env::BatchReward> make_ant_forward_expert(int forward_axis = 0);
// Throws std::invalid_argument when the model lacks pelvis/head/thigh/shin-like bodies.
std::unique_ptr<env::BatchReward> make_humanoid_bow_expert(const RewardModelInfo& info);
// By task name ("ant_forward", "humanoid_bow"); nullptr when there is none.
std::unique_ptr<env::BatchReward> make_expert_reward(const std::string& task, const RewardModelInfo& info);

// The torso-to-thigh angle in degrees of one env (row) of a batch, for tests and tools.
double torso_thigh_angle_deg(const RewardModelInfo& info, const env::StepBatch& b, int row);

}  // namespace grove::reward
