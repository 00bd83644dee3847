// JumpController: jumps on both feet for a biped's legs, written as PD targets for Grove's
// position servos. Used for "jump in place" (one jump, then standing); the forward jump and
// rope skips of jump_for still fall (plan_hints.cpp keeps them with the sampler).
//
// The sampling planner never left the floor (gallery of 2026-12-24: "jump in place" stood
// still, "jump forward" and "jump rope" fell): a jump is a crouch, a fast extension of hips,
// knees and ankles together, a flight with the legs ready, and a landing that absorbs the fall,
// in that order, and no small perturbation of standing scores better than standing on the way.
// This controller supplies the sequence on a clock, one jump per `period`:
//
//   crouch    the knees bend to `crouch_knee` over `crouch` seconds while the support hips hold
//             the pelvis at a lean and the ankles keep the centre of mass over the soles (the
//             stance controller's ankle strategy, plan/stance_controller.h);
//   push      for `push` seconds the knees and hips drive straight and, in its second half, the
//             ankles point the toes: the servos saturate, which is the take-off;
//   flight    while both feet are off the floor (a state test, not the clock: flights differ)
//             the knees bend a little, the thighs reach forward for a jump forward, the feet
//             are held level to land flat;
//   landing   once a foot is down, the knees take `land_knee` and straighten over the rest of
//             the period, the ankles balancing again.
//
// Like the gait it is a pure function of the World's state and time, so rollouts from any
// snapshot agree with the real world. Joints are found by humanoid15's names (plan/biped_joints.h).
#pragma once

#include <vector>

#include "engine/model/model_spec.h"
#include "engine/plan/biped_joints.h"
#include "engine/plan/leg_controller.h"
#include "engine/sim/world.h"

namespace grove::plan {

struct JumpParams {
  double start = 0.5;         // s: world time the first crouch begins
  double period = 1.6;        // s per jump (crouch, push, flight, landing)
  int jumps = 0;              // number of jumps (0 = until the episode ends)
  double crouch = 0.5;        // s: the descent
  double push = 0.2;          // s: the extension
  double crouch_knee = 0.9;   // rad: knee bend at the bottom of the crouch
  double crouch_lean = 0.35;  // rad: the pelvis's forward lean at the bottom (over the feet)
  double push_knee = -0.3;    // rad: knee target during the push (past straight: the servo saturates)
  double push_ankle = 0.6;    // rad: ankle plantarflexion target in the push's second half
  bool push_absolute = true;  // the push drives the joints to the straight leg (false: the hips hold the pelvis)
  bool push_balance = true;   // the ankles keep balancing in the push (the toe push adds to it)
  double push_lean = 0.0;     // rad: the pelvis's lean at take-off (forward for a jump forward)
  double ahead = 0.0;         // m: the balance point ahead of the soles' centre in the crouch
  double drift_gain = 0.0;    // m per m: the crouch's balance point moves toward the start by this much
                              // per metre the feet have drifted from it (a jump in place)
  double air_knee = 0.3;      // rad: knee bend in flight
  double air_thigh = 0.0;     // rad: the thighs' forward angle from vertical in flight ...
  double air_cv = 0.0;        // rad per m/s: ... plus this times the CoM's forward velocity (the
                              // feet land ahead of a body that travels: SIMBICON's foot placement)
  double air_cv_lateral = 0.0;
  double land_knee = 0.5;     // rad: knee bend at touch-down, straightened over the period's rest
  double air_height = 0.03;   // m: a foot this far above its standing height is off the floor
  double foot_ahead = 0.035;  // m: the sole's centre ahead of the ankle (humanoid15)
  double ka = 3.0;            // rad/m: ankle feedback on the CoM offset (as the stance)
  double kv = 0.6;            // rad per m/s: ... on the CoM velocity
  double ka_lateral = 3.0, kv_lateral = 2.0;
  double ankle_limit = 0.15;  // rad: bound of the balance offset
  double torso_gain = 1.0;    // the hips' pelvis-orientation error is multiplied by this
};

// The three jumps of the offline vocabulary.
enum class JumpKind { InPlace, Forward, Rope };
JumpParams jump_for(JumpKind kind);

class JumpController : public LegController {
 public:
  JumpController(const model::ModelSpec& spec, JumpParams params);

  bool supported() const override { return joints_.supported; }
  const JumpParams& params() const { return params_; }
  void leg_targets(const sim::World& world, std::vector<double>& targets) const override;
  const std::vector<char>& leg_actuators() const override { return joints_.owned; }
  // None: a correction of a leg at take-off turns the jump into a tumble.
  double correction_noise() const override { return 0.0; }

  enum class Phase { Stand, Crouch, Push, Flight, Landing };
  // The phase at world time t with the feet on (false) or off (true) the floor.
  Phase phase_at(double t, bool airborne) const;
  // Both feet at least air_height above their standing height in `world`.
  bool airborne(const sim::World& world) const;

 private:
  BipedJoints joints_;
  JumpParams params_;
  double foot_rest_z_[2] = {0.0, 0.0};  // the feet's standing height (defined pose)
  double rest_centre_[2] = {0.0, 0.0};  // the soles' centre at the defined pose (x, y)
};

}  // namespace grove::plan
