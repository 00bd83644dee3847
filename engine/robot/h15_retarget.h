// humanoid15 skills retargeted onto the G1 (issue 16 item 3): a humanoid15 trajectory (the body
// states a `grove run` writes to result/states.csv) -> G1 joint targets at the policy rate.
//
// Joint-angle mapping: both models stand with every body frame aligned to the world at rest
// (arms down, legs straight), so each joint's rotation is the parent-to-child rotation of the
// humanoid15 bodies, decomposed in the G1 joint order (hip and shoulder: pitch y, roll x, yaw z;
// waist: yaw z, roll x, pitch y; ankle: pitch y, roll x). Keypoint IK then moves each limb
// (hip or shoulder pitch/roll/yaw plus knee or elbow, damped least squares on a kinematic G1)
// until the G1 wrist or ankle sits where the humanoid15 hand or foot is, relative to the
// shoulder or hip in the torso or pelvis frame and scaled by the limb-length ratio; the ankles
// then take the humanoid15 foot orientation. The error report gives the keypoint error before
// and after the IK (over all four limbs, before the lower-body rule below). Lower body: the G1
// stands on PD, so only the knee flexion is kept (hip and ankle pitch share it, feet flat).
#pragma once

#include <string>
#include <vector>

#include "engine/model/model_spec.h"
#include "engine/robot/robot_rig.h"

namespace grove::robot {

struct H15Trajectory {
  std::string file;
  std::vector<double> time;
  std::vector<std::string> bodies;                 // names in the CSV
  std::vector<std::vector<model::Vec3>> pos;       // [frame][body]
  std::vector<std::vector<model::Quat>> quat;      // [frame][body], w x y z
};

// Reads "# grove states v1" CSV (step, time, <body>_px.._wz). Throws RobotError with file:line.
H15Trajectory read_states_csv(const std::string& path);

struct RetargetReport {
  int frames = 0;
  double mapped_keypoint_m = 0;   // mean wrist/ankle error of the joint-angle mapping alone
  double ik_keypoint_m = 0;       // ... after the keypoint IK
  double max_ik_keypoint_m = 0;
  int clamped = 0;                // joint values clamped to the G1 limits
};

// G1 targets (robot.joints order) resampled to rate_hz.
// ik = false: the joint-angle mapping alone (the report still measures its keypoint error).
std::vector<std::vector<double>> retarget_h15(const H15Trajectory& t, const ResolvedRobot& r, const model::ModelSpec& spec,
                                              double rate_hz, RetargetReport* report, bool ik = true);

}  // namespace grove::robot
