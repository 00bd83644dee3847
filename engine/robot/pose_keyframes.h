// Poses from images (the pose pipeline of seed 001, `grove pose IMAGE --json`) as key-framed G1
// clips: the anatomical angles (flexion, abduction, forward pitch; engine/pose/joint_angles.h)
// mapped onto the G1's joints, scaled by an amplitude, clamped to the joint limits, with the
// ankles set to keep the feet flat; described from what the pose does.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "engine/model/model_spec.h"
#include "engine/robot/robot_rig.h"

namespace grove::robot {

struct ImagePose {
  std::string name;                       // file stem
  std::string view;                       // front | back | side (pitch is used only from the side)
  std::map<std::string, double> radians;  // the pose pipeline's angles
};

// Reads the "angles" ({name: {"rad": x}}) and "frame.view" of a `grove pose --json` file.
// Throws RobotError naming the file and key.
ImagePose read_image_pose(const std::string& path);

// Absolute G1 targets (robot.joints order); notes receive each clamped joint.
std::vector<double> image_pose_targets(const ImagePose& p, const ResolvedRobot& r, const model::ModelSpec& spec,
                                       double amplitude, std::vector<std::string>* notes = nullptr);

// 3-4 templated descriptions of what the targets do relative to q_bar ("raise both arms out to
// the sides, then lower them"), the wording chosen by seed.
std::vector<std::string> describe_pose_targets(const std::vector<double>& targets, const ResolvedRobot& r, uint64_t seed);

}  // namespace grove::robot
