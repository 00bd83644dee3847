// RobotRig: a World with a robot standing on a floor, driven by joint PD at its own rate.
//
// resolve_robot() checks a RobotConfig against a model (joint names, gain and angle counts,
// rates) and maps every driven joint to its dof and actuator; errors name the project key.
// RobotRig owns the World built from the model plus a floor plane (URDF files have none), the
// physics step 1 / physics_hz, and the contact rule of RobotConfig::self_collision. PD torques
// are computed every pd tick from the measured q, qd and held between ticks (explicit torques,
// like deploy_mujoco.py's d.ctrl = tau), clamped to each joint's effort (the actuator range).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/model/model_spec.h"
#include "engine/robot/robot_config.h"
#include "engine/sim/world.h"

namespace grove::robot {

struct RobotError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ResolvedRobot {
  RobotConfig config;
  std::vector<std::string> joints;   // driven joints, in config order
  std::vector<int> dof;              // World dof index per driven joint
  std::vector<int> actuator;         // actuator index per driven joint
  std::vector<double> kp, kd, q_bar, effort;
  std::vector<double> armature;      // per driven joint, < 0 = keep the model's
  std::vector<int> policy_slots;     // index into `joints` per policy action
  double physics_hz = 0.0;
  int pd_every = 1;                  // physics steps per PD tick
  int policy_every = 1;              // physics steps per policy tick
};

// The model file as a robot: URDF roots get a free joint when config.floating_base.
// Throws model::ModelError (file, line, element) for a bad model or a missing mesh.
model::ModelSpec load_robot_model(const std::string& path, const RobotConfig& config, bool strict = false);

// Throws RobotError naming the robot.* key at fault.
ResolvedRobot resolve_robot(const RobotConfig& config, const model::ModelSpec& spec, double physics_hz);

// The root (first body) as seen by an IMU on it.
struct RootState {
  model::Vec3 pos{0, 0, 0};          // world
  model::Quat quat = model::kIdentityQuat;  // w x y z, world from body
  model::Vec3 angvel_world{0, 0, 0};
  model::Vec3 angvel_body{0, 0, 0};  // in the root's own frame (MuJoCo's free-joint qvel[3:6])
  model::Vec3 gravity_body{0, 0, 0};  // unit gravity direction in the root frame (projected gravity)
  double yaw = 0.0;                  // heading about world z, rad
};

class RobotRig {
 public:
  RobotRig(const model::ModelSpec& spec, ResolvedRobot robot, int solver_iterations);
  // Default pose, at rest, the lowest colliding point 1 mm above the floor; targets = q_bar.
  void reset();
  // Targets of the driven joints (size joints()); held until changed. Non-finite -> q_bar.
  void set_targets(const std::vector<double>& q_target);
  // Physics steps with PD ticks every pd_every steps. Returns false once the World diverged.
  bool advance(int physics_steps);
  bool advance_policy_period() { return advance(robot_.policy_every); }

  RootState root() const;
  std::vector<double> q() const;    // driven joints, config order
  std::vector<double> qd() const;
  const std::vector<double>& targets() const { return target_; }
  double time() const;
  int64_t physics_steps() const;
  double max_abs_torque() const { return max_tau_; }
  const ResolvedRobot& robot() const { return robot_; }
  sim::World& world() { return *world_; }
  const sim::World& world() const { return *world_; }
  const model::ModelSpec& spec() const { return world_->spec(); }

 private:
  void pd_tick();
  ResolvedRobot robot_;
  std::unique_ptr<sim::World> world_;
  std::vector<double> target_;
  std::vector<double> ctrl_;
  double max_tau_ = 0.0;
};

// The model as the rig simulates it: timestep 1 / physics_hz, a floor plane (friction from the
// config) when the model has none, and the self-collision rule applied to contype/conaffinity.
std::shared_ptr<model::ModelSpec> rig_spec(const model::ModelSpec& spec, const ResolvedRobot& robot);

}  // namespace grove::robot
