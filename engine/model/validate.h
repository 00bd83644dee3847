// Validation of a ModelSpec, run at the end of every importer, before ODE sees anything.
//
// Checks (each failure is a ModelError naming file, line and element): finite numbers
// everywhere; bodies that move (a joint on them or an ancestor) have mass > 0 and a
// positive definite inertia; axes non-zero (normalised in place); quaternions non-zero
// (normalised in place); names unique per kind; parents-first tree, no cycles; geom
// sizes positive (plane half-sizes may be 0); actuators on hinge/slide
// joints; joint ranges lo <= hi; free joints only on root bodies.
// Plausibility bounds (each message names the allowed range): no subnormal number anywhere;
// |positions|, sizes, centres of mass and mesh vertices <= 1e4 m; moving-body masses in
// [1e-6, 1e6] kg with a heaviest/lightest ratio <= 1e7; principal moments in [1e-15, 1e6];
// damping, stiffness and armature 0 or of normal size (validate.cpp lists the ranges);
// timestep in [1e-5, 0.1] s; |gravity| <= 1e3; gains, gears and control ranges bounded.
#pragma once

#include "engine/model/model_loader.h"
#include "engine/model/model_spec.h"

namespace grove::model {

void validate(ModelSpec* spec, const LoadOptions& options = {});

// Adds a warning (or throws it as an error in strict mode).
void warn(ModelSpec* spec, const SourceLocation& where, const std::string& message, const LoadOptions& options);

}  // namespace grove::model
