// PredictiveSampler: sampling MPC over a spline of PD targets (the MJPC
// "predictive sampling" idea, written for Grove's World and BatchReward).
//
// Every control step, plan(world, reward):
//   1. shifts the nominal spline so it starts at world.time();
//   2. builds K candidates: the nominal plan and K-1 copies with Gaussian noise
//      added to every knot (std = noise x each actuator's target half-range),
//      clamped to the target ranges; with home_candidate, the last of them instead
//      holds the defined pose's targets (a stable fallback: PD servos at the pose
//      the model stands in), so a drifting search can always go back; with
//      key_poses, two more head from the nominal toward the still poses a
//      kinematic search of the reward found best (plan/key_pose.h): the skill's
//      pose, and balance over the support (the weight over a stance foot);
//   3. simulates each candidate from a snapshot of `world` for the horizon, at
//      the control rate (targets evaluated once per control step, held over the
//      physics substeps), on the rollout threads (each owns a World);
//   4. fills one StepBatch per horizon step with all K rollouts' states and calls
//      reward.evaluate once per horizon step for the whole batch; a rollout's
//      cost is -sum_h discount^h * reward_h (component weights applied, see
//      weighted_total());
//   5. the best candidate (temperature 0), a softmax blend or the elites' mean becomes
//      the nominal; then the background joints' targets (plan/exploration_focus.h)
//      relax toward the defined pose at home_relax per second of world time, a prior
//      that keeps the joints the skill does not need from random-walking.
// action(t) then gives the PD targets to execute (ControlMode::Position).
//
// Position targets: one per actuator, the joint angle q*. Their range is the
// joint's range when it is limited, else the actuator's ctrl range.
//
// Deterministic mode (config.deterministic): one rollout thread and the seeded
// noise generator give identical plans for identical worlds and seeds.
// plan() is not thread-safe; call it from one thread at a time.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "engine/env/step_batch.h"
#include "engine/env/weighted_reward.h"
#include "engine/plan/leg_controller.h"
#include "engine/plan/planner_config.h"
#include "engine/plan/spline.h"
#include "engine/sim/world.h"

namespace grove::plan {

class RolloutPool;

// Rollouts are scored with per-component weights (engine/env/weighted_reward.h).
using env::ComponentWeights;
using env::weighted_total;

// Called before every physics step of every rollout and (by Preview) of the real
// world, e.g. to apply an upright assist. Must only touch the World it is given.
using PhysicsHook = std::function<void(sim::World&)>;

struct PlanStats {
  int64_t iteration = 0;         // plans made since reset
  int rollouts = 0;              // K
  int horizon_steps = 0;         // control steps per rollout
  double best_cost = 0.0;        // lowest rollout cost this plan
  double mean_cost = 0.0;        // mean over rollouts that did not diverge
  double nominal_cost = 0.0;     // cost of the unperturbed nominal (rollout 0)
  int best_index = 0;            // 0 = the nominal was kept
  int diverged_rollouts = 0;     // rollouts whose World diverged (never chosen unless all did)
  int64_t key_wins = 0;          // plans since reset won by a key-pose candidate (plan/key_pose.h)
  int64_t home_wins = 0;         // ... by the home candidate
  double plan_seconds = 0.0;     // wall time of this plan
  double reward_seconds = 0.0;   // part of it spent in BatchReward::evaluate
  double rollouts_per_second = 0.0;        // this plan
  int64_t total_rollouts = 0;              // since reset
  double total_plan_seconds = 0.0;         // since reset
  double mean_rollouts_per_second = 0.0;   // total_rollouts / total_plan_seconds
};

// Target ranges [lo, hi] per actuator (see header comment).
std::vector<std::pair<double, double>> position_target_ranges(const model::ModelSpec& spec);
// Index into World::dof_positions() of each actuator's joint.
std::vector<int> actuator_dof_indices(const model::ModelSpec& spec);

class PredictiveSampler {
 public:
  // spec: the model the rollouts simulate (same as the real world's, including
  // option.timestep). control_dt: seconds per control step (physics substeps =
  // round(control_dt / spec.option.timestep), at least 1). Throws
  // std::invalid_argument on an invalid config or rate.
  PredictiveSampler(std::shared_ptr<const model::ModelSpec> spec, PlannerConfig config,
                    double control_dt, sim::WorldOptions world_options = {});
  ~PredictiveSampler();
  PredictiveSampler(const PredictiveSampler&) = delete;
  PredictiveSampler& operator=(const PredictiveSampler&) = delete;

  const PlannerConfig& config() const { return config_; }
  double control_dt() const { return control_dt_; }
  int substeps() const { return substeps_; }
  int horizon_steps() const { return horizon_steps_; }
  int actuator_count() const { return static_cast<int>(ranges_.size()); }

  // Nominal plan = hold the world's current joint positions; reseeds the noise
  // and clears the statistics.
  void reset(const sim::World& world);
  // One planning iteration from world's current state. Calls reset(world) first
  // if reset was never called. Exceptions from the reward propagate (the nominal
  // is then unchanged).
  const PlanStats& plan(const sim::World& world, env::BatchReward& reward);
  // PD targets of the nominal at absolute time t, clamped to the target ranges.
  std::vector<double> action(double t) const;
  // The targets to execute in `world` now: action(world.time()), with the leg targets of the
  // leg controller when one is set (plan/leg_controller.h: recomputed from the state at every
  // physics step, in the rollouts and by the caller that steps the real world).
  std::vector<double> controls(const sim::World& world) const;
  // A controller for the legs (a gait for moving skills, a stance for poses on one or both
  // feet); nullptr = the sampler plans every joint. The sampler then explores the owned joints
  // only with the controller's correction noise.
  void set_legs(std::shared_ptr<const LegController> legs);
  bool has_leg_controller() const { return legs_ != nullptr; }

  const ControlSpline& nominal() const { return nominal_; }
  const PlanStats& stats() const { return stats_; }

  void set_weights(ComponentWeights weights) { weights_ = std::move(weights); }
  const ComponentWeights& weights() const { return weights_; }
  void set_hook(PhysicsHook hook) { hook_ = std::move(hook); }
  // Per-actuator multipliers of the knot noise (plan/exploration_focus.h); empty = all 1.
  // Throws std::invalid_argument on a wrong size or a value outside [0, 1].
  void set_noise_scale(const std::vector<double>& scale);
  // Episode length used for StepBatch::progress (= time / episode_seconds,
  // clamped to [0, 1]); 0 (the default) leaves progress at 0.
  void set_episode_seconds(double s) { episode_seconds_ = s; }

 private:
  void simulate(sim::World& world, int k, const sim::Snapshot& start);
  // Searches the key poses of `reward` (plan/key_pose.h) when it is new or has changed.
  void update_key_poses(env::BatchReward& reward);
  // Candidate k heads from the nominal toward `key` over the horizon.
  void fill_toward(ControlSpline& c, const std::vector<double>& key) const;
  void fill_row(const sim::World& world, int h, int k);
  // Bounds c's knots to config_.max_target_speed from `now` (the executed targets) onward.
  void limit_speed(ControlSpline& c, const std::vector<double>& now) const;

  std::shared_ptr<const model::ModelSpec> spec_;
  PlannerConfig config_;
  double control_dt_ = 0.0;
  int substeps_ = 1;
  int horizon_steps_ = 1;
  std::vector<std::pair<double, double>> ranges_;
  std::vector<double> sigma_;  // noise std per actuator
  std::vector<char> support_;  // per actuator: on the chain from the root to a body on the floor (the legs)
  std::vector<double> home_;   // PD targets of the defined pose (the home candidate)
  std::vector<double> scale_;  // noise multipliers; < 1 marks a background joint
  double relaxed_until_ = -1.0;  // world time up to which the home relaxation was applied
  std::unique_ptr<RolloutPool> pool_;
  std::mt19937_64 rng_;
  bool has_nominal_ = false;

  ControlSpline nominal_;
  std::vector<ControlSpline> candidates_;  // [K]
  std::vector<env::StepBatch> batches_;    // [horizon_steps], n = K
  std::vector<double> costs_;
  std::vector<uint8_t> diverged_;
  ComponentWeights weights_;
  PhysicsHook hook_;
  std::shared_ptr<const LegController> legs_;
  double episode_seconds_ = 0.0;
  PlanStats stats_;
  // Key poses: the best still pose at a few progress points (sequences change it), and the
  // best balance alone. Empty targets = none that beats the defined pose.
  struct KeyAt {
    double progress = 0.0;
    std::vector<double> targets;
  };
  std::vector<KeyAt> keys_;
  std::vector<double> balance_key_;
  const env::BatchReward* keyed_reward_ = nullptr;
  int keyed_version_ = -1;
};

}  // namespace grove::plan
