#include "engine/reward/author/plan_hints.h"

#include "engine/reward/author/instruction_parser.h"
#include "engine/reward/author/posture_mode.h"

namespace grove::reward {

namespace {
// A still pose with a body part at a target on the standing body (the hips, a shoulder, the
// head): the held body-part poses of the table above.
bool holds_part_pose(const std::string& skill) { return skill == "part_target"; }
}  // namespace

PlanHints plan_hints_for_instruction(const std::string& instruction, double held_pose_speed) {
  PlanHints h;
  if (posture_for_instruction(instruction) == PostureMode::Lower) h.key_poses = true;
  const offline::ParsedInstruction p = offline::parse_instruction(instruction);
  bool held = !p.skills.empty();
  for (const auto& c : p.skills) held = held && holds_part_pose(c.skill);
  if (held && held_pose_speed > 0.0) {
    h.key_poses = true;
    h.max_target_speed = held_pose_speed;
  }
  return h;
}

}  // namespace grove::reward
