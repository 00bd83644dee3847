#include "engine/plan/upright_assist.h"

#include <cmath>
#include <vector>

namespace grove::plan {

double apply_upright_assist(sim::World& world, const UprightAssistConfig& c) {
  if (!c.enabled || c.body < 0 || c.body >= world.body_count()) return 0.0;
  thread_local std::vector<float> s;
  s.resize(static_cast<size_t>(world.body_count()) * sim::kBodyStateWidth);
  world.body_states(s.data());
  const float* b = s.data() + static_cast<size_t>(c.body) * sim::kBodyStateWidth;
  const double x = b[3], y = b[4], z = b[5], w = b[6];
  // The body's z axis in the world frame, and the rotation that tilts it back up.
  const double zx = 2 * (x * z + w * y), zy = 2 * (y * z - w * x), zz = 1 - 2 * (x * x + y * y);
  const double n = std::sqrt(zx * zx + zy * zy);
  const double angle = std::atan2(n, zz);
  const double ax = n > 1e-9 ? zy / n : 0.0, ay = n > 1e-9 ? -zx / n : 0.0;
  model::Vec3 tau{c.kp * angle * ax - c.kd * b[10], c.kp * angle * ay - c.kd * b[11], 0.0};
  double mag = std::sqrt(tau[0] * tau[0] + tau[1] * tau[1]);
  if (mag > c.max && mag > 0.0) {
    tau[0] *= c.max / mag;
    tau[1] *= c.max / mag;
    mag = c.max;
  }
  world.set_body_torque(c.body, tau);
  return mag;
}

}  // namespace grove::plan
