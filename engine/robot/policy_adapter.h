// PolicyAdapter: the observation a policy was trained on, and how its actions become joint
// targets. A project chooses one by name (robot.adapter); make_adapter() is the registry.
//
// "legged_gym_walk": the observation of unitree_rl_gym's deploy_mujoco.py (the spec the G1
// walking policy motion.pt is run with), n = policy joints, 9 + 3 n + 2 values:
//   [0:3]   root angular velocity in the root frame * ang_vel_scale
//   [3:6]   projected gravity: the unit gravity direction in the root frame
//   [6:9]   command (vx, vy, yaw rate) * cmd_scale
//   [9:9+n]       (q - default_angles) * dof_pos_scale
//   [9+n:9+2n]    qd * dof_vel_scale
//   [9+2n:9+3n]   the previous action (raw policy output)
//   [9+3n:9+3n+2] sin, cos of 2 pi (t mod gait_period) / gait_period, t = simulated time
// Actions: q_target = a * action_scale + default_angles for the policy joints.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/robot/robot_rig.h"

namespace grove::robot {

class PolicyAdapter {
 public:
  virtual ~PolicyAdapter() = default;
  virtual std::string name() const = 0;
  virtual int obs_dim() const = 0;
  virtual int act_dim() const = 0;
  virtual void reset() = 0;
  // The observation for the rig's current state and a velocity command.
  virtual std::vector<float> observe(const RobotRig& rig, const std::vector<double>& command) = 0;
  // Targets of all driven joints (policy joints from the action, the rest at q_bar). Non-finite
  // actions count as 0. Remembers the action for the next observation.
  virtual std::vector<double> targets(const RobotRig& rig, const std::vector<float>& action) = 0;
};

std::vector<std::string> adapter_names();  // "none" is not an adapter: no policy at all
// Throws RobotError for an unknown name (listing the known ones).
std::unique_ptr<PolicyAdapter> make_adapter(const std::string& name, const ResolvedRobot& robot);

}  // namespace grove::robot
