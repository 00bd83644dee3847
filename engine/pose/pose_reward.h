// Pose to motion (issue 15 item 4): a pose from a photo becomes a "hold this pose" reward
// program (TorchScript, the reward interface of reward/program/reward_inputs.h). The program scores
// the joints the photo shows (angles present in the retarget, mapped onto the model), grouped
// into arms and legs:
//   arms / legs = mean over the group's joints of (exp(-e^2 / 2) + exp(-e^2 / 0.2)) / 2, e = q - q_photo
//   total = mean of the groups present.
// Balance is not in the program: the skill task's combined reward adds the posture terms
// (reward/posture_reward.h: head height, capture point, stance, upright) and gates the program
// by "up", as for every standing skill, so the planner and PPO hold the pose on their feet.
#pragma once

#include <string>

#include "engine/pose/retarget.h"
#include "engine/reward/program/reward_inputs.h"

namespace grove::pose {

// The program's source. `source` names the photo in its docstring. Throws std::invalid_argument
// when no angle of the photo maps onto a joint of the model.
std::string pose_hold_program(const Retarget& retarget, const reward::RewardModelInfo& info,
                              const std::string& source);
// The instruction text that goes with it ("hold the pose in <file>"): the skill checks and
// the posture mode read it (a standing skill).
std::string pose_hold_instruction(const std::string& source);

}  // namespace grove::pose
