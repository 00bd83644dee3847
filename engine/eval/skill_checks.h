// Skill checks: did the character do what the instruction asked, while on its feet?
// Acceptance criteria evaluated on a result trajectory, independent of the reward that
// was optimised.
//
// run_skill_checks() gives, for a skill task:
//   no_fall   (eval/no_fall.h) unless the instruction's posture mode is Down: head height
//             relative to standing and which bodies other than the feet touch the floor;
//   one check per SkillCall of the offline parse of the instruction (a compound gets one
//             per part), with the call's side / direction / angle / speed / letter. Each
//             check states its criterion with numbers in `detail` and puts the number
//             behind the verdict in `value`. Only frames where the character is up (the
//             no-fall rule holds at that frame) count, so a pose reached while lying on
//             the floor never passes.
// ant_forward gets forward_speed. Other tasks get none (cartpole's balance is the
// solver's). The criteria of every skill are listed in engine/eval/CHECKS.md.
#pragma once

#include <string>
#include <vector>

#include "engine/eval/check_model.h"
#include "engine/reward/author/instruction_parser.h"
#include "engine/reward/author/posture_mode.h"

namespace grove::eval {

struct SkillCheck {
  std::string name;
  bool passed = false;
  std::string detail;
  double value = 0.0;  // the number behind the verdict (seconds held, metres, degrees, m/s)
};

// Frames that count for skill checks: 1 where the character is up by the no-fall rule
// of `mode` (every frame for Down).
std::vector<char> up_frames(const SkillCheckModel& m, const TrajectoryView& t, reward::PostureMode mode);

// The check of one parsed skill call, over the frames marked in `up`.
SkillCheck check_skill(const reward::offline::SkillCall& call, const SkillCheckModel& m, const TrajectoryView& t,
                       const std::vector<char>& up);

SkillCheck check_forward_speed(const TrajectoryView& t, double min_speed = 1.0);

// All checks of an instruction / task (see above): no_fall first, then one per skill call.
std::vector<SkillCheck> run_skill_checks(const std::string& instruction, const std::string& task,
                                         const SkillCheckModel& m, const TrajectoryView& t);

// True when every check passed (an empty list passes).
bool all_passed(const std::vector<SkillCheck>& checks);

}  // namespace grove::eval
