// A push (seed 002 Table 7's random pushes): a rigid velocity change of the whole articulation.
// Kept out of World's interface: it goes through snapshot()/restore(), whose layout only sim/
// knows, so the World header (included everywhere) stays as it is.
#pragma once

#include "engine/model/model_spec.h"
#include "engine/sim/world.h"

namespace grove::sim {

// Adds dv + dw x (p_i - p_root) to every body's linear velocity and dw to its angular velocity
// (world frame; p = the bodies' centres of mass). Non-finite input or a diverged World: no-op.
void push_world(World& world, const model::Vec3& dv, const model::Vec3& dw);

}  // namespace grove::sim
