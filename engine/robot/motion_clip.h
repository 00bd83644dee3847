// Motion clips: the text-annotated motion library's file format (issue 16, item 3).
//
// One clip per JSON file (`NAME.clip.json`), 50 Hz by default:
//   {
//     "format": "grove-motion-clip", "version": 2,
//     "robot": "g1_29dof", "source": "sim2sim_walker", "fps": 50,
//     "command": [vx, vy, yaw_rate],            // source-specific, optional
//     "joint_names": [29 names],                 // order of every q / qd row
//     "keypoint_names": ["left_wrist", "right_wrist", "left_ankle", "right_ankle"],
//     "descriptions": ["walk forward slowly", ...],   // 3-4 paraphrases
//     "paraphrases": ["walk forward tardily", ...],   // optional: WordNet rewordings, held out for tests
//     "root_pos":  [[x, y, z], ...],             // frames x 3, world, m (root body frame origin)
//     "root_quat": [[w, x, y, z], ...],          // frames x 4, world from root
//     "q":  [[29 values], ...],                  // joint angles, rad
//     "qd": [[29 values], ...],                  // joint velocities, rad/s
//     "keypoints": [[[x, y, z] x 4], ...],       // world positions of the keypoint bodies, m
//     // version 2:
//     "q_target": [[29 values], ...],            // the PD target held over the policy period that
//                                                // ended at this frame (the robot reached q under it)
//     "pd": {"kp": [29], "kd": [29], "pd_hz": 200, "physics_hz": 400}   // the gains it was recorded with
//   }
// Why version 2: q is where the robot *got* under PD, not where PD was told to go; the gap is the
// steady-state error that carried the weight (tau = kp (q_target - q) - kd qd), so PD toward q
// alone sags and falls. Every clip here is made in simulation, so the targets are recorded
// exactly (the walker: motion.pt's targets; key-framed and retargeted clips: the targets played).
// Version 1 files (no "q_target") still read: q_target = q and targets_recorded = false.
// read_clip() checks everything (format, counts per frame against joint_names and
// keypoint_names, finite numbers, non-zero quaternions, at least one description) and throws
// ClipError naming the file, the key and the frame.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace grove::robot {

struct ClipError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct MotionClip {
  std::string robot;
  std::string source;
  double fps = 50.0;
  std::vector<double> command;  // may be empty
  std::vector<std::string> joint_names;
  std::vector<std::string> keypoint_names;
  std::vector<std::string> descriptions;
  std::vector<std::string> paraphrases;  // held-out WordNet rewordings (optional)
  std::vector<std::array<double, 3>> root_pos;
  std::vector<std::array<double, 4>> root_quat;
  std::vector<std::vector<double>> q, qd;
  std::vector<std::vector<std::array<double, 3>>> keypoints;
  // Version 2: the PD targets (frames x joints) and the gains they were held with.
  std::vector<std::vector<double>> q_target;
  std::vector<double> pd_kp, pd_kd;  // per joint_names; empty in version 1 files
  double pd_hz = 0, physics_hz = 0;
  bool targets_recorded = false;     // false: a version 1 file, q_target copied from q
  int frames() const { return (int)root_pos.size(); }
  double seconds() const { return fps > 0 ? frames() / fps : 0.0; }
};

// Writes version 2 (q_target must be present, one row per frame; pd_kp/pd_kd per joint or empty).
void write_clip(const MotionClip& clip, const std::string& path);
// Keeps the first `frames` frames of every per-frame array.
void truncate_clip(MotionClip& clip, int frames);
// expected_joints > 0: the joint count the reader requires (29 for the G1).
MotionClip read_clip(const std::string& path, int expected_joints = 0);

}  // namespace grove::robot
