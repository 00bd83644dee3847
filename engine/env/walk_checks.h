// The diagnostic checks of seed 001 Task 2.C (test_module2.py) on a WalkEnv:
//   zero_step    one zero-action step after reset: observation and reward finite, the step
//                counter at 1;
//   hold         the same zero action for `hold_steps` (500) steps: stable unless the episode
//                terminates (the termination step and reason are reported);
//   joint <name> one joint commanded with +1 (all others 0) for `actuation_steps` from the
//                start pose: the joint must move toward its target by at least a quarter of the
//                commanded offset (direction and magnitude of the mapping), and whether the
//                perturbation made the character fall is reported.
// Each start (the neutral pose, or every library pose) gets all three; the mapping and limit
// report and the raw / clamped pose log come with them.
#pragma once

#include <string>
#include <vector>

#include "engine/env/walk_env.h"

namespace grove::env {

struct WalkCheck {
  std::string name;     // "zero_step", "hold", "joint right_knee", ...
  bool pass = false;
  std::string detail;
};

struct WalkStartReport {
  int pose_index = -1;
  WalkReset reset;
  std::vector<WalkCheck> checks;
  std::vector<float> hold_states;  // frames x body states (engine/model/body_state.h) of the hold, for rendering
  int hold_frames = 0;
};

struct WalkCheckOptions {
  int hold_steps = 500;
  int actuation_steps = 20;
  bool joints = true;  // run the single-joint actuation checks
};

WalkStartReport run_walk_checks(WalkEnv& env, int pose_index, const WalkCheckOptions& options = {});
// The mapping and limits as text lines (pose index, joint, limits in degrees, dmax, gains).
std::string walk_mapping_report(const WalkEnv& env);
// The raw / clamped values of a reset, one line per joint.
std::string walk_reset_report(const WalkEnv& env, const WalkReset& reset);

}  // namespace grove::env
