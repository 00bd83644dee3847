// Motion clips: the text-annotated motion library's file format (issue 16, item 3).
//
// One clip per JSON file (`NAME.clip.json`), 50 Hz by default:
//   {
//     "format": "grove-motion-clip", "version": 1,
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
//     "keypoints": [[[x, y, z] x 4], ...]        // world positions of the keypoint bodies, m
//   }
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
  int frames() const { return (int)root_pos.size(); }
  double seconds() const { return fps > 0 ? frames() / fps : 0.0; }
};

void write_clip(const MotionClip& clip, const std::string& path);
// expected_joints > 0: the joint count the reader requires (29 for the G1).
MotionClip read_clip(const std::string& path, int expected_joints = 0);

}  // namespace grove::robot
