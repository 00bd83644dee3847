// PlannerConfig: the settings of the predictive-sampling planner, defaults in
// one place (this struct) and described once through visit() so the project
// file, the CLI help and the round-trip test all read the same list.
//
// The defaults are tuned for the quickstart (humanoid15, "raise both arms above
// your head" from the offline author plus the posture layer, 30 Hz control / 120 Hz
// physics, assist off): MJPC's predictive sampling (nominal warm start shifted each
// step, spline knots, a small rollout count) with two additions for PD-target
// characters, the exploration focus (background_noise, home_relax) and the home
// candidate. Over seeds 1-4 the character stands all 10 s and raises both hands
// above the top of its head by 1.6-2.7 s. Measure with `grove bench mpc`.
#pragma once

#include <cstdint>
#include <string>

namespace grove::plan {

struct PlannerConfig {
  int rollouts = 10;                  // K: the nominal plan + K-1 perturbations
  double horizon = 0.5;               // seconds simulated per rollout
  int knots = 2;                      // spline knots spanning the horizon
  std::string interpolation = "cubic";
  double noise = 0.2;                 // std of knot perturbations, fraction of each target range's half-width
  double temperature = 0.0;           // 0 = take the best rollout; > 0 = softmax blend
  int elites = 1;                     // > 1: the nominal becomes the mean of the best `elites` (CEM)
  double discount = 1.0;              // reward at horizon step h weighs discount^h
  double background_noise = 0.09;     // noise multiplier of joints that move none of the bodies the reward reads
  double home_relax = 2.0;            // 1/s: background joints' nominal targets relax toward the defined pose
  int iterations = 1;                 // planning iterations per control step (MJPC plans continuously)
  bool home_candidate = true;         // one candidate holds the defined pose's targets
  bool key_poses = false;             // candidates that move toward the reward's best still poses (plan/key_pose.h)
  bool key_poses_when_lowering = true;  // key_poses for skills that lower the body on purpose (posture mode lower)
  double key_relax = 1.0;             // 1/s: with key_poses, the nominal targets relax toward the key pose
  double max_target_speed = 0.0;      // rad/s: bound on how fast the upper body's PD targets move (0 = none)
  // rad/s: max_target_speed (and key_poses) for held body-part poses; off by default (hands on
  // the hips, 9 runs over seeds 1-3 and bounds 2-8 rad/s: 3 passes, 2 falls; unbounded without
  // key poses the character stands and never reaches the hips, but never falls)
  double held_pose_target_speed = 3.0;
  bool gait = true;                   // moving skills: the legs follow a balance-feedback gait (plan/gait_controller.h)
  bool stance = true;                 // one-leg poses, knee raises, kicks: the legs follow a stance controller (plan/stance_controller.h)
  bool jump = true;                   // jumps on both feet: the legs follow a jump controller (plan/jump_controller.h)
  bool keyframes = true;              // kneeling, sitting: the legs, abdomen and arms follow timed poses (plan/keyframe_controller.h)
  int threads = 2;                    // rollout threads (parallel mode)
  bool deterministic = false;         // one rollout thread, fixed seed: same numbers every run
  int64_t seed = 1;                   // noise generator seed

  template <class V> void visit(V& v) {
    v.field("rollouts", rollouts, "rollouts per control step: the nominal plan + rollouts-1 perturbations");
    v.field("horizon", horizon, "planning horizon in simulated seconds");
    v.field("knots", knots, "spline knots spanning the horizon");
    v.field("interpolation", interpolation, "spline between knots: zero, linear or cubic");
    v.field("noise", noise,
            "std of the Gaussian knot perturbations, as a fraction of each actuator's target half-range");
    v.field("temperature", temperature,
            "0 = execute the best rollout; > 0 = softmax blend of rollouts, in units of the cost spread");
    v.field("elites", elites,
            "1 = execute the best rollout (predictive sampling); > 1 = the mean of the best N (cross-entropy "
            "elite averaging: noise in the joints the reward does not care about averages out)");
    v.field("discount", discount, "per-control-step reward discount over the horizon, in (0, 1]");
    v.field("background_noise", background_noise,
            "noise multiplier for the joints that move none of the bodies the skill's reward reads (the legs "
            "when raising the arms); 1 = explore every joint alike");
    v.field("home_relax", home_relax,
            "rate (1/s) at which the nominal targets of the background joints relax toward the defined pose, so "
            "that the joints the skill does not need do not random-walk off balance (0 = never)");
    v.field("iterations", iterations,
            "planning iterations per control step, each warm-started from the last (more = stronger, slower)");
    v.field("home_candidate", home_candidate,
            "one candidate holds the PD targets of the model's defined pose: a stable fallback the search "
            "can always return to");
    v.field("key_poses", key_poses,
            "two candidates move toward still poses found by a kinematic search of the reward (the best pose, "
            "and the best balance over the support, e.g. the weight over the stance foot): skills far from "
            "standing get a destination no small perturbation finds. Off by default for other skills: on "
            "standing skills (raise the arms, the letter I) it made them fail (README, 'Key poses')");
    v.field("key_poses_when_lowering", key_poses_when_lowering,
            "turn key_poses on for skills that lower the body on purpose (bow, bend, squat, touch the toes: "
            "posture mode lower), where sampling alone does not find the pose; the project resolves it");
    v.field("key_relax", key_relax,
            "with key_poses: rate (1/s) at which every nominal target relaxes toward the current key pose, "
            "so the pose is held once reached (0 = only the key candidates pull)");
    v.field("max_target_speed", max_target_speed,
            "bound (rad/s) on how fast every candidate's PD targets of the upper body move (the legs down to "
            "the feet keep quick balance steps): slow, deliberate motions that do not throw the body off "
            "balance (0 = none)");
    v.field("held_pose_target_speed", held_pose_target_speed,
            "for skills that hold a body part at a target (\"put your hands on your hips\"): key_poses on and "
            "this max_target_speed, unless max_target_speed is set (0 = neither; reward/author/plan_hints.h)");
    v.field("gait", gait,
            "for skills that walk (forward, or backward at up to 0.5 m/s) or turn, on a model with humanoid15's "
            "leg joints: the legs follow a "
            "SIMBICON-style gait (the stance foot alternates on a clock, the swing foot lands where it catches the "
            "body) and the sampler plans the other joints; false = the sampler plans the legs too");
    v.field("stance", stance,
            "for one-leg poses (stand on one leg, bend one knee, raise a knee, kick) on a model with humanoid15's "
            "leg joints: the "
            "legs follow a balance controller (the weight moved over the support foot, the other foot lifted, "
            "the ankle keeping the balance) and the sampler plans the other joints; false = the sampler plans "
            "the legs too");
    v.field("jump", jump,
            "for a jump in place, the letter X and rope skips (not yet a jump forward) on a model with humanoid15's leg "
            "joints: the legs follow a jump controller (crouch, push, flight, landing on a clock, the ankles "
            "balancing on the floor) and the sampler plans the other joints; false = the sampler plans the legs "
            "too");
    v.field("keyframes", keyframes,
            "for kneeling and sitting down (on the floor) on a model with humanoid15's leg joints: the legs, the "
            "abdomen and the arms follow timed poses (kneeling: the trunk and arms forward as the knees bend, the "
            "knees dropped to the floor, the thighs upright over them; sitting: the pelvis dropped behind the feet, "
            "the legs straightened in front) and the sampler plans the neck; false = the sampler plans them too");
    v.field("threads", threads, "rollout worker threads in parallel mode (each owns a World)");
    v.field("deterministic", deterministic,
            "one rollout thread and a fixed seed: the same executed controls every run");
    v.field("seed", seed, "seed of the perturbation noise");
  }

  // Threads actually used: 1 in deterministic mode.
  int effective_threads() const { return deterministic ? 1 : threads; }
};

// Throws std::invalid_argument with a message naming the field, the value and
// the allowed range (rollouts < 1, horizon <= 0, NaN noise, ...).
void validate(const PlannerConfig& c);

}  // namespace grove::plan
