// resolve_robot: a RobotConfig checked against one model, every driven joint mapped to its
// World dof and actuator.
#include <cmath>
#include <cstdio>
#include <map>

#include "engine/model/model_loader.h"
#include "engine/robot/robot_rig.h"

namespace grove::robot {

namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

// Steps of `fine` per tick of `coarse`; both rates must divide exactly.
int ratio(double fine, double coarse, const std::string& what) {
  if (!(coarse > 0) || !std::isfinite(coarse)) throw RobotError(what + " must be a positive rate, got " + num(coarse));
  double r = fine / coarse;
  int n = (int)std::lround(r);
  if (n < 1 || std::fabs(r - n) > 1e-6)
    throw RobotError(what + " = " + num(coarse) + " Hz does not divide " + num(fine) + " Hz evenly");
  return n;
}

}  // namespace

model::ModelSpec load_robot_model(const std::string& path, const RobotConfig& config, bool strict) {
  model::LoadOptions o;
  o.strict = strict;
  o.urdf_floating_base = config.floating_base;
  return model::load_model(path, o);
}

ResolvedRobot resolve_robot(const RobotConfig& c, const model::ModelSpec& s, double physics_hz) {
  ResolvedRobot r;
  r.config = c;
  r.physics_hz = physics_hz;
  if (!(physics_hz > 0) || !std::isfinite(physics_hz))
    throw RobotError("sim.physics_hz must be positive, got " + num(physics_hz));
  r.pd_every = ratio(physics_hz, c.pd_hz, "robot.pd_hz");
  r.policy_every = ratio(physics_hz, c.policy_hz, "robot.policy_hz");
  if (r.policy_every % r.pd_every != 0)
    throw RobotError("robot.policy_hz = " + num(c.policy_hz) + " Hz must divide robot.pd_hz = " + num(c.pd_hz) + " Hz");
  if (!std::isfinite(c.action_scale)) throw RobotError("robot.action_scale is not finite");
  if (c.solver != "exact" && c.solver != "quickstep")
    throw RobotError("robot.solver must be 'exact' or 'quickstep', got '" + c.solver + "'");
  if (c.self_collision != "all" && c.self_collision != "floor")
    throw RobotError("robot.self_collision must be 'all' or 'floor', got '" + c.self_collision + "'");

  // World dof index of every 1-DoF joint (hinge, slide), in joint order.
  std::map<std::string, int> dof_of;
  int d = 0;
  for (const auto& j : s.joints) {
    if (j.type == model::JointType::Hinge || j.type == model::JointType::Slide) dof_of[j.name] = d++;
    else if (j.type == model::JointType::Ball) d += 3;
  }
  std::map<std::string, int> act_of;
  for (size_t a = 0; a < s.actuators.size(); ++a) {
    int ji = s.actuators[a].joint;
    if (ji >= 0 && ji < (int)s.joints.size()) act_of.emplace(s.joints[ji].name, (int)a);
  }
  if (c.joints.empty()) {
    for (const auto& a : s.actuators)
      if (a.joint >= 0 && dof_of.count(s.joints[a.joint].name)) r.joints.push_back(s.joints[a.joint].name);
  } else {
    r.joints = c.joints;
  }
  if (r.joints.empty()) throw RobotError("model '" + s.name + "' has no actuated hinge or slide joints to drive");
  const size_t n = r.joints.size();
  auto per_joint = [&](const std::vector<double>& v, const char* key) {
    if (!v.empty() && v.size() != n)
      throw RobotError(std::string("robot.") + key + " has " + std::to_string(v.size()) + " values for " +
                       std::to_string(n) + " joints");
    for (double x : v)
      if (!std::isfinite(x)) throw RobotError(std::string("robot.") + key + " has a non-finite value");
  };
  per_joint(c.kp, "kp");
  per_joint(c.kd, "kd");
  per_joint(c.default_angles, "default_angles");
  if (c.armature.size() != 1) per_joint(c.armature, "armature");
  for (double x : c.armature)
    if (!std::isfinite(x) || x < 0 || x > 10) throw RobotError("robot.armature values must be in [0, 10] kg m^2, got " + num(x));
  std::map<std::string, int> slot;
  for (size_t i = 0; i < n; ++i) {
    const std::string& name = r.joints[i];
    if (!slot.emplace(name, (int)i).second) throw RobotError("robot.joints names '" + name + "' twice");
    auto di = dof_of.find(name);
    if (di == dof_of.end()) throw RobotError("robot.joints: model '" + s.name + "' has no hinge or slide joint '" + name + "'");
    auto ai = act_of.find(name);
    if (ai == act_of.end()) throw RobotError("robot.joints: joint '" + name + "' has no actuator (no effort limit)");
    const model::ActuatorSpec& a = s.actuators[ai->second];
    r.dof.push_back(di->second);
    r.actuator.push_back(ai->second);
    r.kp.push_back(c.kp.empty() ? a.kp : c.kp[i]);
    r.kd.push_back(c.kd.empty() ? a.kd : c.kd[i]);
    r.q_bar.push_back(c.default_angles.empty() ? 0.0 : c.default_angles[i]);
    r.armature.push_back(c.armature.empty() ? -1.0 : c.armature.size() == 1 ? c.armature[0] : c.armature[i]);
    r.effort.push_back(a.force_limit > 0 ? a.force_limit : std::fabs(a.gear) * std::max(std::fabs(a.ctrl_lo), std::fabs(a.ctrl_hi)));
    if (r.kp.back() < 0 || r.kd.back() < 0) throw RobotError("robot.kp / robot.kd of joint '" + name + "' is negative");
  }
  for (const auto& pj : c.policy_joints) {
    auto it = slot.find(pj);
    if (it == slot.end()) throw RobotError("robot.policy_joints: '" + pj + "' is not one of the driven joints (robot.joints)");
    r.policy_slots.push_back(it->second);
  }
  if (c.adapter != "none" && r.policy_slots.empty())
    throw RobotError("robot.policy_joints is empty: adapter '" + c.adapter + "' needs the joints its actions drive");
  if (c.command.size() != 3) throw RobotError("robot.command needs 3 values [vx, vy, yaw rate], got " + std::to_string(c.command.size()));
  if (c.cmd_scale.size() != 3) throw RobotError("robot.cmd_scale needs 3 values, got " + std::to_string(c.cmd_scale.size()));
  if (!(c.gait_period > 0)) throw RobotError("robot.gait_period must be positive");
  return r;
}

}  // namespace grove::robot
