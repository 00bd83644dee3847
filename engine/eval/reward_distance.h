// Expert reward distance (seed 000 C.2): how fast a policy converges under a
// task's expert criterion (e.g. forward velocity for Ant running forward),
// independent of the reward actually trained on. "The area above the expert
// reward curve throughout training"; lower is faster.
//
// Precise definition used here. Training is a sequence of iterations i = 1..n;
// iteration i ends at cumulative env step s_i (s_0 = 0, s strictly increasing)
// and has mean expert reward e_i over its steps. The curve is the step function
// e(s) = e_i on (s_{i-1}, s_i]. With a reference maximum r_max > 0 (the expert
// reward of a converged policy, e.g. the task's target speed), the normalised
// gap of iteration i is g_i = clamp((r_max - e_i) / r_max, 0, 1) — rewards above
// r_max count as converged, below 0 as not at all — and
//
//     distance = sum_i g_i (s_i - s_{i-1}) / s_n        in [0, 1]
//
// i.e. the area between the line r_max and the curve (capped to [0, r_max]),
// divided by the area of the box r_max x s_n. 0: converged from the first step;
// 1: never any expert reward. Comparing runs needs the same r_max and budget s_n.
// `area` is the same quantity unnormalised: sum_i (r_max - clamp(e_i, 0, r_max)) (s_i - s_{i-1}).
#pragma once

#include <cstdint>
#include <vector>

namespace grove::eval {

struct RewardCurvePoint {
  int64_t env_steps = 0;      // cumulative env steps at the end of the iteration
  double expert_reward = 0;   // mean expert reward during the iteration
};

struct RewardDistance {
  double distance = 0;   // normalised, in [0, 1]
  double area = 0;       // unnormalised, expert-reward units x env steps
  int64_t total_steps = 0;
  int points = 0;
};

// Throws std::invalid_argument if r_max <= 0, the curve is empty, or env_steps
// are not strictly increasing and positive.
RewardDistance expert_reward_distance(const std::vector<RewardCurvePoint>& curve, double r_max);

}  // namespace grove::eval
