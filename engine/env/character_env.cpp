#include "engine/env/character_env.h"

#include "engine/model/body_state.h"
#include "engine/sim/upright_assist.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/model/model_spec.h"

namespace grove::env {

namespace {

constexpr double kPi = 3.14159265358979323846;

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

std::shared_ptr<const model::ModelSpec> with_rate(std::shared_ptr<const model::ModelSpec> spec,
                                                 double physics_hz) {
  if (!(physics_hz > 0)) return spec;
  auto copy = std::make_shared<model::ModelSpec>(*spec);
  copy->option.timestep = 1.0 / physics_hz;
  return copy;
}

}  // namespace

CharacterEnv::CharacterEnv(std::shared_ptr<const model::ModelSpec> spec, CharacterEnvConfig config)
    : config_(config) {
  if (!spec) throw std::invalid_argument("CharacterEnv: null model");
  if (!(config_.control_hz > 0) || !std::isfinite(config_.control_hz))
    throw std::invalid_argument("CharacterEnv: control_hz must be positive");
  if (config_.max_steps <= 0) throw std::invalid_argument("CharacterEnv: max_steps must be positive");
  world_ = std::make_unique<sim::World>(with_rate(spec, config_.physics_hz), config_.world);
  const model::ModelSpec& s = world_->spec();
  const double physics_hz = 1.0 / s.option.timestep;
  substeps_ = std::max(1, (int)std::lround(physics_hz / config_.control_hz));

  q0_ = world_->dof_positions();
  std::vector<int> jd = joint_dofs(s);
  act_dof_.assign(s.actuators.size(), -1);
  lo_.assign(s.actuators.size(), -kPi / 2);
  hi_.assign(s.actuators.size(), kPi / 2);
  for (size_t a = 0; a < s.actuators.size(); ++a) {
    int j = s.actuators[a].joint;
    if (j < 0 || j >= (int)s.joints.size()) continue;
    act_dof_[a] = jd[j];
    const model::JointSpec& js = s.joints[j];
    double ref = act_dof_[a] >= 0 ? q0_[act_dof_[a]] : 0.0;
    if (js.limited) {
      lo_[a] = js.range_lo;
      hi_[a] = js.range_hi;
    } else {
      lo_[a] = ref - kPi / 2;
      hi_[a] = ref + kPi / 2;
    }
  }
  rng_.seed(0);
}

CharacterEnv::~CharacterEnv() = default;

int CharacterEnv::obs_dim() const {
  return 11 + 2 * world_->dof_count() + 3 * (world_->body_count() - 1) + 1 + task_obs_dim();
}

int CharacterEnv::act_dim() const { return world_->actuator_count(); }

float CharacterEnv::progress() const {
  return std::min(1.0f, (float)steps_ / (float)config_.max_steps);
}

std::vector<double> CharacterEnv::action_to_controls(const std::vector<float>& action,
                                                     int* sanitized) const {
  const model::ModelSpec& s = world_->spec();
  std::vector<double> ctrl(s.actuators.size(), 0.0);
  int bad = 0;
  for (size_t a = 0; a < ctrl.size(); ++a) {
    double x = a < action.size() ? (double)action[a] : 0.0;
    if (!std::isfinite(x)) {
      x = 0.0;
      ++bad;
    }
    x = std::max(-1.0, std::min(1.0, x));
    const model::ActuatorSpec& as = s.actuators[a];
    if (config_.action_mode == ActionMode::PdTargets) {
      int d = act_dof_[a];
      double ref = d >= 0 ? q0_[d] : 0.0;
      ref = std::max(lo_[a], std::min(hi_[a], ref));
      ctrl[a] = x >= 0 ? ref + x * (hi_[a] - ref) : ref + x * (ref - lo_[a]);
    } else if (as.kp > 0 && as.force_limit > 0) {
      ctrl[a] = x * as.force_limit / (as.gear != 0 ? as.gear : 1.0);
    } else {
      double mid = 0.5 * (as.ctrl_lo + as.ctrl_hi), half = 0.5 * (as.ctrl_hi - as.ctrl_lo);
      ctrl[a] = mid + x * half;
    }
  }
  if (sanitized) *sanitized = bad;
  return ctrl;
}

std::vector<float> CharacterEnv::reset(uint64_t seed, const ResetOptions& options, Info* info) {
  rng_.seed(seed);
  world_->reset();
  if (options.randomize && config_.init_noise > 0 && world_->dof_count() > 0) {
    std::uniform_real_distribution<double> u(-config_.init_noise, config_.init_noise);
    std::vector<double> q = q0_;
    for (double& x : q) x += u(rng_);
    world_->set_dof_positions(q);
  }
  task_reset(rng_);
  // Hold the start pose until the policy acts.
  std::vector<float> zero(act_dim(), 0.0f);
  world_->set_controls(action_to_controls(zero, nullptr),
                       config_.action_mode == ActionMode::PdTargets ? sim::ControlMode::Position
                                                                    : sim::ControlMode::Torque);
  steps_ = 0;
  start_height_ = world_->body_states()[2];
  if (info) *info = Info{};
  return observe();
}

model::Vec3 CharacterEnv::assist_torque() const {
  std::vector<float> s(world_->body_count() * sim::kBodyStateWidth);
  world_->body_states(s.data());
  return sim::upright_assist_torque(s.data(), config_.assist);
}

StepResult CharacterEnv::step(const std::vector<float>& action) {
  StepResult r;
  int bad = 0;
  world_->set_controls(action_to_controls(action, &bad),
                       config_.action_mode == ActionMode::PdTargets ? sim::ControlMode::Position
                                                                    : sim::ControlMode::Torque);
  r.info.sanitized_actions = bad;
  double assist_sum = 0.0;
  sim::Status st = sim::Status::Ok;
  for (int k = 0; k < substeps_ && st == sim::Status::Ok; ++k) {
    if (config_.upright_assist) {
      model::Vec3 t = assist_torque();
      assist_sum += std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
      world_->set_body_torque(0, t);
    }
    st = world_->step();
  }
  if (config_.upright_assist) world_->clear_external();
  r.info.assist_magnitude = (float)(assist_sum / substeps_);
  ++steps_;
  r.obs = observe();
  if (st == sim::Status::Diverged) {
    r.info.diverged = true;
    r.terminated = true;
    r.reward = 0.0f;
    return r;
  }
  r.reward = task_reward(action, &r.info);
  if (!std::isfinite(r.reward)) r.reward = 0.0f;
  r.terminated = task_terminated();
  r.truncated = !r.terminated && steps_ >= config_.max_steps;
  return r;
}

std::vector<float> CharacterEnv::observe() const {
  const int nb = world_->body_count(), nd = world_->dof_count();
  std::vector<float> s(nb * sim::kBodyStateWidth);
  world_->body_states(s.data());
  std::vector<float> o;
  o.reserve(obs_dim());
  // The root: its height, then orientation and velocities (every field after the position).
  o.push_back(s[model::body_state::kPos + 2]);
  for (int k = model::body_state::kQuat; k < model::kBodyStateWidth; ++k) o.push_back(s[k]);
  std::vector<double> q = world_->dof_positions(), qd = world_->dof_velocities();
  for (int d = 0; d < nd; ++d) o.push_back((float)q[d]);
  for (int d = 0; d < nd; ++d) o.push_back((float)(0.1 * qd[d]));
  for (int b = 1; b < nb; ++b)
    for (int k = 0; k < 3; ++k) o.push_back(s[model::body_index(b, model::body_state::kPos + k)] - s[model::body_state::kPos + k]);
  o.push_back(progress());
  const size_t base = o.size();
  o.resize(base + task_obs_dim(), 0.0f);
  if (task_obs_dim() > 0) task_obs(o.data() + base);
  for (float& v : o)
    if (!std::isfinite(v)) v = 0.0f;
  return o;
}

void CharacterEnv::fill_batch_row(StepBatch& batch, int row) const {
  const int nb = world_->body_count(), nd = world_->dof_count();
  if (row < 0 || row >= batch.n || batch.bodies != nb || batch.dofs != nd)
    throw std::invalid_argument("fill_batch_row: batch shape does not match the env");
  world_->body_states(batch.body_states.data() + (size_t)row * nb * model::kBodyStateWidth);
  std::vector<double> q = world_->dof_positions(), qd = world_->dof_velocities();
  for (int d = 0; d < nd; ++d) {
    batch.dof_pos[(size_t)row * nd + d] = (float)q[d];
    batch.dof_vel[(size_t)row * nd + d] = (float)qd[d];
  }
  std::vector<uint8_t> c = world_->body_contacts();
  for (int b = 0; b < nb; ++b) batch.contacts[(size_t)row * nb + b] = c[b] ? 1.0f : 0.0f;
  batch.progress[row] = progress();
}

}  // namespace grove::env
