// Retargeting (seed 001 Task 1.4): the 16 angles in the seed's order as a vector (missing = 0),
// mapped onto a model's joints and clamped to their limits. Both the raw and the clamped
// values are kept. Joint names are looked up in order: the seed's URDF names (right_knee,
// right_hip_pitch, right_hip_roll, ...) with the angle as is, then humanoid15's (right_hip_y,
// right_hip_x, right_shoulder_x, ...) with its sign conventions.
#pragma once

#include <string>
#include <vector>

#include "engine/model/model_spec.h"
#include "engine/pose/joint_angles.h"

namespace grove::pose {

struct RetargetEntry {
  std::string logical;       // seed name, e.g. "right_hip_pitch"
  bool present = false;      // the angle was computed (else 0 is used)
  double raw = 0;            // radians, anatomical convention (joint_angles.h)
  double clamped = 0;        // raw after the model's limits, same convention
  std::string model_joint;   // empty when the model has no such joint
  double sign = 1;           // model value = sign * angle
  double model_value = 0;    // sign * clamped: what a reset writes into the joint
  double lo = 0, hi = 0;     // model limits (radians), when limited
  bool limited = false;
  bool was_clamped = false;
};

struct Retarget {
  std::vector<RetargetEntry> entries;  // seed order (seed_joint_order())
  std::vector<float> theta_raw, theta;  // 16 floats each (seed's Theta before/after clamping)
  int mapped = 0;
};

// spec may be null: no mapping, no clamping.
Retarget retarget(const JointAngles& angles, const model::ModelSpec* spec);

}  // namespace grove::pose
