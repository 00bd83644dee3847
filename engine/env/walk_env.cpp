#include "engine/env/walk_env.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "engine/model/body_state.h"
#include "engine/model/model_spec.h"
#include "engine/model/spatial.h"

namespace grove::env {

namespace bs = model::body_state;

const std::vector<std::string>& seed_walk_joint_map() {
  // Seed 001 Task 1.4 order (engine/pose seed_joint_order()), with the abductions named as
  // walker16's hip_roll / shoulder_roll joints.
  static const std::vector<std::string> m = {
      "right_knee",  "left_knee",  "right_hip_pitch",   "left_hip_pitch",   "right_ankle",         "left_ankle",
      "right_shoulder_pitch", "left_shoulder_pitch", "right_elbow", "left_elbow", "right_wrist_pitch",
      "left_wrist_pitch", "right_hip_roll", "left_hip_roll", "right_shoulder_roll", "left_shoulder_roll"};
  return m;
}

namespace {

// The World's dof numbering (sim/world.h): joint order, hinge/slide 1, ball 3, free 0.
std::vector<int> joint_dofs(const model::ModelSpec& s) {
  std::vector<int> out(s.joints.size(), -1);
  int d = 0;
  for (size_t j = 0; j < s.joints.size(); ++j) {
    auto t = s.joints[j].type;
    if (t == model::JointType::Hinge || t == model::JointType::Slide) out[j] = d++;
    else if (t == model::JointType::Ball) { out[j] = d; d += 3; }
  }
  return out;
}

bool contains(const std::string& s, const char* w) { return s.find(w) != std::string::npos; }

// The model with the env's physics rate and PD gains / torque bound on the mapped actuators.
std::shared_ptr<const model::ModelSpec> walk_spec(const model::ModelSpec& in, const WalkConfig& c,
                                                 const std::vector<int>& mapped_actuators) {
  auto s = std::make_shared<model::ModelSpec>(in);
  if (c.physics_hz > 0) s->option.timestep = 1.0 / c.physics_hz;
  for (int a : mapped_actuators) {
    model::ActuatorSpec& as = s->actuators[a];
    if (c.kp > 0) as.kp = c.kp;
    if (c.kd > 0) as.kd = c.kd;
    if (c.max_torque > 0) as.force_limit = as.force_limit > 0 ? std::min(as.force_limit, c.max_torque) : c.max_torque;
  }
  return s;
}

// Lowest world z over the collision geoms (boxes by their corners, spheres and capsules by
// their radius; meshes by their origin).
double lowest_point(const model::ModelSpec& s, const std::vector<float>& st) {
  double low = std::numeric_limits<double>::infinity();
  for (size_t b = 0; b < s.bodies.size(); ++b) {
    const float* x = st.data() + model::body_index(b);
    const model::Vec3 bp{x[bs::kPos], x[bs::kPos + 1], x[bs::kPos + 2]};
    const model::Quat bq{x[bs::kQuatW], x[bs::kQuat], x[bs::kQuat + 1], x[bs::kQuat + 2]};
    for (int gi : s.bodies[b].geoms) {
      const model::GeomSpec& g = s.geoms[gi];
      if (g.visual_only || g.type == model::GeomType::Plane) continue;
      const model::Vec3 c = model::add(bp, model::qrotate(bq, g.pos));
      const model::Quat q = model::qmul(bq, g.quat);
      if (g.type == model::GeomType::Box) {
        for (int k = 0; k < 8; ++k) {
          model::Vec3 corner{(k & 1 ? 1 : -1) * g.size[0], (k & 2 ? 1 : -1) * g.size[1], (k & 4 ? 1 : -1) * g.size[2]};
          low = std::min(low, model::add(c, model::qrotate(q, corner))[2]);
        }
      } else if (g.type == model::GeomType::Sphere) {
        low = std::min(low, c[2] - g.size[0]);
      } else if (g.type == model::GeomType::Capsule || g.type == model::GeomType::Cylinder) {
        const model::Vec3 ax = model::qrotate(q, model::Vec3{0, 0, g.size[1]});
        low = std::min(low, c[2] - std::fabs(ax[2]) - g.size[0]);
      } else {
        low = std::min(low, c[2]);
      }
    }
  }
  return low;
}

}  // namespace

WalkEnv::WalkEnv(std::shared_ptr<const model::ModelSpec> spec, WalkConfig config) : config_(std::move(config)) {
  if (!spec) throw std::invalid_argument("walk: null model");
  const model::ModelSpec& s = *spec;
  if (config_.joint_map.empty()) throw std::invalid_argument("walk: the joint map is empty");
  if (config_.substeps < 1) throw std::invalid_argument("walk: substeps must be >= 1");
  if (config_.max_steps < 1) throw std::invalid_argument("walk: max_steps must be >= 1");
  if (!(config_.delta_default > 0) || !(config_.default_limit > 0))
    throw std::invalid_argument("walk: delta_default and default_limit must be positive");
  if (s.joints.empty() || s.joints[0].type != model::JointType::Free)
    throw std::invalid_argument("walk: model '" + s.name + "' has no free root joint (a floating base)");
  const std::vector<int> jd = joint_dofs(s);
  n_ = (int)config_.joint_map.size();
  std::set<std::string> seen;
  std::vector<int> acts;
  for (int t = 0; t < n_; ++t) {
    const std::string& name = config_.joint_map[t];
    WalkJoint w;
    w.t = t;
    w.name = name;
    if (!seen.insert(name).second)
      throw std::invalid_argument("walk: joint map index " + std::to_string(t) + ": joint '" + name + "' is mapped twice");
    for (size_t j = 0; j < s.joints.size(); ++j)
      if (s.joints[j].name == name) w.joint = (int)j;
    if (w.joint < 0) {
      std::string names;
      for (const auto& j : s.joints)
        if (j.type == model::JointType::Hinge) names += (names.empty() ? "" : ", ") + j.name;
      throw std::invalid_argument("walk: joint map index " + std::to_string(t) + ": model '" + s.name +
                                  "' has no joint '" + name + "' (hinges: " + names + ")");
    }
    const model::JointSpec& js = s.joints[w.joint];
    if (js.type != model::JointType::Hinge)
      throw std::invalid_argument("walk: joint map index " + std::to_string(t) + ": joint '" + name + "' is not a hinge");
    w.dof = jd[w.joint];
    for (size_t a = 0; a < s.actuators.size(); ++a)
      if (s.actuators[a].joint == w.joint) w.actuator = (int)a;
    if (w.actuator < 0 || !(s.actuators[w.actuator].kp > 0 || config_.kp > 0))
      throw std::invalid_argument("walk: joint '" + name + "' has no position (PD) actuator in model '" + s.name + "'");
    w.limited = js.limited && std::isfinite(js.range_lo) && std::isfinite(js.range_hi);
    w.lo = w.limited ? js.range_lo : -config_.default_limit;
    w.hi = w.limited ? js.range_hi : config_.default_limit;
    w.dmax = std::min(config_.delta_default, 0.5 * (w.hi - w.lo));
    acts.push_back(w.actuator);
    joints_.push_back(w);
  }
  world_ = std::make_unique<sim::World>(walk_spec(s, config_, acts), config_.world);
  for (WalkJoint& w : joints_) {
    const model::ActuatorSpec& as = world_->spec().actuators[w.actuator];
    w.kp = as.kp;
    w.kd = as.kd;
    w.max_torque = as.force_limit;
  }
  for (size_t b = 0; b < s.bodies.size(); ++b)
    if (contains(s.bodies[b].name, "foot") || contains(s.bodies[b].name, "toe")) feet_.push_back((int)b);
  for (size_t i = 0; i < config_.poses.size(); ++i)
    if ((int)config_.poses[i].theta.size() != n_)
      throw std::invalid_argument("walk: library pose " + std::to_string(i) + " (" + config_.poses[i].source + ") has " +
                                  std::to_string(config_.poses[i].theta.size()) + " values, the joint map " +
                                  std::to_string(n_));
  neutral_ = world_->dof_positions();
  for (const WalkJoint& w : joints_) neutral_[w.dof] = 0.0;
  ref_.assign(n_, 0.0);
  rng_.seed(0);
}

WalkEnv::~WalkEnv() = default;

std::vector<double> WalkEnv::targets(const std::vector<float>& action) const {
  std::vector<double> out(n_);
  for (int t = 0; t < n_; ++t) {
    double a = t < (int)action.size() ? (double)action[t] : 0.0;
    if (!std::isfinite(a)) a = 0.0;
    a = std::max(-1.0, std::min(1.0, a));
    const WalkJoint& w = joints_[t];
    out[t] = std::max(w.lo, std::min(w.hi, ref_[t] + a * w.dmax));
  }
  return out;
}

std::vector<float> WalkEnv::apply_pose(int index) {
  world_->reset();
  std::vector<double> q = neutral_;
  reset_ = WalkReset{};
  reset_.pose_index = index;
  reset_.raw.assign(n_, 0.0);
  reset_.applied.assign(n_, 0.0);
  reset_.clamped.assign(n_, false);
  if (index >= 0) {
    const LibraryPose& p = config_.poses[index];
    reset_.source = p.source;
    for (int t = 0; t < n_; ++t) {
      const WalkJoint& w = joints_[t];
      const double raw = p.theta[t];
      const double v = w.limited ? std::max(w.lo, std::min(w.hi, raw)) : raw;
      reset_.raw[t] = raw;
      reset_.applied[t] = v;
      reset_.clamped[t] = v != raw;
      q[w.dof] = v;
    }
  }
  world_->set_dof_positions(q);
  // Stand the posed body on the floor: lift or lower the root by the lowest point's height.
  std::vector<float> st = world_->body_states();
  const double low = lowest_point(world_->spec(), st);
  const model::Vec3 root{st[bs::kPos], st[bs::kPos + 1], st[bs::kPos + 2] + config_.ground_clearance - low};
  const model::Quat rq{st[bs::kQuatW], st[bs::kQuat], st[bs::kQuat + 1], st[bs::kQuat + 2]};
  world_->set_root_pose(root, rq);
  reset_.root_height = root[2];
  for (int t = 0; t < n_; ++t) ref_[t] = world_->dof_positions()[joints_[t].dof];
  // Hold the reset pose until the policy acts (a = 0 is the reference).
  std::vector<double> ctrl(world_->actuator_count(), 0.0);
  for (size_t a = 0; a < ctrl.size(); ++a) {
    const int j = world_->spec().actuators[a].joint;
    const int d = j >= 0 ? joint_dofs(world_->spec())[j] : -1;
    ctrl[a] = d >= 0 ? q[d] : 0.0;
  }
  for (int t = 0; t < n_; ++t) ctrl[joints_[t].actuator] = ref_[t];
  world_->set_controls(ctrl, sim::ControlMode::Position);
  steps_ = 0;
  info_ = WalkInfo{};
  info_.base_height = (float)root[2];
  return observe();
}

std::vector<float> WalkEnv::reset(uint64_t seed, const ResetOptions&, Info* info) {
  rng_.seed(seed);
  int index = -1;
  if (!config_.poses.empty()) index = (int)(rng_() % (uint64_t)config_.poses.size());
  if (info) *info = Info{};
  return apply_pose(index);
}

std::vector<float> WalkEnv::reset_to_pose(int index, uint64_t seed) {
  if (index < -1 || index >= (int)config_.poses.size())
    throw std::out_of_range("walk: pose index " + std::to_string(index) + " outside the library of " +
                            std::to_string(config_.poses.size()));
  rng_.seed(seed);
  return apply_pose(index);
}

void WalkEnv::base_euler(const float* r, float* roll, float* pitch, float* yaw) const {
  const double x = r[bs::kQuat], y = r[bs::kQuat + 1], z = r[bs::kQuat + 2], w = r[bs::kQuatW];
  *roll = (float)std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  *pitch = (float)std::asin(std::max(-1.0, std::min(1.0, 2 * (w * y - z * x))));
  *yaw = (float)std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
}

std::vector<float> WalkEnv::observe() const {
  std::vector<float> o;
  o.reserve(obs_dim());
  const std::vector<double> q = world_->dof_positions(), qd = world_->dof_velocities();
  for (const WalkJoint& w : joints_) o.push_back((float)q[w.dof]);
  for (const WalkJoint& w : joints_) o.push_back((float)qd[w.dof]);
  const std::vector<float> st = world_->body_states();
  for (int k = 0; k < 3; ++k) o.push_back(st[bs::kPos + k]);
  for (int k = 0; k < 3; ++k) o.push_back(st[bs::kLinVel + k]);
  float r, p, y;
  base_euler(st.data(), &r, &p, &y);
  o.push_back(r);
  o.push_back(p);
  o.push_back(y);
  for (float& v : o)
    if (!std::isfinite(v)) v = 0.0f;
  return o;
}

StepResult WalkEnv::step(const std::vector<float>& action) {
  StepResult r;
  int bad = 0;
  for (int t = 0; t < n_ && t < (int)action.size(); ++t) bad += std::isfinite(action[t]) ? 0 : 1;
  r.info.sanitized_actions = bad;
  const std::vector<double> tgt = targets(action);
  std::vector<double> ctrl(world_->actuator_count(), 0.0);
  {
    // Unmapped actuators keep their held targets: rebuild them from the neutral pose.
    const auto jd = joint_dofs(world_->spec());
    for (size_t a = 0; a < ctrl.size(); ++a) {
      const int j = world_->spec().actuators[a].joint;
      ctrl[a] = j >= 0 && jd[j] >= 0 ? neutral_[jd[j]] : 0.0;
    }
  }
  for (int t = 0; t < n_; ++t) ctrl[joints_[t].actuator] = tgt[t];
  world_->set_controls(ctrl, sim::ControlMode::Position);
  // Energy sum |tau qd| averaged over the substeps (the seed reads it once per step).
  double energy = 0.0;
  std::vector<uint8_t> touched(world_->body_count(), 0);
  sim::Status st = sim::Status::Ok;
  for (int k = 0; k < config_.substeps && st == sim::Status::Ok; ++k) {
    st = world_->step();
    const std::vector<double> tau = world_->applied_torques(), qd = world_->dof_velocities();
    for (const WalkJoint& w : joints_) energy += std::fabs(tau[w.actuator] * qd[w.dof]);
    const std::vector<uint8_t> c = world_->body_contacts();
    for (size_t b = 0; b < c.size(); ++b) touched[b] |= c[b];
  }
  energy /= config_.substeps;
  ++steps_;
  r.obs = observe();
  info_ = WalkInfo{};
  info_.step_count = steps_;
  if (st == sim::Status::Diverged) {
    r.info.diverged = true;
    r.terminated = true;
    info_.termination = "diverged";
    return r;
  }
  const std::vector<float> s = world_->body_states();
  float roll, pitch, yaw;
  base_euler(s.data(), &roll, &pitch, &yaw);
  const double qx = s[bs::kQuat], qy = s[bs::kQuat + 1];
  const double up_z = 1 - 2 * (qx * qx + qy * qy);  // the base's local z in world, its z part
  const double vf = s[bs::kLinVel] * std::cos(yaw) + s[bs::kLinVel + 1] * std::sin(yaw);
  double act_abs = 0.0;
  for (int t = 0; t < n_ && t < (int)action.size(); ++t)
    act_abs += std::isfinite(action[t]) ? std::min(1.0, std::fabs((double)action[t])) : 0.0;
  info_.forward_velocity = (float)vf;
  info_.upright_score = (float)up_z;
  info_.energy = (float)energy;
  info_.action_penalty = (float)(config_.action_alpha * act_abs);
  info_.base_height = s[bs::kPos + 2];
  info_.roll = roll;
  info_.pitch = pitch;
  info_.yaw = yaw;
  for (int b : feet_) {
    info_.foot_contacts.push_back(touched[b]);
    info_.feet_contact = info_.feet_contact || touched[b];
  }
  if (info_.base_height < config_.min_height) info_.termination = "height";
  else if (std::fabs(roll) > config_.max_tilt) info_.termination = "roll";
  else if (std::fabs(pitch) > config_.max_tilt) info_.termination = "pitch";
  r.terminated = !info_.termination.empty();

  const double t_vel = config_.w_vel * (config_.speed_cap > 0 ? std::min(vf, config_.speed_cap) : vf);
  const double t_up = -config_.w_upright * std::max(0.0, 1.0 - up_z);
  const double t_energy = -config_.w_energy * energy;
  const double t_action = -config_.action_alpha * act_abs;
  const double t_alive = r.terminated ? 0.0 : config_.w_alive;
  const double t_term = r.terminated ? -config_.termination_penalty : 0.0;
  r.info.terms = {{"forward_velocity", (float)t_vel}, {"upright", (float)t_up}, {"energy", (float)t_energy},
                  {"action", (float)t_action},        {"alive", (float)t_alive}, {"termination", (float)t_term}};
  r.info.expert_reward = (float)vf;  // distance walked per second: the walk's own measure
  r.info.has_expert = true;
  r.reward = (float)(t_vel + t_up + t_energy + t_action + t_alive + t_term);
  if (!std::isfinite(r.reward)) r.reward = 0.0f;
  r.truncated = !r.terminated && steps_ >= config_.max_steps;
  return r;
}

void WalkEnv::fill_batch_row(StepBatch& batch, int row) const {
  const int nb = world_->body_count(), nd = world_->dof_count();
  if (row < 0 || row >= batch.n || batch.bodies != nb || batch.dofs != nd)
    throw std::invalid_argument("fill_batch_row: batch shape does not match the env");
  world_->body_states(batch.body_states.data() + (size_t)row * nb * model::kBodyStateWidth);
  const std::vector<double> q = world_->dof_positions(), qd = world_->dof_velocities();
  for (int d = 0; d < nd; ++d) {
    batch.dof_pos[(size_t)row * nd + d] = (float)q[d];
    batch.dof_vel[(size_t)row * nd + d] = (float)qd[d];
  }
  const std::vector<uint8_t> c = world_->body_contacts();
  for (int b = 0; b < nb; ++b) batch.contacts[(size_t)row * nb + b] = c[b] ? 1.0f : 0.0f;
  batch.progress[row] = std::min(1.0f, (float)steps_ / (float)config_.max_steps);
}

}  // namespace grove::env
