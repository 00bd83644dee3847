// The sim-to-sim walker as a motion-library source (issue 16, item 3): Unitree's policy walking the
// ODE G1 under a grid of velocity commands, each successful rollout a MotionClip with 3-4
// templated descriptions.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/robot/motion_clip.h"
#include "engine/robot/policy_adapter.h"
#include "engine/robot/robot_rig.h"
#include "engine/robot/torch_policy.h"

namespace grove::robot {

struct WalkerCommand {
  double vx = 0, vy = 0, wz = 0;  // m/s, m/s, rad/s
};

// Forward/backward at several speeds, turning both ways (in place and while walking),
// sidestepping both ways, and standing still: 120 commands within Unitree's max_cmd
// (0.8, 0.5, 1.57).
std::vector<WalkerCommand> walker_grid();
// 3-4 paraphrased descriptions of a command, the choice and order fixed by `seed`.
std::vector<std::string> describe_walk(const WalkerCommand& c, uint64_t seed);
// A short file-name slug, e.g. "fwd0.45_left0.30".
std::string walk_slug(const WalkerCommand& c);

// Rolls the policy for warmup + seconds and keeps the last `seconds` at the policy rate as a
// clip (keypoints: the wrist-yaw and ankle-roll bodies). *fell tells whether the rollout fell
// (the clip is then not part of the library).
MotionClip record_walker_clip(RobotRig& rig, PolicyAdapter& adapter, TorchPolicy& policy, const WalkerCommand& cmd,
                              double seconds, double warmup, bool* fell);

}  // namespace grove::robot
