// The upright assist: a virtual torque on one body (the root) toward upright — the
// "other components that keep the humanoid upright" of seed 000 B.1 — shared by the
// environments and the planner so both push the same way:
//   tau = kp * tilt * tilt_axis - kd * (w_x, w_y, 0),  |tau| <= max
// tilt is the angle between the body's z axis and world z (yaw stays free). Explicit
// torques are stable only for modest gains at coarse timesteps (humanoid15 at 120 Hz:
// kp 300-600 with kd = kp / 10-20 is stable; kp 2000 / kd 100 diverges).
#pragma once

#include <string>

#include "engine/model/body_state.h"
#include "engine/model/model_spec.h"

namespace grove::sim {

class World;

struct UprightAssistGains {
  double kp = 300.0;  // N m / rad
  double kd = 30.0;   // N m s / rad
  double max = 150.0; // N m, bound on |tau|
};

// The owner's check of the gains: the first invalid one as "kp = -1: must be a finite number
// >= 0", empty when valid. Callers prefix their section ("assist.", "preview.assist.").
std::string check_assist_gains(const UprightAssistGains& gains);

// The torque (world frame) for one body state [kBodyStateWidth] (pos, quat xyzw, linvel, angvel).
model::Vec3 upright_assist_torque(const float* body_state, const UprightAssistGains& gains);
// Sets that torque on `body` of the world for the next step(s); returns its magnitude.
double apply_upright_assist(World& world, int body, const UprightAssistGains& gains);

}  // namespace grove::sim
