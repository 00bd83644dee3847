// The built-in tasks over CharacterEnv. Construct them through task_registry.h.
//
//   hold         keep a target pose (default: the model's defined pose).
//                terms: pose = exp(-2 mean((q - q*)^2)), alive = 1; reward = 0.8 pose + 0.2 alive.
//                expert reward = pose. Terminates when the root falls below
//                fall_fraction (0.8) of its start height.
//   ant_forward  run along +x. terms: forward = root x velocity, alive = 0.05,
//                ctrl = -0.005 |a|^2. expert reward = forward velocity (seed 000 C.2; the
//                paper names it v_y, our models walk along x). Terminates when the torso
//                leaves 0.15..1.5 m height.
//   cartpole     balance the pole. terms: alive = 1 per step. Terminates when |pole| > 0.21 rad
//                or |cart| > 2.4 m. Task obs: cart x, pole angle, cart velocity, pole rate.
//   skill        reward from a BatchReward (an instruction's reward program) evaluated on a
//                one-row StepBatch after every control step; its named components go to
//                info.terms. Terminates like hold (fall below fall_fraction) when
//                terminate_on_fall.
#pragma once

#include <memory>
#include <vector>

#include "engine/env/character_env.h"

namespace grove::env {

class HoldTask : public CharacterEnv {
 public:
  HoldTask(std::shared_ptr<const model::ModelSpec> spec, CharacterEnvConfig config,
           std::vector<double> target = {}, double fall_fraction = 0.8);

 protected:
  float task_reward(const std::vector<float>& action, Info* info) override;
  bool task_terminated() const override;

 private:
  std::vector<double> target_;
  double fall_fraction_;
};

class AntForwardTask : public CharacterEnv {
 public:
  AntForwardTask(std::shared_ptr<const model::ModelSpec> spec, CharacterEnvConfig config);

 protected:
  float task_reward(const std::vector<float>& action, Info* info) override;
  bool task_terminated() const override;
};

class CartpoleTask : public CharacterEnv {
 public:
  CartpoleTask(std::shared_ptr<const model::ModelSpec> spec, CharacterEnvConfig config);

 protected:
  void task_reset(std::mt19937_64& rng) override;
  float task_reward(const std::vector<float>& action, Info* info) override;
  bool task_terminated() const override;
  int task_obs_dim() const override { return 4; }
  void task_obs(float* out) const override;
};

class SkillTask : public CharacterEnv {
 public:
  SkillTask(std::shared_ptr<const model::ModelSpec> spec, CharacterEnvConfig config,
            std::shared_ptr<BatchReward> reward, bool terminate_on_fall = true,
            double fall_fraction = 0.5);

 protected:
  float task_reward(const std::vector<float>& action, Info* info) override;
  bool task_terminated() const override;

 private:
  std::shared_ptr<BatchReward> reward_;
  bool terminate_on_fall_;
  double fall_fraction_;
  StepBatch batch_;
};

}  // namespace grove::env
