// Upright assist: a virtual torque on one body (the root) toward upright, the
// "assist" of seed 000 that keeps a humanoid from falling while it learns or plans.
// It is applied as an explicit external torque before every physics step:
//   tau = kp * tilt_angle * tilt_axis - kd * (w_x, w_y, 0), |tau| clamped to max
// (tilt only: yaw is free) — the same rule and defaults as env::CharacterEnv's
// assist, so a preview and a training run see the same help. Explicit torques are
// only stable for small gains at coarse timesteps: on humanoid15 at 120 Hz,
// kp 2000 / kd 100 diverges within 0.4 s. Its magnitude is reported so results
// stay honest.
#pragma once

#include "engine/sim/upright_assist.h"
#include "engine/sim/world.h"

namespace grove::plan {

struct UprightAssistConfig {
  bool enabled = false;
  sim::UprightAssistGains gains;  // whole: defaults and check in sim/upright_assist.h
  int body = 0;        // the body pushed upright (0 = the root)

  template <class V> void visit(V& v) {
    v.field("enabled", enabled, "virtual torque on the root toward upright (reported)");
    v.field("kp", gains.kp, "assist stiffness, N m / rad");
    v.field("kd", gains.kd, "assist damping, N m s / rad");
    v.field("max", gains.max, "bound on the assist torque, N m");
    v.field("body", body, "index of the body pushed upright (0 = root)");
  }
};

// Sets the assist torque on world for the next step; returns its magnitude (N m).
// Does nothing (returns 0) when disabled or the body index is out of range.
double apply_upright_assist(sim::World& world, const UprightAssistConfig& c);

}  // namespace grove::plan
