// Velocities of the whole articulation set from outside: a push (seed 002 Table 7's random
// pushes, a rigid velocity change) and a moving start state from two poses. Kept out of World's interface: it goes through snapshot()/restore(), whose layout only sim/
// knows, so the World header (included everywhere) stays as it is.
#pragma once

#include "engine/model/model_spec.h"
#include "engine/sim/world.h"

namespace grove::sim {

// Adds dv + dw x (p_i - p_root) to every body's linear velocity and dw to its angular velocity
// (world frame; p = the bodies' centres of mass). Non-finite input or a diverged World: no-op.
void push_world(World& world, const model::Vec3& dv, const model::Vec3& dw);

// Every body's velocity set to carry it from its pose now to its pose in `next` (a snapshot of
// this World, e.g. after set_dof_positions to the next frame of a motion) in dt seconds: a
// kinematic pose pair becomes a moving state, joint velocities included, which World's joint
// setters cannot give. A snapshot of another model or dt <= 0: no-op.
void set_velocities_toward(World& world, const Snapshot& next, double dt);

}  // namespace grove::sim
