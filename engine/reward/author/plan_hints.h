// Planning hints: how a sampling planner should approach a skill, one table beside the
// posture modes (posture_mode.h), read when a project builds its planner (project/run_configs).
//
//   key poses      a kinematic search for the still pose the reward scores best
//                  (plan/key_pose.h): skills far from standing, which no small perturbation
//                  of standing finds. Lowering skills (bow, squat, touch the toes) and the
//                  held body-part poses ("put your hands on your hips").
//   target speed   a bound (rad/s) on how fast the upper body's PD targets move
//                  (PlannerConfig::max_target_speed): the held body-part poses, where a fast
//                  approach threw the body off balance and the planner let the pose go
//                  (hands on the hips, seed 1: unbounded the hands reached the hips in 0.7 s
//                  and left them at 1.4 s; bounded to 3 rad/s they stayed, 5.1 s in all). Not
//                  robust over seeds with the sampler's legs (9 runs, seeds 1-3, bounds 2-8
//                  rad/s: 3 passes, 2 falls); on the two-foot balance 6 of 6 held, so
//                  PlannerConfig::held_pose_target_speed is 3 rad/s by default. Not for skills
//                  that are motions on the sampler's legs (throw, wave, clap, box): a throw
//                  bounded to 3 rad/s released at 0.8 m/s instead of 1.5. With a leg controller
//                  the arms are bounded where their motion threw it over: the wave on one leg
//                  (2 rad/s), rope skips and side steps (1 rad/s), the sip while walking (3).
//   gait           walking (forward, backward, sideways), turning: the sampler finds no step (the weight over one
//                  foot, the other lifted, swung and put down where it catches the body, in that
//                  order); the legs follow a balance-feedback gait and the sampler plans the rest.
//   jump           a jump in place: the sampler never left the floor (gallery 2026-12-24); the
//                  legs follow a jump controller (plan/jump_controller.h): one crouch, push,
//                  flight and landing, then standing.
//   both feet      held arm poses (hands on the hips): with the sampler's legs,
//                  hands on the hips passed 3 of 9 runs and fell in 2 (the arms' approach tipped
//                  the body, 2026-12-18); on the stance controller's two-foot balance, 6 of 6
//                  seeds held the hips 8.9-9.4 s and none fell (2026-12-25).
//   jump to X      the letter X: the sampler never set the feet apart (gallery 2026-12-25) and
//                  sliding them apart on two-foot balance stuck or tipped over; one jump in place
//                  that lands with the feet 0.48 m apart, the sampler has the arms (at most
//                  2 rad/s: seeds 1, 3, 4 of 1-4 pass, seed 2 falls forward 2 s after landing).
//   rope skips     jump rope: six small jumps of the jump controller (rope_skips), the arms
//                  bounded to 1 rad/s (the sampler never left the floor and fell).
//   keyframes      kneeling, sitting on the floor: the sampler fell on its face or back (gallery
//                  2026-12-25: the kneel held 0.3 s, the sit 0.3 s); the legs, abdomen and
//                  arms follow timed poses down onto the knees or the seat.
//   squat          a squat, alone or with arm skills: the sampler and the key poses stood straight
//                  (gallery 2026-12-25); the legs follow the stance controller's squat
//                  (squat_for: knees, pelvis and trunk ramp down together, ankles and trunk balance).
//   stance         one-leg poses (stand on one leg, bend one knee, raise a knee, kick, hop): the sampler never moved the
//                  weight over one foot before lifting the other (gallery 2026-12-24: held 0.2 s
//                  at most); the legs follow a stance controller (plan/stance_controller.h).
#pragma once

#include <string>

namespace grove::reward {

struct PlanHints {
  bool key_poses = false;
  double max_target_speed = 0.0;  // rad/s, 0 = no bound
  // Moving skills (walk, run, turn, the catwalk): the legs follow a gait
  // (plan/gait_controller.h) at this pelvis velocity in its heading frame (m/s, x forward,
  // y left) and toward this heading change (rad, + = left), feet on the centre line if narrow.
  bool gait = false;
  double gait_forward = 0.0, gait_lateral = 0.0, gait_turn = 0.0;
  bool gait_narrow = false;
  // One-leg poses: the foot that stands (0 left, 1 right; -1 = none); the other leg is lifted
  // with its knee bent behind (plan/stance_controller.h, stance_for).
  int stance_support = -1;
  // ... or with the other knee raised in front (a knee raise, plan/stance_controller.h
  // knee_raise_for).
  bool stance_knee_raise = false;
  // ... and kicking from it (knee_raise_for + its kick, plan/stance_controller.h kick_for).
  bool stance_kick = false;
  // ... or hopping on the support foot (plan/stance_controller.h hop_for).
  bool stance_hop = false;
  // Held arm poses on both feet (hands on the hips): the legs stand on a balance controller
  // (plan/stance_controller.h, both_feet_for) and the planner has the arms.
  bool stance_both = false;
  // A jump in place (plan/jump_controller.h), landing with each hip abducted by this (rad;
  // the letter X: a jump to a wide stance).
  bool jump_in_place = false;
  double jump_splay = 0.0;
  // Rope skips: six small jumps in place (plan/jump_controller.h, rope_skips).
  bool jump_rope = false;
  // A squat on both feet (plan/stance_controller.h, squat_for), beginning at this share of the
  // episode (a sequence's later step: "raise your arms then squat" squats from halfway).
  bool squat = false;
  double squat_start_share = 0.0;
  // Timed poses down to the floor (plan/keyframe_controller.h): "kneel" or "sit" ("" = none).
  std::string keyframes;
};

// held_pose_speed: the bound for held poses (PlannerConfig::held_pose_target_speed); 0 turns
// the held-pose hints off (key poses and bound), the lowering skills keep their key poses.
PlanHints plan_hints_for_instruction(const std::string& instruction, double held_pose_speed);

}  // namespace grove::reward
