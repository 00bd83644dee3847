// The assist as a visible crutch: the upright assist's torque as a share of body weight x
// standing height (m g h, the torque that holds the whole body horizontal at arm's length
// of its height), its mean and max over a run, and a check that fails above a limit.
#pragma once

#include <vector>

#include "engine/eval/skill_checks.h"

namespace grove::eval {

struct AssistShare {
  double mean = 0.0;      // mean |tau| / (m g h)
  double max = 0.0;       // max  |tau| / (m g h)
  double mean_nm = 0.0;   // mean |tau|, N m
  double max_nm = 0.0;
  double reference_nm = 0.0;  // m g h
};

// torque_nm: |assist torque| per frame (N m); reference_nm = m g h (> 0).
AssistShare assist_share(const std::vector<float>& torque_nm, double reference_nm);
// "assist_share": passes when the mean share is at most `limit` (e.g. 0.05).
SkillCheck check_assist_share(const AssistShare& s, double limit);

}  // namespace grove::eval
