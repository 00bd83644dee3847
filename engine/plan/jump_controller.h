// JumpController: jumps on both feet for a biped's legs, written as PD targets for Grove's
// position servos. Used for "jump in place" (one jump, then standing), the letter X (one jump
// that lands with the feet apart, `land_splay`) and rope skips (rope_skips(): six small jumps);
// forward jumps are not done yet (a forward lean at take-off pitched over, the controller
// alone), so plan_hints.cpp keeps those with the sampler.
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
//   push      for `push` seconds the thighs are driven vertical in the world, the knees straight
//             and the toes pointed: the servos saturate, which is the take-off (holding the
//             pelvis through the hips instead pivoted the body forward over the ankles);
//   flight    while both feet are off the floor (a state test, not the clock: flights differ)
//             the knees bend a little with the feet under the hips, the feet held level to
//             land flat;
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

// The defaults are the jump in place: one jump, then standing. From a random search of the
// controller alone (2026-12-25, 120 samples of 11 parameters, two jumps 2 s apart, 10 s, arms at
// the defined pose): 5 stood 10 s; this one has the balance point 0.1 m behind the soles' centre
// (at the centre the take-off pitched the body forward and it fell on landing). Under MPC two
// jumps fell on seed 1 at 5.8 s, one jump stood on seeds 1-4 (rise 0.09-0.10 m, drift 0.25-0.31 m).
struct JumpParams {
  double start = 0.5;         // s: world time the first crouch begins
  double period = 2.0;        // s per jump (crouch, push, flight, landing)
  int jumps = 1;              // number of jumps (0 = until the episode ends), then standing
  double crouch = 0.5;        // s: the descent
  double push = 0.2;          // s: the extension
  double crouch_knee = 0.572; // rad: knee bend at the bottom of the crouch
  double crouch_lean = 0.131; // rad: the pelvis's forward lean at the bottom (over the feet)
  double push_knee = -0.3;    // rad: knee target during the push (past straight: the servo saturates)
  double push_ankle = 0.34;   // rad: toe push (plantarflexion) added to the ankles, ramped over the push's first half
  double ahead = -0.1;        // m: the crouch's balance point ahead of the soles' centre (here behind it)
  double drift_gain = 0.196;  // m per m: the crouch's balance point moves toward the start by this much
                              // per metre the feet have drifted from it (a jump in place)
  double air_knee = 0.168;    // rad: knee bend in flight
  double air_cv = -0.127;     // rad per m/s: the thighs' forward angle in flight per m/s of forward CoM velocity
  double land_knee = 0.671;   // rad: knee bend at touch-down, straightened over the period's rest
  double air_height = 0.03;   // m: a foot this far above its standing height is off the floor
  double foot_ahead = 0.035;  // m: the sole's centre ahead of the ankle (humanoid15)
  double ka = 2.11;           // rad/m: ankle feedback on the CoM offset (crouch and landing)
  double kv = 0.349;          // rad per m/s: ... on the CoM velocity
  double ka_lateral = 3.0, kv_lateral = 2.0;
  double ankle_limit = 0.15;  // rad: bound of the balance offset
  double torso_gain = 1.0;    // the hips' pelvis-orientation error is multiplied by this
  // rad: each hip abducts by this much in the last jump's flight and keeps it, so that the feet
  // land apart and stand there (the letter X: a jump to a wide stance; sliding the loaded feet
  // apart on the floor stuck or tipped the body over, plan/stance_controller.h).
  double land_splay = 0.0;
};

// Rope skips: six small jumps (0.05-0.09 m) 0.874 s apart, then standing (the search in the .cpp).
JumpParams rope_skips();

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
  bool feet_off(const float* body_states) const;

  BipedJoints joints_;
  JumpParams params_;
  double foot_rest_z_[2] = {0.0, 0.0};  // the feet's standing height (defined pose)
  double rest_centre_[2] = {0.0, 0.0};  // the soles' centre at the defined pose (x, y)
};

}  // namespace grove::plan
