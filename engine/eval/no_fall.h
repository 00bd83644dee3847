// The no-fall check: is the character still on its feet? Applied to every skill run
// whose posture mode (reward/author/posture_mode.h) is not Down.
//
// A frame is "up" when
//   - the head body's origin is at least min_head_ratio x its standing height above the
//     floor: 90% for Stand and Move, 65% for Airborne (landing crouches), 30% for Lower
//     (bows, squats and toe touches bring the head down on purpose), and
//   - no body other than the allowed ones touches the floor (ground probes of its geoms
//     within contact_tolerance): the feet, and for Lower also the hands.
// The check passes when the head rule holds in every frame and each other body touches
// the floor for at most max_contact_s (0.1 s) in all. Its detail names the lowest head
// height and when, and every body that touched the floor with its time and first contact.
#pragma once

#include <vector>

#include "engine/eval/check_model.h"
#include "engine/eval/skill_checks.h"
#include "engine/reward/author/posture_mode.h"

namespace grove::eval {

struct NoFallRule {
  double min_head_ratio = 0.9;
  std::vector<int> allowed;     // bodies that may touch the floor
  double max_contact_s = 0.1;   // per other body, in all
};

NoFallRule no_fall_rule(const SkillCheckModel& m, reward::PostureMode mode);

// Per frame: head rule and contact rule both hold at that frame.
std::vector<char> up_frames(const SkillCheckModel& m, const TrajectoryView& t, const NoFallRule& rule);

SkillCheck check_no_fall(const SkillCheckModel& m, const TrajectoryView& t, reward::PostureMode mode);

}  // namespace grove::eval
