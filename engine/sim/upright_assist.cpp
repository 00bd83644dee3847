#include "engine/sim/upright_assist.h"

#include <cmath>
#include <sstream>
#include <vector>

#include "engine/model/body_state.h"
#include "engine/sim/world.h"

namespace grove::sim {

model::Vec3 upright_assist_torque(const float* s, const UprightAssistGains& g) {
  const auto [w, x, y, z] = model::row_quat_wxyz(s);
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
  tx -= g.kd * s[model::body_state::kAngVel];
  ty -= g.kd * s[model::body_state::kAngVel + 1];
  const double n = std::sqrt(tx * tx + ty * ty);
  if (n > g.max && n > 0) {
    tx *= g.max / n;
    ty *= g.max / n;
  }
  return {tx, ty, 0.0};
}

std::string check_assist_gains(const UprightAssistGains& g) {
  const std::pair<const char*, double> fields[] = {{"kp", g.kp}, {"kd", g.kd}, {"max", g.max}};
  for (const auto& [name, v] : fields)
    if (!std::isfinite(v) || v < 0.0) {
      std::ostringstream s;
      s << name << " = " << v << ": must be a finite number >= 0";
      return s.str();
    }
  return {};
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
