// CharacterEnv: the Env implementation for ODE characters, and the base of every task.
//
// One control step = `substeps` physics steps of 1/physics_hz (defaults 30 Hz policy,
// 120 Hz physics). Actions are float32 in [-1, 1], one per actuator:
//   - PdTargets (default): a = 0 is the joint's reference (the defined pose), a = +1 its
//     upper limit, a = -1 its lower limit (piecewise linear; unlimited joints: +-pi/2).
//     The World's PD servos track the targets (tau = kp (q* - q) - kd qd, clamped).
//   - Torques: a scales the actuator: PD actuators give tau = a * force_limit, motors
//     ctrl = centre + a * half of the control range.
//   Non-finite entries become 0 and are counted in info.sanitized_actions; others are
//   clamped to [-1, 1].
//
// Observation (float32, documented order; obs_dim() = 11 + 2 dofs + 3 (bodies - 1) + 1
// + task_obs_dim()):
//   [0]      root height (m)
//   [1..4]   root orientation quaternion x y z w
//   [5..7]   root linear velocity (world frame, m/s)
//   [8..10]  root angular velocity (world frame, rad/s)
//   then     dof positions (rad / m), dofs
//   then     dof velocities * 0.1, dofs
//   then     body positions relative to the root (world axes), bodies 1..n-1, xyz each
//   then     episode progress in [0, 1]
//   then     task-specific entries (see each task)
//
// Upright assist (optional): a virtual torque on the root toward upright, a PD on the root
// tilt (kp * tilt about the tilt axis - kd * the non-yaw angular velocity), clamped to
// assist.max; info.assist_magnitude reports its mean |torque| over the control step.
//
// Episodes end by the task's termination rule, by divergence of the World (terminated,
// info.diverged) or by reaching max_steps (truncated).
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "engine/env/env.h"
#include "engine/sim/upright_assist.h"
#include "engine/env/state_blob.h"
#include "engine/sim/world.h"

namespace grove::env {

enum class ActionMode { PdTargets, Torques };

struct CharacterEnvConfig {
  double control_hz = 30.0;
  double physics_hz = 120.0;   // <= 0: the model's own timestep
  int max_steps = 300;         // control steps per episode (truncation)
  ActionMode action_mode = ActionMode::PdTargets;
  bool upright_assist = false;
  sim::UprightAssistGains assist;  // defaults: sim/upright_assist.h
  double init_noise = 0.02;    // rad (or m): uniform perturbation of the dofs at reset (randomize)
  sim::WorldOptions world;
};

class CharacterEnv : public Env {
 public:
  CharacterEnv(std::shared_ptr<const model::ModelSpec> spec, CharacterEnvConfig config);
  ~CharacterEnv() override;

  int obs_dim() const override;
  int act_dim() const override;
  std::vector<float> reset(uint64_t seed, const ResetOptions& options, Info* info) override;
  StepResult step(const std::vector<float>& action) override;
  const sim::World& world() const override { return *world_; }
  sim::World& world() override { return *world_; }
  void fill_batch_row(StepBatch& batch, int row) const override;
  // World snapshot (bodies, held controls and mode, external loads, contacts, the World's
  // QuickStep generator), the env RNG, episode step counter, start height and task state.
  // A blob from another task type, model or config (rates, max_steps, action mode) is
  // rejected with a std::runtime_error naming the difference.
  std::string save_state() const override;
  void load_state(const std::string& state) override;

  const CharacterEnvConfig& config() const { return config_; }
  int substeps() const { return substeps_; }
  int episode_steps() const { return steps_; }
  float progress() const;
  // Root height right after the last reset.
  float start_height() const { return start_height_; }
  // The PD target (or control) each action maps to, for tools and tests.
  std::vector<double> action_to_controls(const std::vector<float>& action, int* sanitized) const;

 protected:
  // Task hooks. reward() fills info->terms (and expert) and returns the total.
  virtual void task_reset(std::mt19937_64& rng) {}
  virtual float task_reward(const std::vector<float>& action, Info* info) = 0;
  virtual bool task_terminated() const { return false; }
  virtual int task_obs_dim() const { return 0; }
  virtual void task_obs(float* out) const {}
  // Mutable task state for save_state()/load_state() (the built-in tasks have none).
  virtual void task_save_state(StateWriter& out) const {}
  virtual void task_load_state(StateReader& in) {}
  // The defined pose's dof values (reference angles).
  const std::vector<double>& default_dofs() const { return q0_; }

  std::vector<float> observe() const;
  std::unique_ptr<sim::World> world_;

 private:
  model::Vec3 assist_torque() const;

  CharacterEnvConfig config_;
  int substeps_ = 1;
  int steps_ = 0;
  float start_height_ = 0.0f;
  std::vector<double> q0_, lo_, hi_;
  std::vector<int> act_dof_;   // actuator -> World dof (or -1)
  std::mt19937_64 rng_;
};

}  // namespace grove::env
