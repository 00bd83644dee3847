// LegController: a feedback controller that owns a biped's legs (and the abdomen) under the
// sampling planner. The planner plans every other joint; its values for the owned joints are
// offsets from the defined pose (small corrections), explored at `correction_noise()` of the
// knot noise. Targets are recomputed from the World's state at every physics step, in the
// planner's rollouts and in the real world alike (PredictiveSampler::controls), so the feedback
// runs at the physics rate and rollouts agree with the world without copying controller state:
// every implementation is a pure function of the state and the time.
//
// Implementations: GaitController (walking and turning), StanceController (poses on one or both
// feet: stand on one leg, lift a knee, kick, a held arm pose), JumpController (a jump in place)
// and KeyframeController (timed poses: kneeling).
#pragma once

#include <vector>

#include "engine/sim/world.h"

namespace grove::plan {

class LegController {
 public:
  virtual ~LegController() = default;
  // False when the model lacks the joints the controller needs (callers then plan the legs).
  virtual bool supported() const = 0;
  // Sets the entries of `targets` (one per actuator) of the owned joints to the controller's
  // targets for the state of `world` at its time, plus the caller's offset from the defined
  // pose in each; other entries are left unchanged.
  virtual void leg_targets(const sim::World& world, std::vector<double>& targets) const = 0;
  // Per actuator: non-zero = owned.
  virtual const std::vector<char>& leg_actuators() const = 0;
  // The planner's noise on the owned joints, as a fraction of its knot noise.
  virtual double correction_noise() const = 0;
};

}  // namespace grove::plan
