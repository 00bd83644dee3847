#include "engine/sim/world_push.h"

#include <cmath>

#include "engine/model/spatial.h"

namespace grove::sim {

namespace {
// The snapshot layout of world_state.cpp: magic, body count, actuator count, then per body
// com position 3, quaternion 4, linear velocity 3, angular velocity 3.
constexpr int kHeader = 3, kPerBody = 13, kLin = 7, kAng = 10;  // lint: not a body state (ODE's raw per-body state)
}  // namespace

void push_world(World& world, const model::Vec3& dv, const model::Vec3& dw) {
  for (double x : {dv[0], dv[1], dv[2], dw[0], dw[1], dw[2]})
    if (!std::isfinite(x)) return;
  if (world.status() != Status::Ok || world.body_count() == 0) return;
  Snapshot s = world.snapshot();
  const int nb = world.body_count();
  if ((int)s.data.size() < kHeader + nb * kPerBody || (int)s.data[1] != nb) return;
  double* root = s.data.data() + kHeader;
  for (int b = 0; b < nb; ++b) {
    double* x = s.data.data() + kHeader + b * kPerBody;
    const double r[3] = {x[0] - root[0], x[1] - root[1], x[2] - root[2]};
    x[kLin + 0] += dv[0] + dw[1] * r[2] - dw[2] * r[1];
    x[kLin + 1] += dv[1] + dw[2] * r[0] - dw[0] * r[2];
    x[kLin + 2] += dv[2] + dw[0] * r[1] - dw[1] * r[0];
    for (int k = 0; k < 3; ++k) x[kAng + k] += dw[k];
  }
  world.restore(s);
}

}  // namespace grove::sim

namespace grove::sim {

void set_velocities_toward(World& world, const Snapshot& next, double dt) {
  if (!(dt > 0) || world.status() != Status::Ok || world.body_count() == 0) return;
  Snapshot s = world.snapshot();
  const int nb = world.body_count();
  if ((int)s.data.size() < kHeader + nb * kPerBody || (int)s.data[1] != nb || next.data.size() != s.data.size()) return;
  for (int b = 0; b < nb; ++b) {
    double* x = s.data.data() + kHeader + b * kPerBody;
    const double* y = next.data.data() + kHeader + b * kPerBody;
    for (int k = 0; k < 3; ++k) x[kLin + k] = (y[k] - x[k]) / dt;
    // Angular velocity: the axis-angle of q1 q0^-1 (w x y z) over dt.
    const model::Quat q0{x[3], x[4], x[5], x[6]}, q1{y[3], y[4], y[5], y[6]};
    model::Quat d = model::qmul(model::qnormalized(q1), model::qconj(model::qnormalized(q0)));
    if (d[0] < 0) d = {-d[0], -d[1], -d[2], -d[3]};
    const double sn = std::sqrt(d[1] * d[1] + d[2] * d[2] + d[3] * d[3]);
    const double ang = 2.0 * std::atan2(sn, d[0]);
    for (int k = 0; k < 3; ++k) x[kAng + k] = sn > 1e-12 ? d[1 + k] / sn * ang / dt : 0.0;
  }
  world.restore(s);
}

}  // namespace grove::sim
