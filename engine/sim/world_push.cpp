#include "engine/sim/world_push.h"

#include <cmath>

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
