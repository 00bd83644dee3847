#include "engine/robot/robot_rig.h"

#include <algorithm>
#include <cmath>

#include "engine/model/body_state.h"
#include "engine/model/spatial.h"

namespace grove::robot {

using model::Quat;
using model::Vec3;

std::shared_ptr<model::ModelSpec> rig_spec(const model::ModelSpec& spec, const ResolvedRobot& robot) {
  auto s = std::make_shared<model::ModelSpec>(spec);
  s->option.timestep = 1.0 / robot.physics_hz;
  for (size_t i = 0; i < robot.joints.size() && i < robot.armature.size(); ++i)
    if (robot.armature[i] >= 0) s->joints[s->joint_index(robot.joints[i])].armature = robot.armature[i];
  bool has_floor = false;
  for (int g : s->world_geoms) has_floor |= s->geoms[g].type == model::GeomType::Plane;
  if (!has_floor) {
    model::GeomSpec f;
    f.name = "floor";
    f.type = model::GeomType::Plane;
    f.size = {20, 20, 1};
    f.rgba = {0.8f, 0.8f, 0.8f, 1.0f};
    f.where.element = "floor added by the robot rig";
    s->world_geoms.push_back((int)s->geoms.size());
    s->geoms.push_back(f);
  }
  for (int g : s->world_geoms)
    if (s->geoms[g].type == model::GeomType::Plane) s->geoms[g].friction[0] = robot.config.floor_friction;
  if (robot.config.self_collision == "floor") {
    // Robot geoms in category 2 colliding with category 1; world geoms the other way round:
    // (cat1 & col2) || (cat2 & col1) holds for robot-world pairs only.
    for (const auto& b : s->bodies)
      for (int g : b.geoms)
        if (s->geoms[g].contype || s->geoms[g].conaffinity) s->geoms[g].contype = 2, s->geoms[g].conaffinity = 1;
    for (int g : s->world_geoms)
      if (s->geoms[g].contype || s->geoms[g].conaffinity) s->geoms[g].contype = 1, s->geoms[g].conaffinity = 2;
  }
  return s;
}

RobotRig::RobotRig(const model::ModelSpec& spec, ResolvedRobot robot, int solver_iterations)
    : robot_(std::move(robot)) {
  sim::WorldOptions wo;
  wo.solver_iterations = solver_iterations;
  wo.exact_solver = robot_.config.solver == "exact";
  world_ = std::make_unique<sim::World>(rig_spec(spec, robot_), wo);
  ctrl_.assign(world_->actuator_count(), 0.0);
  reset();
}

namespace {

// Lowest world z over the colliding geoms of a pose (spheres exactly, meshes by their vertices,
// other shapes by their bounding sphere).
double lowest_point(const model::ModelSpec& s, const std::vector<float>& st) {
  double lo = 1e300;
  for (size_t b = 0; b < s.bodies.size(); ++b) {
    const float* x = &st[b * sim::kBodyStateWidth];
    Vec3 p{x[0], x[1], x[2]};
    Quat q = model::row_quat_wxyz(x);
    for (int gi : s.bodies[b].geoms) {
      const model::GeomSpec& g = s.geoms[gi];
      if (g.visual_only || (g.contype == 0 && g.conaffinity == 0)) continue;
      Vec3 gp;
      Quat gq;
      model::compose(p, q, g.pos, g.quat, &gp, &gq);
      if (g.type == model::GeomType::Mesh && g.mesh >= 0) {
        const auto& v = s.meshes[g.mesh].vertices;
        for (size_t k = 0; k + 2 < v.size(); k += 3)
          lo = std::min(lo, model::add(gp, model::qrotate(gq, {v[k], v[k + 1], v[k + 2]}))[2]);
      } else if (g.type != model::GeomType::Plane) {
        double r = g.type == model::GeomType::Sphere ? g.size[0] : model::norm(g.size);
        lo = std::min(lo, gp[2] - r);
      }
    }
  }
  return lo;
}

}  // namespace

void RobotRig::reset() {
  world_->reset();
  std::vector<double> q = world_->dof_positions();
  for (size_t i = 0; i < robot_.dof.size(); ++i) q[robot_.dof[i]] = robot_.q_bar[i];
  world_->set_dof_positions(q);
  std::vector<float> st = world_->body_states();
  double lo = lowest_point(world_->spec(), st);
  if (lo < 1e299) {
    Vec3 p{st[0], st[1], st[2] - lo + 0.001};
    world_->set_root_pose(p, model::row_quat_wxyz(st.data()));
  }
  target_ = robot_.q_bar;
  max_tau_ = 0.0;
  std::fill(ctrl_.begin(), ctrl_.end(), 0.0);
  world_->set_controls(ctrl_, sim::ControlMode::Torque);
}

void RobotRig::set_targets(const std::vector<double>& q_target) {
  if (q_target.size() != target_.size())
    throw RobotError("set_targets: " + std::to_string(q_target.size()) + " targets for " +
                     std::to_string(target_.size()) + " joints");
  for (size_t i = 0; i < target_.size(); ++i) target_[i] = std::isfinite(q_target[i]) ? q_target[i] : robot_.q_bar[i];
}

void RobotRig::pd_tick() {
  const std::vector<double> q = world_->dof_positions(), qd = world_->dof_velocities();
  for (size_t i = 0; i < robot_.dof.size(); ++i) {
    int d = robot_.dof[i];
    double tau = robot_.kp[i] * (target_[i] - q[d]) - robot_.kd[i] * qd[d];
    tau = std::max(-robot_.effort[i], std::min(robot_.effort[i], tau));
    max_tau_ = std::max(max_tau_, std::fabs(tau));
    const auto& a = world_->spec().actuators[robot_.actuator[i]];
    ctrl_[robot_.actuator[i]] = a.gear != 0 ? tau / a.gear : 0.0;
  }
  world_->set_controls(ctrl_, sim::ControlMode::Torque);
}

bool RobotRig::advance(int physics_steps) {
  for (int k = 0; k < physics_steps; ++k) {
    if (world_->steps() % robot_.pd_every == 0) pd_tick();
    if (world_->step() != sim::Status::Ok) return false;
  }
  return true;
}

RootState RobotRig::root() const {
  std::vector<float> st = world_->body_states();
  RootState r;
  r.pos = {st[0], st[1], st[2]};
  r.quat = model::qnormalized(model::row_quat_wxyz(st.data()));
  r.angvel_world = model::row_vec3(st.data(), model::body_state::kAngVel);
  const Quat inv = model::qconj(r.quat);
  r.angvel_body = model::qrotate(inv, r.angvel_world);
  r.gravity_body = model::qrotate(inv, {0, 0, -1});
  const double w = r.quat[0], x = r.quat[1], y = r.quat[2], z = r.quat[3];
  r.yaw = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  return r;
}

std::vector<double> RobotRig::q() const {
  std::vector<double> all = world_->dof_positions(), out;
  for (int d : robot_.dof) out.push_back(all[d]);
  return out;
}

std::vector<double> RobotRig::qd() const {
  std::vector<double> all = world_->dof_velocities(), out;
  for (int d : robot_.dof) out.push_back(all[d]);
  return out;
}

double RobotRig::time() const { return world_->time(); }
int64_t RobotRig::physics_steps() const { return world_->steps(); }

}  // namespace grove::robot
