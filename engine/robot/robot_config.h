// RobotConfig: how a robot is driven by joint PD under a policy (seed 002 eqs. 8 and 10),
// the [robot] section of a project file.
//
//   tau      = kp (q_target - q) - kd qd            at pd_hz, clamped to the joint's effort
//   q_target = a * action_scale + default_angles     at policy_hz (a = the policy's action)
//
// Joints not driven by the policy (policy_joints) hold their default angle under the same PD.
// The defaults are the seed's (200 Hz PD, 50 Hz policy); gains and default angles are per joint
// and come from the project (projects/g1_*.toml carry the G1's from deploy_real_g1.yaml).
// Header-only on purpose: engine/project embeds it in Project without linking engine/robot.
#pragma once

#include <string>
#include <vector>

namespace grove::robot {

struct RobotConfig {
  // Observation/action adapter (engine/robot/policy_adapter.h): "none" (PD at the default
  // pose, no policy) or a registered name such as "legged_gym_walk".
  std::string adapter = "none";
  std::string policy;                        // TorchScript file, relative to the project file
  double pd_hz = 200.0;                      // seed 002: PD at 200 Hz
  double policy_hz = 50.0;                   // seed 002: policy at 50 Hz
  double action_scale = 0.25;                // alpha of eq. 10
  std::vector<std::string> joints;           // the PD-driven joints, in this order; empty = all actuated
  std::vector<double> kp;                    // per joint of `joints`; empty = the model's actuator gains
  std::vector<double> kd;
  std::vector<double> default_angles;        // q_bar per joint; empty = zeros
  // Rotor inertia reflected through the gearbox, kg m^2 (MuJoCo's joint armature): empty = the
  // model's, one value = every driven joint, else one per joint. URDF has no such element.
  std::vector<double> armature;
  std::vector<std::string> policy_joints;    // joints the policy's actions drive, in action order
  std::vector<double> command{0.5, 0.0, 0.0};  // velocity command: vx (m/s), vy (m/s), yaw rate (rad/s)
  // Observation scales and gait clock of the adapter (legged_gym's names and defaults).
  double ang_vel_scale = 0.25;
  double dof_pos_scale = 1.0;
  double dof_vel_scale = 0.05;
  std::vector<double> cmd_scale{2.0, 2.0, 0.25};
  double gait_period = 0.8;                  // s, the phase clock of the observation
  // Contacts: "all" (every pair but parent-child, MuJoCo's rule) or "floor" (robot geoms
  // touch only the floor, no self-collision).
  std::string self_collision = "all";
  double floor_friction = 1.0;
  double fall_height = 0.45;                 // m: root below this counts as a fall
  bool floating_base = true;
  // ODE solver: "exact" (dWorldStep) or "quickstep" (sim.solver_iterations sweeps). The G1's
  // 0.05-0.09 kg waist, ankle and wrist links between heavy neighbours need the exact one.
  std::string solver = "exact";                 // a URDF root link without a joint gets a free joint

  template <class V> void visit(V& v) {
    v.field("adapter", adapter, "observation/action adapter: none (hold the default pose) or legged_gym_walk");
    v.field("policy", policy, "TorchScript policy file, relative to the project file (adapters other than none)");
    v.field("pd_hz", pd_hz, "joint PD rate (seed 002: 200 Hz); a divisor of sim.physics_hz");
    v.field("policy_hz", policy_hz, "policy rate (seed 002: 50 Hz); a divisor of pd_hz");
    v.field("action_scale", action_scale, "alpha of q_target = a * alpha + default_angles");
    v.field("joints", joints, "PD-driven joints in order (empty = every actuated joint)");
    v.field("kp", kp, "PD stiffness per joint, N m/rad (empty = the model's actuator gains)");
    v.field("kd", kd, "PD damping per joint, N m s/rad (empty = the model's actuator gains)");
    v.field("default_angles", default_angles, "nominal pose q_bar per joint, rad (empty = zeros)");
    v.field("armature", armature, "joint armature (reflected rotor inertia), kg m^2: empty = the model's, 1 value = all, or per joint");
    v.field("policy_joints", policy_joints, "joints the policy drives, in action order");
    v.field("command", command, "velocity command [vx m/s, vy m/s, yaw rate rad/s]");
    v.field("ang_vel_scale", ang_vel_scale, "observation scale of the root angular velocity");
    v.field("dof_pos_scale", dof_pos_scale, "observation scale of joint angles minus defaults");
    v.field("dof_vel_scale", dof_vel_scale, "observation scale of joint velocities");
    v.field("cmd_scale", cmd_scale, "observation scales of the command [vx, vy, yaw rate]");
    v.field("gait_period", gait_period, "period of the gait phase clock in the observation, s");
    v.field("self_collision", self_collision, "all (every pair but parent-child) or floor (no self-collision)");
    v.field("floor_friction", floor_friction, "friction coefficient of the floor the robot stands on");
    v.field("fall_height", fall_height, "root height below which the robot counts as fallen, m");
    v.field("solver", solver, "ODE constraint solver: exact (dWorldStep) or quickstep (sim.solver_iterations sweeps)");
    v.field("floating_base", floating_base, "give a URDF root link without a joint a free joint (a mobile robot)");
  }
};

}  // namespace grove::robot
