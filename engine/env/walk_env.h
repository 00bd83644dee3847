// WalkEnv: the walking environment of seed 001 Task 2 (HumanoidWalkEnv) on an ODE World.
//
// Joint map: pose index t -> model joint name (default: the seed's 16 joints in its order,
// walker16's names). An unknown name, a non-hinge joint, a joint without an actuator or a
// duplicate is a std::invalid_argument naming it. n = mapped_theta_len = 1 + max t.
// Action: a in [-1, 1]^n (normalised, the seed's default), target_i = ref_i + a_i dmax_i with
//   dmax_i = min(delta_default, 0.5 (hi_i - lo_i)); joints without finite limits use
//   +-default_limit (10 rad). ref = the joint angles applied at the last reset. The target is
//   clamped to the joint's range (the seed leaves that to PyBullet's limit constraint).
// PD position control: tau = kp (q* - q) - kd qd, |tau| <= max_torque (per joint: min of the
//   model's forcerange and max_torque; kp/kd 0 = the model's gains), `substeps` physics steps
//   of 1/physics_hz per env step (seed: 1/240 s, 4 substeps).
// Observation (2n + 9): q_1..q_n, qd_1..qd_n, base position xyz, base linear velocity xyz,
//   base roll pitch yaw (intrinsic z-y-x of the root). Unbounded, not clipped.
// Reset: the model's defined pose with every mapped joint at 0, then (when the library is not
//   empty) a library pose drawn uniformly with the reset's seed (or the one asked by
//   reset_to_pose), each value clamped to its joint's limits; the root is placed so the lowest
//   foot point is `ground_clearance` above the floor (the seed drops it from a fixed start
//   height; a crouched pose would start in the air or in the floor).
// Reward (Task 2.7 + Task 3.3): r = w_vel min(v_forward, speed_cap) - w_upright max(0, 1 - up.z)
//   - w_energy sum|tau_i qd_i| - alpha sum|a_i| + w_alive [upright] ; on termination
//   - termination_penalty. v_forward = v_base . (cos yaw, sin yaw, 0).
// Termination: base z < min_height or |roll| > max_tilt or |pitch| > max_tilt; divergence.
// Truncation: max_steps (2000) env steps.
// Step info (the seed's info dict): last_info() after every step; info.terms carries the
// weighted reward terms.
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "engine/env/env.h"
#include "engine/env/pose_library.h"
#include "engine/sim/world.h"

namespace grove::env {

// The seed's joint_map for walker16 (pose index order of engine/pose seed_joint_order()).
const std::vector<std::string>& seed_walk_joint_map();

struct WalkConfig {
  std::vector<std::string> joint_map = seed_walk_joint_map();
  double physics_hz = 240.0;
  int substeps = 4;
  double kp = 0.0, kd = 0.0;      // 0 = the model's actuator gains
  double max_torque = 200.0;      // N m; <= 0 = the model's forcerange
  double delta_default = 0.6;     // rad, the largest per-step target offset
  double default_limit = 10.0;    // rad, bound of joints without finite limits
  double ground_clearance = 0.01; // m between the lowest foot point and the floor at reset
  // The seed names the weights, not their values: ours (forward speed counts double the alive
  // bonus per m/s, so that 0.1 m/s is worth a fifth of standing).
  double w_vel = 2.0, w_upright = 1.0, w_energy = 1e-4, action_alpha = 1e-3;
  // Forward speed above this earns nothing more (0 = no cap). Not the seed's: without it PPO's
  // first optimum was a dive (0.8 m/s for 1.3 s, then the fall) instead of staying up.
  double speed_cap = 0.5;           // m/s
  double w_alive = 1.0;             // seed Task 3.3's alive bonus (0 = Task 2's reward alone)
  double termination_penalty = 10.0; // seed Task 3.3 (0 = none)
  double min_height = 0.5;        // m, base z
  double max_tilt = 1.2;          // rad, |roll| and |pitch|
  int max_steps = 2000;
  std::vector<LibraryPose> poses; // reset library (empty: the neutral pose)
  sim::WorldOptions world;
};

// One row of the mapping report: pose index -> model joint, limits, actuator and gains.
struct WalkJoint {
  int t = 0;
  std::string name;
  int joint = -1, dof = -1, actuator = -1;
  bool limited = false;
  double lo = 0, hi = 0;   // action bounds (limits, or +-default_limit)
  double dmax = 0;         // per-step target offset at |a| = 1
  double kp = 0, kd = 0, max_torque = 0;
};

// The seed's info dictionary of one step.
struct WalkInfo {
  int step_count = 0;
  float forward_velocity = 0, upright_score = 0, energy = 0, action_penalty = 0;
  bool feet_contact = false;          // any foot link touches something
  std::vector<uint8_t> foot_contacts; // per foot link (foot_bodies() order)
  float base_height = 0, roll = 0, pitch = 0, yaw = 0;
  std::string termination;            // "", "height", "roll", "pitch", "diverged"
};

// What a reset applied (the seed's raw / clamped log).
struct WalkReset {
  int pose_index = -1;                 // -1: neutral
  std::string source;
  std::vector<double> raw, applied;    // joint-map order
  std::vector<bool> clamped;
  double root_height = 0;
};

class WalkEnv : public Env {
 public:
  WalkEnv(std::shared_ptr<const model::ModelSpec> spec, WalkConfig config);
  ~WalkEnv() override;

  int obs_dim() const override { return 2 * n_ + 9; }
  int act_dim() const override { return n_; }
  std::vector<float> reset(uint64_t seed, const ResetOptions& options, Info* info) override;
  // A reset from library pose `index` (-1: the neutral pose). Throws std::out_of_range.
  std::vector<float> reset_to_pose(int index, uint64_t seed = 0);
  StepResult step(const std::vector<float>& action) override;
  const sim::World& world() const override { return *world_; }
  sim::World& world() override { return *world_; }
  void fill_batch_row(StepBatch& batch, int row) const override;
  std::string save_state() const override;
  void load_state(const std::string& state) override;

  const WalkConfig& config() const { return config_; }
  const std::vector<WalkJoint>& joints() const { return joints_; }
  const std::vector<int>& foot_bodies() const { return feet_; }
  const WalkInfo& last_info() const { return info_; }
  const WalkReset& last_reset() const { return reset_; }
  int episode_steps() const { return steps_; }
  // The PD targets an action maps to (joint-map order).
  std::vector<double> targets(const std::vector<float>& action) const;

 private:
  std::vector<float> apply_pose(int index);
  std::vector<float> observe() const;
  void base_euler(const float* root, float* roll, float* pitch, float* yaw) const;

  WalkConfig config_;
  std::unique_ptr<sim::World> world_;
  std::vector<WalkJoint> joints_;
  std::vector<int> feet_;
  int n_ = 0;
  std::vector<double> ref_;        // joint-map order: the angles of the last reset
  std::vector<double> neutral_;    // all dofs of the neutral pose
  std::mt19937_64 rng_;
  int steps_ = 0;
  WalkInfo info_;
  WalkReset reset_;
};

}  // namespace grove::env
