#include "engine/pose/retarget.h"

#include <algorithm>
#include <utility>

namespace grove::pose {

namespace {

// Candidate model joints per logical angle, with the sign from our convention to the joint's.
std::vector<std::pair<std::string, double>> candidates(const std::string& logical) {
  const bool right = logical.rfind("right_", 0) == 0;
  const std::string side = right ? "right_" : "left_";
  const std::string what = logical.substr(side.size());
  const double away = right ? -1.0 : 1.0;  // humanoid15: +x rotation moves a left limb outward
  if (what == "knee") return {{side + "knee", 1}};
  if (what == "elbow") return {{side + "elbow", 1}};
  if (what == "hip_pitch") return {{side + "hip_pitch", 1}, {side + "hip_y", -1}};
  if (what == "shoulder_pitch") return {{side + "shoulder_pitch", 1}, {side + "shoulder_y", -1}};
  if (what == "ankle") return {{side + "ankle", 1}, {side + "ankle_pitch", 1}, {side + "ankle_y", -1}};
  if (what == "wrist_pitch") return {{side + "wrist_pitch", 1}, {side + "wrist", 1}, {side + "wrist_y", -1}};
  if (what == "hip_abd") return {{side + "hip_roll", 1}, {side + "hip_abd", 1}, {side + "hip_x", away}};
  if (what == "shoulder_abd")
    return {{side + "shoulder_roll", 1}, {side + "shoulder_abd", 1}, {side + "shoulder_x", away}};
  return {};
}

}  // namespace

Retarget retarget(const JointAngles& angles, const model::ModelSpec* spec) {
  Retarget r;
  for (const std::string& name : seed_joint_order()) {
    RetargetEntry e;
    e.logical = name;
    auto it = angles.radians.find(name);
    e.present = it != angles.radians.end();
    e.raw = e.present ? it->second : 0.0;
    e.clamped = e.raw;
    if (spec) {
      for (const auto& [joint, sign] : candidates(name)) {
        auto j = std::find_if(spec->joints.begin(), spec->joints.end(),
                              [&](const model::JointSpec& s) { return s.name == joint && s.type == model::JointType::Hinge; });
        if (j == spec->joints.end()) continue;
        e.model_joint = joint;
        e.sign = sign;
        e.limited = j->limited;
        e.lo = j->range_lo, e.hi = j->range_hi;
        break;
      }
    }
    double v = e.sign * e.raw;
    if (!e.model_joint.empty()) {
      ++r.mapped;
      if (e.limited) {
        const double c = std::clamp(v, e.lo, e.hi);
        e.was_clamped = c != v;
        v = c;
      }
    }
    e.model_value = v;
    e.clamped = e.sign * v;  // sign is +-1
    r.theta_raw.push_back(float(e.raw));
    r.theta.push_back(float(e.clamped));
    r.entries.push_back(e);
  }
  return r;
}

}  // namespace grove::pose
