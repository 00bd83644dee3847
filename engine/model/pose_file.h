// Pose files: a character pose as JSON, independent of the simulator.
//
//   {"root_pos": [x, y, z], "root_quat_wxyz": [w, x, y, z], "joints": {"name": value, ...}}
//
// "joints" is keyed by dof name (kinematics.h: hinge/slide by joint name, ball dofs as
// NAME_x/_y/_z), values in radians (hinge, ball) or metres (slide). Missing dofs keep
// the model's defined value (default_dof_positions); missing root fields keep the root
// body's defined pose. Unknown dof names are errors naming them; a value outside a
// limited joint's range is an error giving the range (no silent clamping). All failures
// throw ModelError naming the file.
#pragma once

#include <string>
#include <vector>

#include "engine/model/model_error.h"
#include "engine/model/model_spec.h"

namespace grove::model {

struct Pose {
  Vec3 root_pos{0, 0, 0};
  Quat root_quat = kIdentityQuat;  // w, x, y, z
  std::vector<double> dofs;        // dof_layout(spec) order
};

// The model's defined pose: body 0's pos/quat and default_dof_positions.
Pose default_pose(const ModelSpec& spec);

Pose pose_from_json(const std::string& text, const ModelSpec& spec, const std::string& name = "pose");
Pose load_pose(const std::string& path, const ModelSpec& spec);
std::string pose_to_json(const ModelSpec& spec, const Pose& pose);  // pretty, every dof listed
void save_pose(const std::string& path, const ModelSpec& spec, const Pose& pose);

}  // namespace grove::model
