// Pose2CLIP inputs from body states.
//
// Euler angles per body (the 15x3 input of seed 000 D.1): for each body, its
// rotation relative to its parent body, R_local = R_parent^T R_body (the root:
// its global rotation), from the world-frame quaternions of the body states
// (x, y, z, w). Each R_local is written as XYZ Euler angles (ax, ay, az) with
//   R_local = Rx(ax) * Ry(ay) * Rz(az)
// (intrinsic x, then y, then z; scipy's "XYZ"), ay in [-pi/2, pi/2], ax and az in
// (-pi, pi]. At ay = +-pi/2 (gimbal lock) az is set to 0.
//
// Pose2CLIP-M input (SMPL, 24 joints + root height): the model's bodies are
// matched to SMPL joints by name (smpl_joint_for_body); matched joints get the
// body's local Euler angles, the rest zero; then the root body's height (z).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/model/body_state.h"
#include "engine/model/model_spec.h"

namespace grove::reward::score {

inline constexpr int kSmplJoints = 24;
extern const char* const kSmplJointNames[kSmplJoints];

// Quaternion (x, y, z, w) -> XYZ Euler as defined above.
std::array<double, 3> quat_to_euler_xyz(double x, double y, double z, double w);
// XYZ Euler -> quaternion (x, y, z, w); inverse of quat_to_euler_xyz.
std::array<double, 4> euler_xyz_to_quat(double ax, double ay, double az);

// body_states: [bodies x kBodyStateWidth]. Returns bodies * 3 floats.
std::vector<float> body_euler_angles(const model::ModelSpec& spec, const float* body_states);
// SMPL joint index (0..23) a body stands for, or -1 (name heuristics:
// pelvis/root, torso/chest/spine, head, neck, {left,right}_{thigh,shin,foot,
// upper_arm,lower_arm,hand} and their SMPL spellings).
int smpl_joint_for_body(const std::string& body_name);
// 24 * 3 + 1 floats.
std::vector<float> smpl_pose_input(const model::ModelSpec& spec, const float* body_states);

// Input vector of a Pose2CLIP variant: "pose2clip" (bodies x 3) or "pose2clip-m" (73).
std::vector<float> pose2clip_input(const std::string& variant, const model::ModelSpec& spec,
                                   const float* body_states);
int pose2clip_input_dim(const std::string& variant, const model::ModelSpec& spec);

}  // namespace grove::reward::score
