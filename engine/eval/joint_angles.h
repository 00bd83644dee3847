// Joint angles read back from body states: result trajectories store body poses
// ([frames x bodies x kBodyStateWidth]), not dof positions, so the naturalness figures recover the
// hinge angles from the relative rotation of each body to its parent.
//
// For a body with hinges a_1..a_n (ball joints count as hinges about x, y, z, as in
// model/kinematics.h), R_parent^-1 R_body = R_rest * R(a_1, q_1 - ref_1) ... R(a_n, q_n - ref_n).
// One hinge: the exact signed angle about its axis (the twist part). Several: a damped
// Gauss-Newton fit of the chain to the relative rotation, warm-started from the previous
// frame, which is exact for the x-y-z chains of humanoid15 away from gimbal lock.
// Slide joints are not recovered (their dofs are left out and reported).
#pragma once

#include <vector>

#include "engine/model/body_state.h"
#include "engine/eval/check_model.h"

namespace grove::eval {

struct DofTrack {
  std::vector<const CheckDof*> dofs;  // into SkillCheckModel::joints, body order
  std::vector<double> values;         // [frames x dofs.size()] joint values (radians, ref included)
  int skipped_slides = 0;
};

DofTrack joint_angles(const SkillCheckModel& m, const TrajectoryView& t);

}  // namespace grove::eval
