#include "engine/reward/author/plan_hints.h"

#include "engine/reward/author/instruction_parser.h"
#include "engine/reward/author/posture_mode.h"

namespace grove::reward {

namespace {
// m/s: the fastest instruction the gait takes (it walks at ~0.9 m/s; the locomotion check
// accepts 50-150% of the speed asked).
constexpr double kGaitMaxSpeed = 1.5;
// rad: each hip's abduction landing the letter X's jump (the feet 0.48 m apart, the controller
// alone, 2026-12-25; 0.10 landed them 0.40 m apart).
constexpr double kLetterXSplay = 0.14;
constexpr double kLetterXArmSpeed = 2.0;
// rad/s: the arms while stepping sideways (below).
constexpr double kSideStepArmSpeed = 1.0;
// rad/s: the arms during rope skips (below).
constexpr double kRopeArmSpeed = 1.0;
// rad/s: the arm of a wave on one leg (below).
constexpr double kStanceWaveArmSpeed = 2.0;
// rad/s: the arms while hopping on one leg (below).
constexpr double kStanceHopArmSpeed = 1.0;
// Skills that leave the legs to a squat (the arms' and the trunk's).
bool squat_compatible(const std::string& skill) {
  return skill == "squat" || skill == "raise_arms" || skill == "lower_arms" || skill == "arms_forward" ||
         skill == "t_pose" || skill == "clap" || skill == "wave" || skill == "stand_still";
}
// A still pose with a body part at a target on the standing body (the hips, a shoulder, the
// head): the held body-part poses of the table above.
bool holds_part_pose(const std::string& skill) { return skill == "part_target"; }
// ... moving a part of the upper body (a hand, an elbow, the head): the legs can stand still.
bool moves_upper_body(const offline::SkillCall& c) {
  return c.part == "hand" || c.part == "lower_arm" || c.part == "head";
}
}  // namespace

PlanHints plan_hints_for_instruction(const std::string& instruction, double held_pose_speed) {
  PlanHints h;
  if (posture_for_instruction(instruction) == PostureMode::Lower) h.key_poses = true;
  const offline::ParsedInstruction p = offline::parse_instruction(instruction);
  bool held = !p.skills.empty(), upper = true;
  for (const auto& c : p.skills) held = held && holds_part_pose(c.skill), upper = upper && moves_upper_body(c);
  if (held && held_pose_speed > 0.0) {
    h.key_poses = true;
    h.max_target_speed = held_pose_speed;
    h.stance_both = upper;
  }
  // The cup at the mouth is a held pose too, also while walking: unbounded, the hand reached the
  // mouth after 4-9 s and left it within 0.3 s (seeds 1-4, 2026-12-25); bounded to 3 rad/s it
  // stayed 2.8 s and 2.2 s at seeds 1 and 3 (seeds 2 and 4 still wandered off within 0.6 s; with
  // key poses it got there in 1-2 s and held 0.8 s at most in 6 runs).
  for (const auto& c : p.skills)
    if (c.skill == "sip" && held_pose_speed > 0.0) h.max_target_speed = held_pose_speed;
  for (const auto& c : p.skills) {
    if (c.skill == "locomotion" || c.skill == "model_walk") {
      // The speeds of the templates and checks: walk 1 m/s unless the instruction says.
      // The gait walks forward, backward and sideways (plan/gait_controller.h).
      const double v = c.speed > 0 ? c.speed : 1.0;
      const bool forward = c.direction.empty() || c.direction == "forward";
      const bool backward = c.direction == "backward";
      // Sideways: the gait's side steps with the arms at most kSideStepArmSpeed (unbounded,
      // their motion threw the side steps over in 2 of 4 runs; bounded, 12 of 12 walked,
      // 2026-12-25).
      const bool sideways = c.direction == "left" || c.direction == "right";
      if (sideways && c.skill == "locomotion") {
        h.gait = true;
        h.gait_lateral = c.direction == "left" ? v : -v;
        h.max_target_speed = kSideStepArmSpeed;
        continue;
      }
      // Nor does it run: at 3 m/s the corrections chased the speed and it fell (2026-12-24),
      // where the sampler alone stays up.
      if (!(forward || backward) || v > kGaitMaxSpeed) continue;
      h.gait = true;
      h.gait_forward = backward ? -v : v;
      h.gait_narrow = h.gait_narrow || c.skill == "model_walk";
    } else if (c.skill == "one_leg") {
      h.stance_support = c.side == "right" ? 1 : 0;
    } else if (c.skill == "lift_leg" || c.skill == "kick") {
      h.stance_support = c.side == "left" ? 1 : 0;  // the other leg stands
      h.stance_knee_raise = true;
      h.stance_kick = c.skill == "kick";
    } else if (c.skill == "hop" && (c.direction.empty() || c.direction == "up")) {
      h.stance_support = c.side == "right" ? 1 : 0;  // hop on the left leg: the left stands
      h.stance_hop = true;
    } else if (c.skill == "bend_knee" && (c.side == "left" || c.side == "right")) {
      h.stance_support = c.side == "right" ? 0 : 1;  // the other leg stands
    } else if (c.skill == "jump" && c.direction == "in_place") {
      // Only in place: the controller's jump forward pitched over at take-off and fell
      // (2026-12-25, the controller alone); that stays with the sampler (which never leaves
      // the floor).
      h.jump_in_place = true;
    } else if (c.skill == "jump_rope") {
      // Rope skips (plan/jump_controller.h rope_skips): the sampler never left the floor and
      // fell (gallery 2026-12-25). The arms at most kRopeArmSpeed: unbounded, their motion
      // threw the skips off balance (6 of 32 runs of seven candidates passed), bounded seeds 1-6
      // passed.
      h.jump_rope = true;
    } else if (c.skill == "turn") {
      const double deg = offline::turn_target_degrees(c);
      h.gait = true;
      h.gait_turn = (c.direction == "right" ? -1.0 : 1.0) * deg * 3.14159265358979 / 180.0;
    }
  }
  // A stance for the one-leg poses alone or with a wave. With a wave on top ("wave with the left
  // hand while standing on one leg") and the arm unbounded, the arm's swing tipped it over
  // within 2-3 s in 3 of 4 seeds (2026-12-25); bounded to 2 rad/s, seeds 1, 3, 4, 5 of 1-7 waved
  // on one leg to the end (seed 2 slid into a split, 6 and 7 fell late). A gait wins over a stance.
  bool waves = false;
  for (const auto& c : p.skills) {
    waves = waves || c.skill == "wave";
    if (c.skill != "one_leg" && c.skill != "bend_knee" && c.skill != "lift_leg" && c.skill != "kick" &&
        c.skill != "hop" && c.skill != "stand_still" && c.skill != "wave")
      h.stance_support = -1;
  }
  if (h.gait) h.stance_support = -1;
  if (waves && h.stance_support >= 0) h.max_target_speed = kStanceWaveArmSpeed;
  if (h.stance_hop && h.stance_support >= 0) h.max_target_speed = kStanceHopArmSpeed;
  if (h.stance_support < 0) h.stance_knee_raise = h.stance_kick = h.stance_hop = false;
  if (h.gait || h.stance_support >= 0) h.stance_both = false;
  // A squat with at most arm skills beside it (before, after or with it).
  bool squat_ok = true;
  for (const auto& c : p.skills) {
    squat_ok = squat_ok && squat_compatible(c.skill);
    if (c.skill == "squat") {
      h.squat = true;
      h.squat_start_share = p.steps > 1 ? static_cast<double>(c.step) / p.steps : 0.0;
    }
  }
  if (!squat_ok || h.gait || h.stance_support >= 0) h.squat = false;
  if (h.squat) h.stance_both = false;
  // Kneeling or sitting alone ("kneel down"; not "kneel then ...": the keyframes start from
  // standing at t = 0 and do not stand up again).
  if (p.skills.size() == 1 && (p.skills[0].skill == "kneel" || p.skills[0].skill == "sit") && p.skills[0].step == 0)
    h.keyframes = p.skills[0].skill;
  // The letter X alone: a jump in place to a wide stance (the check asks the feet 0.4 m apart;
  // they stand 0.18 m apart).
  if (p.skills.size() == 1 && p.skills[0].skill == "letter" && p.skills[0].letter == 'X') {
    h.jump_in_place = true;
    h.jump_splay = kLetterXSplay;
    // The arms rise at most this fast (rad/s): unbounded, their swing during the jump turned
    // the body in the air and it fell in 2 of 4 seeds; bounded to 2 rad/s, 1 of 4 (2026-12-25).
    h.max_target_speed = kLetterXArmSpeed;
  }
  // A jump only alone (its legs cannot also walk, turn or stand on one foot).
  for (const auto& c : p.skills)
    if (c.skill != "jump" && h.jump_splay == 0.0) h.jump_in_place = false;
  if (h.gait || h.stance_support >= 0) h.jump_in_place = false;
  // Rope skips only alone.
  h.jump_rope = h.jump_rope && p.skills.size() == 1;
  if (h.jump_rope) h.max_target_speed = kRopeArmSpeed;
  return h;
}

}  // namespace grove::reward
