// Key-framed clips made physical: a joint-target trajectory (image poses, retargeted humanoid15
// skills) played on the G1 rig under PD and recorded as a motion clip, so every clip in the
// library is a motion the simulated robot actually made (its root trajectory, angles,
// velocities and keypoints come from ODE, not from the key frames). Rollouts that fall are
// rejected by the caller.
#pragma once

#include <string>
#include <vector>

#include "engine/robot/motion_clip.h"
#include "engine/robot/robot_rig.h"

namespace grove::robot {

struct KeyframeResult {
  MotionClip clip;
  bool fell = false;
  std::string why;            // when fell
  double max_target_error = 0;  // rad, largest |q - q_target| over the recorded frames
};

// targets: one row of rig.robot().joints targets per policy period. The rig first ramps from its
// default pose to targets[0] over `settle` seconds (not recorded).
KeyframeResult record_keyframe_clip(RobotRig& rig, const std::vector<std::vector<double>>& targets,
                                    const std::string& source, double settle = 1.0);

// A key-framed target trajectory: q_bar -> pose (smoothstep over ramp s) -> hold s -> back to q_bar
// (ramp s), at rate_hz. `pose` holds one target per joint (absolute angles).
std::vector<std::vector<double>> ramp_hold_return(const std::vector<double>& q_bar, const std::vector<double>& pose,
                                                  double ramp, double hold, double rate_hz, bool back = true);

// The rig's PD gains and rates as the clip's "pd" (what its q_target was held with).
void set_recorded_gains(MotionClip& clip, const ResolvedRobot& robot);

// The wrist and ankle keypoints of the rig's current state (world), in keypoint_names order.
std::vector<std::array<double, 3>> rig_keypoints(const RobotRig& rig);
extern const char* const kKeypointBodies[4];
extern const char* const kKeypointNames[4];

}  // namespace grove::robot
