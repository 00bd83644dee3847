#include "engine/sim/upright_assist.h"

#include <cmath>
#include <vector>

#include "engine/sim/world.h"

namespace grove::sim {

model::Vec3 upright_assist_torque(const float* s, const UprightAssistGains& g) {
  const double x = s[3], y = s[4], z = s[5], w = s[6];
  // The body's z axis in the world: third column of R(q).
  const double ux = 2 * (x * z + w * y), uy = 2 * (y * z - w * x), uz = 1 - 2 * (x * x + y * y);
  // Tilt axis = z_body x z_world, |axis| = sin(tilt).
  const double ax = uy, ay = -ux;
  const double sn = std::sqrt(ax * ax + ay * ay);
  const double tilt = std::atan2(sn, uz);
  double tx = 0, ty = 0;
  if (sn > 1e-9) {
    tx = g.kp * tilt * ax / sn;
    ty = g.kp * tilt * ay / sn;
  }
  // Damp roll/pitch rates only (yaw is the character's business).
  tx -= g.kd * s[10];
  ty -= g.kd * s[11];
  const double n = std::sqrt(tx * tx + ty * ty);
  if (n > g.max && n > 0) {
    tx *= g.max / n;
    ty *= g.max / n;
  }
  return {tx, ty, 0.0};
}

double apply_upright_assist(World& world, int body, const UprightAssistGains& g) {
  if (body < 0 || body >= world.body_count()) return 0.0;
  thread_local std::vector<float> s;
  s.resize(static_cast<size_t>(world.body_count()) * kBodyStateWidth);
  world.body_states(s.data());
  const model::Vec3 tau = upright_assist_torque(s.data() + static_cast<size_t>(body) * kBodyStateWidth, g);
  world.set_body_torque(body, tau);
  return std::sqrt(tau[0] * tau[0] + tau[1] * tau[1]);
}

}  // namespace grove::sim
