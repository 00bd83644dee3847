#include "engine/plan/biped_joints.h"

#include "engine/plan/predictive_sampler.h"

namespace grove::plan {

BipedJoints::BipedJoints(const model::ModelSpec& spec) {
  dof = actuator_dof_indices(spec);
  owned.assign(spec.actuators.size(), 0);
  mass.resize(spec.bodies.size());
  for (size_t b = 0; b < spec.bodies.size(); ++b) mass[b] = spec.bodies[b].mass;
  home.resize(spec.actuators.size());
  kp.resize(spec.actuators.size());
  auto joint_name = [&](size_t a) -> const std::string* {
    const int j = spec.actuators[a].joint;
    return j >= 0 && j < static_cast<int>(spec.joints.size()) ? &spec.joints[static_cast<size_t>(j)].name : nullptr;
  };
  for (size_t a = 0; a < spec.actuators.size(); ++a) {
    const int j = spec.actuators[a].joint;
    home[a] = j >= 0 && j < static_cast<int>(spec.joints.size()) ? spec.joints[static_cast<size_t>(j)].ref : 0.0;
    kp[a] = spec.actuators[a].kp;
    const std::string* n = joint_name(a);
    if (n && *n == "abdomen_x") abdomen_x = static_cast<int>(a), owned[a] = 1;
    if (n && *n == "abdomen_y") abdomen_y = static_cast<int>(a), owned[a] = 1;
  }
  const char* sides[2] = {"left", "right"};
  supported = true;
  for (int s = 0; s < 2; ++s) {
    const std::string p = sides[s];
    Leg& l = legs[s];
    auto act = [&](const std::string& joint, char mark) {
      for (size_t a = 0; a < spec.actuators.size(); ++a) {
        const std::string* n = joint_name(a);
        if (n && *n == joint) {
          owned[a] = mark;
          return static_cast<int>(a);
        }
      }
      supported = false;
      return -1;
    };
    l.hip_x = act(p + "_hip_x", 1);
    l.hip_y = act(p + "_hip_y", 1);
    l.hip_z = act(p + "_hip_z", 1);
    l.knee = act(p + "_knee", 1);
    l.ankle_x = act(p + "_ankle_x", 1);
    l.ankle_y = act(p + "_ankle_y", 1);
    l.ankle_z = act(p + "_ankle_z", 2);
    l.thigh = spec.body_index(p + "_thigh");
    l.foot = spec.body_index(p + "_foot");
    if (l.thigh < 0 || l.foot < 0) supported = false;
  }
}

void BipedJoints::corrections(const std::vector<double>& u, const std::vector<char>& mark,
                              std::vector<double>& offset) const {
  offset.assign(u.size(), 0.0);
  for (size_t a = 0; a < u.size() && a < mark.size(); ++a)
    if (mark[a]) offset[a] = u[a] - home[a];
}

void BipedJoints::apply_corrections(const std::vector<char>& mark, const std::vector<double>& offset,
                                    std::vector<double>& u) const {
  for (size_t a = 0; a < u.size() && a < mark.size(); ++a)
    if (mark[a]) u[a] = (mark[a] == 2 ? home[a] : u[a]) + offset[a];
}

LegStep BipedJoints::read_step(const sim::World& world, const std::vector<double>& u,
                               const std::vector<char>& owned_joints) const {
  thread_local std::vector<double> offset, q;
  thread_local std::vector<float> bodies;
  corrections(u, owned_joints, offset);
  bodies.resize(mass.size() * model::kBodyStateWidth);
  world.body_states(bodies.data());
  world.dof_positions(q);
  LegStep s;
  s.t = world.time();
  s.bodies = &bodies;
  s.q = &q;
  s.offset = &offset;
  return s;
}

}  // namespace grove::plan
