#include "engine/reward/program/reward_inputs.h"

#include "engine/model/body_state.h"
#include "engine/model/kinematics.h"

#include <cmath>
#include <sstream>

#include "engine/model/model_spec.h"

namespace grove::reward {

int RewardModelInfo::body_index(const std::string& n) const {
  for (size_t i = 0; i < body_names.size(); ++i)
    if (body_names[i] == n) return static_cast<int>(i);
  return -1;
}

namespace {
using V3 = std::array<double, 3>;
}  // namespace

RewardModelInfo reward_model_info(const model::ModelSpec& spec) {
  RewardModelInfo info;
  info.name = spec.name;
  // The defined pose through the model's own forward kinematics (joints at their ref values).
  const std::vector<float> rest = model::forward_kinematics(spec, model::default_dof_positions(spec));
  for (size_t i = 0; i < spec.bodies.size(); ++i) {
    info.body_names.push_back(spec.bodies[i].name);
    info.body_parents.push_back(spec.bodies[i].parent);
    {
      const model::BodyStateView v(rest.data(), static_cast<int>(spec.bodies.size()));
      info.rest_pos.push_back({v.pos(static_cast<int>(i), 0), v.pos(static_cast<int>(i), 1), v.pos(static_cast<int>(i), 2)});
    }
  }
  // Dofs in sim/world.h order: hinge/slide 1, ball 3 (x/y/z), free and fixed none.
  for (const auto& j : spec.joints) {
    std::array<double, 2> range{0.0, 0.0};
    if (j.limited) range = {j.range_lo, j.range_hi};
    if (j.type == model::JointType::Hinge || j.type == model::JointType::Slide) {
      info.dof_names.push_back(j.name);
      info.dof_range.push_back(range);
    } else if (j.type == model::JointType::Ball) {
      for (const char* ax : {"_x", "_y", "_z"}) {
        info.dof_names.push_back(j.name + ax);
        info.dof_range.push_back(range);
      }
    }
  }
  return info;
}

RewardModelInfo humanoid15_info() {
  RewardModelInfo info;
  info.name = "humanoid15";
  struct B { const char* name; int parent; V3 pos; };
  // Standing, facing +x, left = +y, arms hanging at the sides.
  const B bodies[] = {
      {"pelvis", -1, {0, 0, 0.95}},          {"torso", 0, {0, 0, 1.18}},
      {"head", 1, {0, 0, 1.52}},             {"right_upper_arm", 1, {0, -0.18, 1.40}},
      {"right_lower_arm", 3, {0, -0.18, 1.12}}, {"right_hand", 4, {0, -0.18, 0.87}},
      {"left_upper_arm", 1, {0, 0.18, 1.40}},  {"left_lower_arm", 6, {0, 0.18, 1.12}},
      {"left_hand", 7, {0, 0.18, 0.87}},      {"right_thigh", 0, {0, -0.09, 0.90}},
      {"right_shin", 9, {0, -0.09, 0.50}},     {"right_foot", 10, {0, -0.09, 0.09}},
      {"left_thigh", 0, {0, 0.09, 0.90}},      {"left_shin", 12, {0, 0.09, 0.50}},
      {"left_foot", 13, {0, 0.09, 0.09}}};  // lint: not a body state
  for (const auto& b : bodies) {
    info.body_names.push_back(b.name);
    info.body_parents.push_back(b.parent);
    info.rest_pos.push_back(b.pos);
    if (b.parent >= 0)
      for (const char* ax : {"_x", "_y", "_z"}) {
        info.dof_names.push_back(std::string(b.name) + ax);
        info.dof_range.push_back({-M_PI, M_PI});
      }
  }
  return info;
}

std::string canonical_signature(const std::string& name) {
  std::string s = "def " + name + "(";
  for (size_t i = 0; i < kRewardInputs.size(); ++i) {
    if (i) s += ", ";
    s += std::string(kRewardInputs[i]) + ": Tensor";
  }
  return s + ") -> Tuple[Tensor, Dict[str, Tensor]]:";
}

std::string describe_inputs(const RewardModelInfo& info) {
  std::ostringstream o;
  const size_t B = info.body_names.size(), D = info.dof_names.size();
  o << "The reward function receives these tensors, batched over N parallel environments "
       "(float32, same device):\n"
    << "- body_pos: [N, " << B << ", 3] world position of each body in metres\n"
    << "- body_rot: [N, " << B << ", 4] world orientation of each body as a quaternion (x, y, z, w)\n"
    << "- body_vel: [N, " << B << ", 3] world linear velocity of each body in m/s\n"
    << "- body_ang_vel: [N, " << B << ", 3] world angular velocity of each body in rad/s\n"
    << "- dof_pos: [N, " << D << "] joint angles in radians\n"
    << "- dof_vel: [N, " << D << "] joint angular velocities in rad/s\n"
    << "- contacts: [N, " << B << "] 1.0 where the body touches the ground or another body, else 0.0\n"
    << "- progress: [N] progress of the episode from 0.0 (start) to 1.0 (end)\n"
    << "The z axis points up; the character starts facing +x, with its left side towards +y.\n\n";
  o << "The body order of the " << info.name << " model (index in dimension 1 of the body tensors):\n\n```\n";
  o << "BODY_NAMES = [\n";
  for (size_t i = 0; i < B; ++i)
    o << "    \"" << info.body_names[i] << "\",  # " << i << "\n";
  o << "]\n```\n";
  if (D > 0) {
    o << "\nThe joint (dof) order (index in dimension 1 of dof_pos and dof_vel):\n\n```\n";
    for (size_t i = 0; i < D; ++i) o << i << ": " << info.dof_names[i] << "\n";
    o << "```\n";
  }
  return o.str();
}

}  // namespace grove::reward
