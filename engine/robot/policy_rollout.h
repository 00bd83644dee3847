// A rollout of a robot under PD, with or without a policy, and its locomotion figures.
//
// Every policy period: the rig advances policy_every physics steps with the current targets,
// then (with a policy) the adapter observes, the policy acts and the targets change — the
// loop of deploy_mujoco.py (the first observation comes after one period at q_bar).
// Without a policy the joints hold q_bar (the standing test).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/robot/policy_adapter.h"
#include "engine/robot/robot_rig.h"
#include "engine/robot/torch_policy.h"

namespace grove::robot {

struct RolloutOptions {
  double seconds = 20.0;
  std::vector<double> command{0.0, 0.0, 0.0};
  double record_hz = 25.0;   // body-state frames kept for video (0 = none)
};

struct RolloutMetrics {
  double seconds = 0.0;            // simulated
  double wall_seconds = 0.0;
  int64_t policy_steps = 0;
  double distance_m = 0.0;         // |xy displacement| of the root
  double forward_m = 0.0;          // displacement along the initial heading
  double lateral_m = 0.0;          // displacement to the left of the initial heading
  double path_m = 0.0;             // length of the root's xy path (turning walks loop)
  double mean_path_speed = 0.0;    // path_m / seconds
  double mean_forward_speed = 0.0;  // forward_m / seconds
  double mean_lateral_speed = 0.0;
  double mean_yaw_rate = 0.0;      // rad/s
  double heading_drift_deg = 0.0;  // yaw change minus command yaw rate * time
  bool fell = false;
  double fall_time = -1.0;         // s, first frame below fall_height or tilted > 60 deg
  std::string fall_reason;
  double min_root_height = 0.0, start_root_height = 0.0;
  double max_tilt_deg = 0.0;       // root z axis from vertical
  double max_abs_torque = 0.0;     // N m, over all PD ticks
  double max_joint_error = 0.0;    // rad, |q - q_target| over the run (after the first second)
  bool diverged = false;
};

struct RolloutResult {
  RolloutMetrics metrics;
  std::vector<std::vector<float>> frames;  // [bodies x kBodyStateWidth] at record_hz
  std::vector<double> times;
};

// policy/adapter both null: hold the default pose. The rig is reset first.
RolloutResult run_rollout(RobotRig& rig, PolicyAdapter* adapter, TorchPolicy* policy, const RolloutOptions& options,
                          const std::function<void(double)>& progress = {});

}  // namespace grove::robot
