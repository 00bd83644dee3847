#include "engine/env/tasks.h"
#include "engine/model/body_state.h"

#include <cmath>
#include <stdexcept>

namespace grove::env {

namespace {
float root_height(const sim::World& w) {
  std::vector<float> s(w.body_count() * sim::kBodyStateWidth);
  w.body_states(s.data());
  return s[2];
}
}  // namespace

// ---- hold -------------------------------------------------------------------------------

HoldTask::HoldTask(std::shared_ptr<const model::ModelSpec> spec, CharacterEnvConfig config,
                   std::vector<double> target, double fall_fraction)
    : CharacterEnv(std::move(spec), config), target_(std::move(target)), fall_fraction_(fall_fraction) {
  if (target_.empty()) target_ = default_dofs();
  if ((int)target_.size() != world_->dof_count())
    throw std::invalid_argument("hold: target pose has " + std::to_string(target_.size()) +
                                " values, the model has " + std::to_string(world_->dof_count()) +
                                " dofs");
}

float HoldTask::task_reward(const std::vector<float>&, Info* info) {
  std::vector<double> q = world_->dof_positions();
  double se = 0.0;
  for (size_t d = 0; d < q.size(); ++d) se += (q[d] - target_[d]) * (q[d] - target_[d]);
  const double mse = q.empty() ? 0.0 : se / q.size();
  const float pose = (float)std::exp(-2.0 * mse);
  const float alive = 1.0f;
  info->terms = {{"pose", pose}, {"alive", alive}};
  info->expert_reward = pose;
  info->has_expert = true;
  return 0.8f * pose + 0.2f * alive;
}

bool HoldTask::task_terminated() const {
  return root_height(*world_) < (float)fall_fraction_ * start_height();
}

// ---- ant_forward ------------------------------------------------------------------------

AntForwardTask::AntForwardTask(std::shared_ptr<const model::ModelSpec> spec, CharacterEnvConfig config)
    : CharacterEnv(std::move(spec), config) {}

float AntForwardTask::task_reward(const std::vector<float>& action, Info* info) {
  std::vector<float> s(world_->body_count() * sim::kBodyStateWidth);
  world_->body_states(s.data());
  const float forward = s[model::body_state::kLinVel];  // root body's x velocity
  double a2 = 0.0;
  for (float a : action) a2 += std::isfinite(a) ? (double)a * a : 0.0;
  const float ctrl = (float)(-0.005 * a2);
  const float alive = 0.05f;
  info->terms = {{"forward", forward}, {"alive", alive}, {"ctrl", ctrl}};
  info->expert_reward = forward;
  info->has_expert = true;
  return forward + alive + ctrl;
}

bool AntForwardTask::task_terminated() const {
  const float z = root_height(*world_);
  return z < 0.15f || z > 1.5f;
}

// ---- cartpole ---------------------------------------------------------------------------

CartpoleTask::CartpoleTask(std::shared_ptr<const model::ModelSpec> spec, CharacterEnvConfig config)
    : CharacterEnv(std::move(spec), config) {
  if (world_->dof_count() != 2) throw std::invalid_argument("cartpole: the model needs 2 dofs (slider, hinge)");
}

void CartpoleTask::task_reset(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  world_->set_dof_positions({u(rng), u(rng)});
}

float CartpoleTask::task_reward(const std::vector<float>&, Info* info) {
  // No expert reward: the alive bonus is constant, so the expert reward distance of seed 000
  // C.2 would read 0 ("converged from the start") for every run.
  info->terms = {{"alive", 1.0f}};
  return 1.0f;
}

bool CartpoleTask::task_terminated() const {
  std::vector<double> q = world_->dof_positions();
  return std::fabs(q[0]) > 2.4 || std::fabs(q[1]) > 0.21;
}

void CartpoleTask::task_obs(float* out) const {
  std::vector<double> q = world_->dof_positions(), qd = world_->dof_velocities();
  out[0] = (float)q[0];
  out[1] = (float)q[1];
  out[2] = (float)qd[0];
  out[3] = (float)qd[1];
}

// ---- skill ------------------------------------------------------------------------------

SkillTask::SkillTask(std::shared_ptr<const model::ModelSpec> spec, CharacterEnvConfig config,
                     std::shared_ptr<BatchReward> reward, bool terminate_on_fall, double fall_fraction)
    : CharacterEnv(std::move(spec), config),
      reward_(std::move(reward)),
      terminate_on_fall_(terminate_on_fall),
      fall_fraction_(fall_fraction) {
  if (!reward_) throw std::invalid_argument("skill: the task needs a reward (BatchReward)");
  batch_.resize(1, world_->body_count(), world_->dof_count());
}

float SkillTask::task_reward(const std::vector<float>&, Info* info) {
  fill_batch_row(batch_, 0);
  RewardTerms t = reward_->evaluate(batch_);
  info->terms.clear();
  for (size_t k = 0; k < t.names.size() && k < t.values.size(); ++k) {
    float v = t.values[k].empty() ? 0.0f : t.values[k][0];
    info->terms.emplace_back(t.names[k], std::isfinite(v) ? v : 0.0f);
  }
  float total = t.total.empty() ? 0.0f : t.total[0];
  return std::isfinite(total) ? total : 0.0f;
}

bool SkillTask::task_terminated() const {
  return terminate_on_fall_ && root_height(*world_) < (float)fall_fraction_ * start_height();
}

}  // namespace grove::env
