// StanceController: poses on one or both feet for a biped's legs (today the one-leg stand with
// the other knee bent and a hop on it, the knee raise and a front kick from it, and straight legs
// on both feet under a held arm pose, and a squat), held in
// balance by an ankle strategy, written as PD targets for Grove's position servos.
//
// The sampling planner alone never found these (gallery of 2026-12-24: the squat stood
// straight, one-leg stands held 0.2 s, the knee never rose): a squat needs hips, knees and
// ankles to move together while the weight stays over the feet, a one-leg stand needs the weight
// moved over one foot before the other lifts, and no small perturbation of standing scores
// better than standing on the way there. This controller supplies the way:
//
//   - the balance point is the centre of both feet, or, for a one-leg pose, moves to the
//     support foot over `shift` seconds (the weight first), after which the free leg lifts
//     over `lift` seconds (the pose second);
//   - the ankles of the feet on the floor act as a balance servo: their targets are the measured
//     angle plus ka d + kv v, d the centre of mass ahead of (beside) the balance point and v its
//     velocity in the heading frame, a torque that pushes the CoM back over the support (the
//     lateral sign is the opposite of the sagittal one: pressing the outer edge down pushes in);
//   - the support hips hold the pelvis at a world-frame lean and heading (SIMBICON's torso
//     control, as in plan/gait_controller.h), the support knees at their bend;
//   - the free leg's thigh is aimed at a world-frame angle, its knee bent, its foot level;
//   - the abdomen holds the trunk at its world-frame pitch (unless the planner has it).
//
// Like the gait it is a pure function of the World's state and time, so rollouts from any
// snapshot agree with the real world. Joints are found by humanoid15's names (plan/biped_joints.h).
//
// The squat (squat_for): 2026-12-24 a squat deeper than a 1.2 rad knee bend fell with the pelvis
// leaning toward 90 deg of hip flexion (humanoid15's x-y-z hip chain in gimbal lock) and the
// hips' yaw servo on; with the pelvis upright, the trunk on the hip strategy and the hips' z at
// the defined pose it holds (2026-12-25). Kicks swinging the free thigh (to 0.8-1.0 rad and back
// within 0.6-1.3 s) fell forward off the sole. Used: the one-leg stand (stance_for), the knee
// raise (knee_raise_for), the kick from its chamber (kick_for: the thigh stays up, the knee
// straightens) and the squat.
#pragma once

#include <vector>

#include "engine/model/model_spec.h"
#include "engine/plan/biped_joints.h"
#include "engine/plan/leg_controller.h"
#include "engine/sim/world.h"

namespace grove::plan {

struct StanceParams {
  int support = 2;            // 0 = on the left foot, 1 = on the right foot, 2 = on both
  double knee = 0.0;          // rad: the support knee(s) bend (a squat bends both)
  double lean = 0.0;          // rad: the pelvis's forward lean held by the support hip(s)
  double trunk = 0.0;         // rad: the torso's forward pitch in the world held by the abdomen
  bool hold_trunk = true;     // false: the planner moves the abdomen (a bow on one leg)
  double free_hip = 0.0;      // rad: the free thigh's forward angle from vertical in the world
  double free_knee = 0.0;     // rad: the free knee's bend
  double free_out = 0.05;     // rad: the free thigh's outward angle
  double start = 0.0;         // s: world time the pose begins (a sequence's later step)
  double shift = 1.5;         // s: weight shift onto the support foot (one-leg poses)
  double dwell = 0.0;         // s: a pause between the shift and the lift (0: lift as the weight arrives;
                              // 0.5-1 s let it overshoot the support foot and fall, 2026-12-24)
  double lift = 0.6;          // s: the pose's ramp after the shift (the free leg's lift, the squat's descent)
  double foot_ahead = 0.035;  // m: the foot's centre ahead of the ankle (humanoid15's sole)
  double ka = 3.0;            // rad/m: sagittal ankle feedback on the CoM offset
  double kv = 0.6;            // rad per m/s: ... on the CoM velocity
  double ka_lateral = 3.0;
  double kv_lateral = 2.0;    // (0.6-1.5 overshot the support foot after the weight shift)
  double ankle_limit = 0.1;            // rad: bound of the sagittal balance offset (the sole's length)
  double ankle_limit_lateral = 0.15;   // rad: ... sideways on one foot (0.05 rolled the weight off the 9 cm sole)
  bool lateral_position = false;       // sideways the ankles servo the legs' tilt (false: torque balance like sagittal)
  double torso_gain = 1.0;    // the support hips' pelvis-orientation error is multiplied by this
  // The hip strategy (a squat): the trunk's forward pitch less kt d + kvt v (rad per m, per m/s),
  // d and v the CoM's sagittal offset from the balance point and its velocity, once the pose
  // has ramped in: a CoM ahead of the feet raises the trunk, one behind leans it further.
  double kt = 0.0;
  double kvt = 0.0;
  double trunk_limit = 0.4;   // rad: bound of that correction
  // On both feet, the hips' z servo holds the pelvis's heading (true) or the defined pose (false:
  // a squat, where the flexed thigh's z axis is nearly horizontal and turning it swings the knee
  // sideways instead of turning the pelvis).
  bool yaw_servo = true;
  // A kick (kick_knee >= 0): kick_delay s after the lift, and then every kick_period s, the
  // free knee straightens to kick_knee for kick_time s and bends back (a front kick from the
  // knee raise's chamber).
  double kick_knee = -1.0;    // rad
  double kick_delay = 0.5;    // s
  double kick_period = 2.0;   // s
  double kick_time = 0.4;     // s
  int kick_count = 0;         // kicks in all (0 = without end)
  // Hops on the support foot (hop_count > 0, one-leg poses): hop_delay s after the lift, and
  // then every hop_period s, the support knee bends a further hop_crouch over hop_dip s, snaps
  // straight with the ankle pushing the toes down by hop_toe for hop_push s (the take-off), and
  // lands bent by hop_land over hop_settle s before it returns to `knee`.
  int hop_count = 0;
  double hop_delay = 0.5;     // s
  double hop_period = 1.5;    // s
  double hop_crouch = 0.3;    // rad
  double hop_dip = 0.3;       // s
  double hop_push = 0.15;     // s
  double hop_toe = 0.2;       // rad
  double hop_land = 0.3;      // rad
  double hop_settle = 0.4;    // s
  // In the air (hop_air s after the push) the foot is held level and the leg is placed as a
  // Raibert hopper places it: each step the hip's target is the measured angle moved by hop_cd d
  // + hop_cv v, d and v the CoM's offset from the foot and its velocity, so that the foot lands
  // under the CoM plus hop_cv / hop_cd of its velocity and the landing catches it. (An absolute
  // thigh angle cd d + cv v, as the gait's swing leg, does not converge in the air: d is measured
  // from the foot being moved; the searched hops fell sideways after landing.)
  double hop_air = 0.15;      // s
  double hop_cd = 0.5, hop_cv = 0.2;          // rad per m, per m/s (sagittal)
  double hop_cd_lat = 0.5, hop_cv_lat = 0.2;  // (sideways)
};

// A one-leg stand on `support`: the other foot lifted behind, its knee bent 1.34 rad (77 deg),
// the thigh 0.17 rad forward, the support knee bent 0.13 rad. First (2026-12-24) hand-set gains,
// 15 of 22 one-at-a-time changes stood; since 2026-12-25 searched as the squat and the kick were
// (stance_controller.h): 8,000 samples of 19 parameters around those with the arms swinging and
// the free arm raised and waving, the 84 that held all four runs on 24 perturbed copies (many 24 of
// 24, the controller alone cannot tell them apart), then the planner: "wave with the left hand
// while standing on one leg" stands and waves at seeds 1-5 and 7 of 1-7 (before: 1, 3, 4, 5),
// "stand on one leg" at seeds 1 and 3 of 1-3 (before: 1 and 2), "bend the right knee" at seeds 1
// and 11-13. With these balance parameters a raised knee or a kick fell forward (knee_raise_for
// and kick_for have their own).
StanceParams stance_for(int support);

// A knee raise on `support`: the other thigh 1.17 rad (67 deg) forward of vertical, its knee
// bent 1.8 rad, the balance point 3.8 cm behind the ankle (7 cm behind the sole's centre) and
// stiffer ankles (ka 3.1, kv 1.5 rad per m/s). With the one-leg stand's balance point and gains
// the raised thigh pulled the body forward off the sole (2026-12-24). Found by a random search
// of the controller alone (2026-12-25: 20000 samples of 16 parameters, 10 s, assist off: 30
// stood with the knee up), then under the planner (the preview with the posture layer, as a
// project runs it): of 35 candidates, this one stood 10 s with the knee up from 1.6 s in 12 of
// 12 runs (both legs, seeds 1-6); alone, 16-17 of 24 runs with every parameter changed by up
// to 5% stood (candidates more robust alone fell under the planner's arm motions).
StanceParams knee_raise_for(int support);

// A front kick on `support`: a knee raise as its chamber (the thigh 1.06 rad forward, the knee
// bent 1.65 rad), then 0.81 s after the lift one kick, the knee straightened to 0.11 rad for
// 0.59 s (the foot 0.48 m high and 0.3+ m ahead of the pelvis), and the chamber held to the end.
// Its balance parameters are its own: with the knee raise's (knee_raise_for), seed 1 of 1-6 fell
// about 2 s after the kick (and 400 samples of the kick's three parameters alone, or arm bounds of
// 1-5 rad/s, only moved the failing seed). Found 2026-12-25 as the squat was: 16,000 samples of
// 22 parameters around the knee raise's (the hip strategy kt, kvt included) with the controller
// alone, each that stood and kicked run again three times with the arms swinging at random, the
// 67 that held all four run on 24 perturbed copies (this one 21 of 24); under the planner "kick
// with the left leg" stood and kicked at seeds 1-6, and with the right leg at seeds 1-2.
StanceParams kick_for(int support);

// A hop on `support`: the one-leg stand's pose (the free foot up behind, its knee bent 0.97 rad),
// then 1 s after the lift one hop: the support knee crouches 0.39 rad in 0.11 s, snaps straight
// with the toes pushing for 0.17 s (the pelvis 4-7 cm above standing height, both feet off the
// floor), and the leg is placed in the air and lands bent 0.36 rad; then it stands on that
// foot to the end. Found 2026-12-25 by random search of the controller alone (21,000 samples
// of 32 parameters around the one-leg stand's, one hop then standing, 10 s, assist off: 3
// stood after the hop, the best in 8 of 24 runs with every parameter changed by up to 5% and
// the arms swinging), then a local search scoring 16 such runs by time up, the flight and the
// foot held up: 24 of 24 and 23 of 24 on new perturbations. Under the planner (arms bounded
// to 1 rad/s) "hop on the left leg" and "on the right leg" hop and stand at seeds 1-6. Two or
// three hops with these parameters stood in 5-7 of 24 alone; a local search for three hops 2.9 s
// apart reached 19-20 of 24 alone, but under the planner fell after the second hop (not yet).
StanceParams hop_for(int support);

// On both feet, straight legs (a held arm pose: "put your hands on your hips"): the ankles keep
// the balance so that the planner's arms do not tip the body over. Not yet: the feet set apart
// (the letter X): abducting both hips, by a fixed angle or by a feedback on the feet's distance,
// the loaded feet stuck or slid one at a time and tipped the body over (2026-12-25, the
// controller alone); the sampler's legs keep the feet at hip width.
StanceParams both_feet_for();

// A squat on both feet: the knees bent 1.56 rad (89 deg) over 3 s, the pelvis upright, and the
// trunk's pitch set by the hip strategy (kt 7.85 rad/m: the CoM ahead of the balance point
// raises the trunk, behind it leans forward), the ankles balancing; the hips' z servos hold the
// defined pose (yaw_servo false). The pelvis settles at 0.63-0.65 m (the check asks <= 0.68 m).
// Found by a random search of the controller alone (2026-12-25: 60,000 samples of 12 parameters,
// each survivor run again with the arms swinging at random, then 24 perturbed copies each: this
// one 17 of 24, the best two 21 and 20 of 24 fell under the planner at seeds 1-2); under the
// planner it squats from 2.6 s to the end at seeds 1-6.
StanceParams squat_for();

class StanceController : public LegController {
 public:
  StanceController(const model::ModelSpec& spec, StanceParams params);

  bool supported() const override { return joints_.supported; }
  const StanceParams& params() const { return params_; }
  void leg_targets(const sim::World& world, std::vector<double>& targets) const override;
  const std::vector<char>& leg_actuators() const override { return owned_; }
  // None: the balance on one sole is narrow, and the planner's corrections of the legs (0.1 of
  // its noise) tipped "bend the right knee" over within a second of the lift (2026-12-24).
  double correction_noise() const override { return 0.0; }
  // 0..1: how far the pose has ramped at world time t (0 = standing, 1 = the full pose).
  double ramp_at(double t) const;
  // 0..1: how far the balance point has moved onto the support foot at t (one-leg poses).
  double shift_at(double t) const;
  // The free knee's bend in the air at t (rad): free_knee, or kick_knee while a kick extends it.
  double free_knee_at(double t) const;
  // A hop's offsets at t (rad): of the support knee's bend from `knee` and of its ankle's pitch
  // (0, 0 outside the hops).
  struct Hop {
    double knee = 0.0, ankle = 0.0;
    bool air = false;  // the leg placed for the landing, the foot level
  };
  Hop hop_at(double t) const;

 private:
  // World time the free leg starts to lift (a pose on both feet: its ramp starts).
  double lift_start() const;

  BipedJoints joints_;
  std::vector<char> owned_;  // joints_.owned without the abdomen when the planner has it
  StanceParams params_;
};

}  // namespace grove::plan
