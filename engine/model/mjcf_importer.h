// MJCF (MuJoCo XML) -> ModelSpec.
//
// Supported (MuJoCo semantics): compiler (angle, eulerseq, meshdir/assetdir,
// inertiafromgeom, autolimits), option (timestep, gravity), nested default classes,
// childclass and class=, include, worldbody/body (pos, quat, euler, axisangle,
// xyaxes, zaxis), geom (sphere, capsule, cylinder, box, plane, mesh; size or fromto;
// density or mass; friction; contype/conaffinity; rgba or material rgba; solref),
// joint / freejoint (hinge, slide, ball, free; axis, range, limited incl. "auto",
// armature, damping, stiffness, ref), inertial (pos, orientation, mass, diaginertia,
// fullinertia), site, camera (pos, orientation, fovy, mode), asset mesh (file, scale,
// inline vertex/face), actuator motor and position.
//
// Body inertia: from <inertial> or, when absent (inertiafromgeom="auto", the default)
// or always (inertiafromgeom="true"), from the body's geoms: mass = density * volume
// (or the geom's mass), the solid shape's inertia, combined with the parallel axis theorem.
//
// Actuators -> ActuatorSpec:
//   motor:    gear, ctrl range (ctrllimited false/absent-range: +-1e6), force_limit from
//             forcerange (else 0 = gear*max|ctrl|). MJCF motors have no gains; so that a
//             PD servo is usable anyway the DEFAULT GAINS ARE kp = gear [N m/rad per unit
//             gear], kd = 0.1 * gear (a 1 rad error saturates a motor with ctrlrange +-1).
//   position: kp (MuJoCo default 1), kd = kv (default 0), gear 1, ctrl range = target
//             range; force_limit from forcerange, else kp * (ctrl_hi - ctrl_lo) when the
//             control is limited, else kp * pi.
//
// Everything else that changes physics (tendon, equality, contact pair/exclude,
// other actuator kinds, condim != 3, solimp, frictionloss, ...) gives one warning per
// element kind/attribute with its first location; with LoadOptions::strict it is an
// error. Harmless content (visual, sensors, lights, textures, keyframes) is ignored.
#pragma once

#include <string>

#include "engine/model/model_loader.h"

namespace tinyxml2 { class XMLDocument; }

namespace grove::model {

// `file` names the document in messages; relative paths resolve against its directory.
// The result is validated (validate.h).
ModelSpec import_mjcf(const tinyxml2::XMLDocument& doc, const std::string& file, const LoadOptions& options);

}  // namespace grove::model
