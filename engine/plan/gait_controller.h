// GaitController: a walking pattern for a biped's legs, in the manner of SIMBICON (Yin, Loken
// and van de Panne, SIGGRAPH 2007), written as PD targets for Grove's position servos.
//
// The sampling planner finds balance and arm motions, but no gait: a step needs the weight moved
// over one foot, the other lifted, swung and put down where it catches the body, in that order,
// and no small perturbation of a standing plan finds that sequence. This controller supplies it:
//
//   - a clock alternates the stance foot every `period` seconds (pure function of time: rollouts
//     from any snapshot agree with the real world without carrying controller state);
//   - the swing hip aims the swing thigh at a world-frame angle with SIMBICON's balance feedback,
//     theta = theta0 + cd * d + cv * v, where d is the centre of mass ahead of (or beside) the stance
//     ankle and v its velocity, in the pelvis's heading frame, so each step lands where it catches
//     the fall the last one started (forward, backward and sideways alike); with a target velocity
//     the feedback acts on the velocity error (v - v*), as in Coros, Beaudoin and van de Panne's
//     generalised biped walking control (2010): too slow, the foot lands shorter and the body
//     tips further forward;
//   - the swing knee bends then straightens over the swing; both feet are held level in the world;
//   - the stance hip holds the pelvis at a world-frame lean and heading (the torso control of
//     SIMBICON through the stance hip, here as a target relative to the measured stance thigh),
//     and takes the swing hip's torque as well, so the swing leg does not pitch the pelvis;
//   - the abdomen holds the trunk upright in the world.
//
// Targets are recomputed from the World's state at every physics step (apply_targets), so the
// feedback runs at the physics rate. Joints are found by humanoid15's names
// ({left,right}_{hip_x,hip_y,hip_z,knee,ankle_x,ankle_y}); models without them are not
// supported (supported() is false) and callers fall back to planning the legs.
#pragma once

#include <string>
#include <vector>

#include "engine/model/model_spec.h"
#include "engine/plan/biped_joints.h"
#include "engine/plan/leg_controller.h"
#include "engine/sim/world.h"

namespace grove::plan {

struct GaitParams {
  // Defaults: a forward walk of humanoid15 at ~0.9 m/s, found by a random search over these
  // parameters (2026-12-24, 20 s walks of the gait alone, assist off): 16 of 16 walks with every
  // parameter changed by up to 5% stayed up (README, "Gaits"). The tests hold the walk to
  // >= 0.5 m/s for 20 s and show that it falls without its balance feedback.
  double period = 0.239;         // s per step (one stance phase)
  double swing_hip = 0.382;      // rad: theta0, the swing thigh's forward angle in the world
  double swing_knee = 0.931;     // rad: peak knee bend over the swing
  double stance_knee = 0.202;    // rad
  double lean = 0.194;           // rad: the pelvis's forward lean held by the stance hip
  double torso_gain = 0.817;     // the stance hip's pelvis-orientation error is multiplied by this
  bool swing_compensation = false;  // the stance hip also takes the swing hip's torque (SIMBICON)
  double cd = 0.448;             // sagittal balance feedback on the CoM position (rad/m)
  double cv = 0.066;             // ... on the CoM velocity error (rad per m/s)
  double speed = 0.0;            // m/s: the forward velocity the feedback steers to (Coros et al. 2010)
  double lateral_speed = 0.0;    // m/s, + = to the left
  double cd_lateral = 0.409;     // coronal
  double cv_lateral = 0.450;
  double step_width = 0.039;     // rad: the swing thigh's outward angle (feet apart)
  // rad: a further outward angle of the swing thigh, sin(pi s / circumduction_end) over the swing
  // (s = 0..1; capped at s = circumduction_end): the swing foot goes around the stance foot and
  // comes in toward step_width (a catwalk with step_width < 0; 0 = a straight swing).
  double circumduction = 0.0;
  double circumduction_end = 1.0;
  double lateral_lean = 0.0;     // rad: theta0 of the coronal swing (walking sideways, + = left)
  double heading = 0.0;          // rad: the pelvis heading the stance hip turns toward
  double heading_rate = 0.0;     // rad/s: the heading turns at this rate from `start` ...
  double turn = 0.0;             // rad: ... until it has turned by this much (0 = without end)
  double start = 0.0;            // s: world time of the first step (left stance first)
  // The planner's corrections of the gait's joints, as a share of its noise (correction_noise()).
  double correction_noise = 0.25;
};

// The fastest backward walk gait_for gives (m/s): faster asks walk at this speed.
constexpr double kGaitMaxBackwardSpeed = 0.5;

// The gait for a pelvis velocity in its heading frame (m/s, x forward, y left), a heading change
// (rad, + = left, reached at a bounded rate) and, if narrow, the feet brought toward the centre
// line (forward: the catwalk, short quick steps whose swing foot goes around the stance foot; the
// feet land ~0.10 m apart, humanoid15's shins and soles side by side).
// Forward: the default walk (~0.9 m/s whatever the speed asked); backward (forward < 0): a
// backward walk steering to the speed asked, at most kGaitMaxBackwardSpeed; sideways (forward 0,
// lateral != 0): side steps at ~0.55 m/s whatever the speed asked, without planner corrections
// (the turn and the narrow width are not applied to them).
GaitParams gait_for(double forward, double lateral, double turn, bool narrow);

class GaitController : public LegController {
 public:
  GaitController(const model::ModelSpec& spec, GaitParams params);

  bool supported() const override { return joints_.supported; }
  const GaitParams& params() const { return params_; }
  void set_params(const GaitParams& p) { params_ = p; }

  // Sets the entries of `targets` (one per actuator, PD joint targets) of the joints the gait
  // owns (legs, abdomen x/y) to the gait's targets for the state of `world` at its time, plus
  // the caller's offset from the defined pose in each (a planner's correction: the defined pose
  // = no correction); other entries are left unchanged.
  void leg_targets(const sim::World& world, std::vector<double>& targets) const override;
  // The actuators the gait owns (non-zero) and the others: callers plan the others.
  const std::vector<char>& leg_actuators() const override { return joints_.owned; }
  // Small: the gait itself balances; the corrections let the planner trade a step for the
  // skill's reward (0.25 walked and turned in the gallery's walks, 2026-12-24; the side steps
  // fell with them and have none).
  double correction_noise() const override { return params_.correction_noise; }
  // 0 = left foot in stance, 1 = right, at world time t.
  int stance_at(double t) const;
  // The heading (rad) the stance hip turns the pelvis to at world time t.
  double heading_at(double t) const;

 private:
  BipedJoints joints_;
  GaitParams params_;
};

}  // namespace grove::plan
