// Skill checks: did the character do what the instruction asked? These are the
// acceptance criteria of the example projects, evaluated on a result trajectory,
// independent of the reward that was optimised:
//   hands_above_head  both hands above the top of the head (head origin + head_top_offset
//                     along the head's up axis) at some time within the first `within_s`
//                     seconds; reports when it first happened and for how long.
//   right_angle_bow   torso-to-thigh angle 90 +/- 15 degrees held for >= 1 s
//                     (reward/expert_rewards.h measures the angle).
//   forward_speed     mean root velocity along +x over the second half >= 1 m/s.
// Which checks apply is decided from the instruction words / task name; none may apply.
#pragma once

#include <string>
#include <vector>

#include "engine/reward/reward_inputs.h"

namespace grove::eval {

struct SkillCheck {
  std::string name;
  bool passed = false;
  std::string detail;
  double value = 0.0;  // the number behind the verdict (seconds, degrees, m/s)
};

struct SkillCheckModel {
  reward::RewardModelInfo info;
  double head_top_offset = 0.0;  // crown above the head body's origin (m), in the defined pose
};

struct TrajectoryView {
  const float* states = nullptr;  // [frames, bodies, 13]
  int frames = 0;
  int bodies = 0;
  double dt = 1.0 / 30.0;
};

// Names of the checks that apply to an instruction / task.
std::vector<std::string> applicable_checks(const std::string& instruction, const std::string& task);

SkillCheck check_hands_above_head(const SkillCheckModel& m, const TrajectoryView& t, double within_s = 10.0);
SkillCheck check_right_angle_bow(const reward::RewardModelInfo& info, const TrajectoryView& t,
                                 double tolerance_deg = 15.0, double hold_s = 1.0);
SkillCheck check_forward_speed(const TrajectoryView& t, double min_speed = 1.0);

// All applicable checks.
std::vector<SkillCheck> run_skill_checks(const std::string& instruction, const std::string& task,
                                         const SkillCheckModel& m, const TrajectoryView& t);

}  // namespace grove::eval
