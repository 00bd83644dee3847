// Kinematics of a ModelSpec without a simulator (torch-free, ODE-free): the dof
// layout, forward kinematics into GROVE body states, and the standing height.
//
// Dof layout (the same order as sim::World's dofs): joints in ModelSpec order;
// hinge and slide give 1 dof named after the joint; ball gives 3 dofs named
// NAME_x, NAME_y, NAME_z holding intrinsic x-y-z Euler angles (rotation
// Rx(a) * Ry(b) * Rz(c) in the body's joint frame); free and fixed joints give none
// (the root pose is passed separately). Unnamed joints are called "joint<index>".
//
// Joint values follow MJCF: a hinge at value q rotates the body by (q - ref) about
// its axis through the joint anchor, a slide translates by (q - ref) along the axis;
// so default_dof_positions() (= ref, ball 0) reproduces the model's defined pose.
// Several joints on one body apply in order, each in the frame left by the previous
// one (MuJoCo's convention).
#pragma once

#include <string>
#include <vector>

#include "engine/model/body_state.h"
#include "engine/model/model_spec.h"

namespace grove::model {

struct DofInfo {
  std::string name;
  int joint = -1;       // index into ModelSpec::joints
  int component = 0;    // 0 for hinge/slide; 0, 1, 2 (x, y, z) for ball
  JointType type = JointType::Hinge;
  bool limited = false;
  double lo = 0.0, hi = 0.0;  // the joint's range (radians / metres)
};

std::vector<DofInfo> dof_layout(const ModelSpec& spec);
std::vector<std::string> dof_names(const ModelSpec& spec);
int dof_index(const ModelSpec& spec, const std::string& name);  // -1 when absent
// The dof values of the defined pose (hinge/slide ref, ball 0).
std::vector<double> default_dof_positions(const ModelSpec& spec);

struct BodyPose {
  Vec3 pos{0, 0, 0};
  Quat quat = kIdentityQuat;  // w, x, y, z
};

// World poses of all bodies. `dof_positions` has dof_layout(spec).size() entries (or
// is empty for the defined pose). The root (body 0) is placed at root_pos / root_quat;
// the overload without them keeps body 0 where the model puts it.
std::vector<BodyPose> body_poses(const ModelSpec& spec, const std::vector<double>& dof_positions,
                                 const Vec3& root_pos, const Quat& root_quat_wxyz);
std::vector<BodyPose> body_poses(const ModelSpec& spec, const std::vector<double>& dof_positions);

// GROVE body states [bodies x kBodyStateWidth] (sim/world.h layout): pos xyz, quat xyzw, then zero
// linear and angular velocities.
std::vector<float> forward_kinematics(const ModelSpec& spec, const std::vector<double>& dof_positions,
                                      const Vec3& root_pos, const Quat& root_quat_wxyz);
std::vector<float> forward_kinematics(const ModelSpec& spec, const std::vector<double>& dof_positions);

// World-frame z extent (lowest, highest point) of the body geoms (world geoms and
// visual-only geoms excluded unless there is nothing else) at the given poses.
struct ZExtent {
  double lo = 0.0, hi = 0.0;
  bool empty = true;
};
ZExtent geom_z_extent(const ModelSpec& spec, const std::vector<BodyPose>& poses);
// The same per body (empty for a body without geoms).
std::vector<ZExtent> body_z_extents(const ModelSpec& spec, const std::vector<BodyPose>& poses);

// Top minus bottom of the body geoms at the defined pose (0 if there are none).
double standing_height(const ModelSpec& spec);

}  // namespace grove::model
