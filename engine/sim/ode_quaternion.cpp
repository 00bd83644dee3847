// Canonical quaternions: ODE's normalisation replicated, and the fixed-point search.
#include "engine/sim/ode_quaternion.h"

#include <cmath>
#include <initializer_list>

namespace grove::sim {

namespace {

bool stored_exactly(dBodyID b, const double q[4]) {
  const dReal* r = dBodyGetQuaternion(b);
  return r[0] == q[0] && r[1] == q[1] && r[2] == q[2] && r[3] == q[3];
}

void store(dBodyID b, const double q[4]) {
  dQuaternion qq{q[0], q[1], q[2], q[3]};
  dBodySetQuaternion(b, qq);
}

// The 80 neighbours of x that differ by one ulp in at least one component, in a fixed order.
template <typename F>
bool search_neighbours(const double x[4], double c[4], F accept) {
  for (int m = 1; m < 81; ++m) {
    int code = m;
    for (int k = 0; k < 4; ++k, code /= 3) {
      const int d = code % 3 - 1;
      c[k] = d == 0 ? x[k] : std::nextafter(x[k], d > 0 ? 2.0 : -2.0);
    }
    if (accept(c)) return true;
  }
  return false;
}

}  // namespace

// Compiled with -ffp-contract=off (CMakeLists.txt): no fused multiply-adds, so the sum
// rounds exactly as ODE's does.
bool ode_normalization_keeps(const double q[4]) {
  double l = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  if (!(l > 0) || !std::isfinite(l)) return false;
  l = 1.0 / std::sqrt(l);
  return q[0] * l == q[0] && q[1] * l == q[1] && q[2] * l == q[2] && q[3] * l == q[3];
}

bool canonicalize_quaternion(dBodyID b) {
  const dReal* r = dBodyGetQuaternion(b);
  const double x[4] = {r[0], r[1], r[2], r[3]};
  // ~85% of ODE's step outputs already are fixed points; its step set the rotation matrix from
  // this very quaternion, so there is nothing to store.
  if (ode_normalization_keeps(x)) return true;
  double c[4];
  if (search_neighbours(x, c, ode_normalization_keeps)) {
    store(b, c);
    if (stored_exactly(b, c)) return true;
  }
  store(b, x);
  return false;
}

void set_body_quaternion_exact(dBodyID b, const double q[4]) {
  if (ode_normalization_keeps(q)) {
    store(b, q);
    if (stored_exactly(b, q)) return;
  }
  // Not canonical (e.g. a snapshot of a state whose canonicalisation failed): search the inputs
  // next to q (a common scale, +-1 ulp per component, then wider scales) for one that ODE
  // stores as exactly q; if none is found the plain (normalised) write stands and the
  // continuation differs in the last bit (the snapshot tests would show it).
  double in[4] = {q[0], q[1], q[2], q[3]};
  auto attempt = [&](const double* v) {
    store(b, v);
    return stored_exactly(b, q);
  };
  if (attempt(in)) return;
  for (int s = -6; s <= 6; ++s) {
    const double f = 1.0 + s * std::ldexp(1.0, -53);
    for (int k = 0; k < 4; ++k) in[k] = q[k] * f;
    if (attempt(in)) return;
  }
  if (search_neighbours(q, in, attempt)) return;
  // Coarser scales: ODE's own step normalises a quaternion whose norm is off by ~1e-6.
  for (int s = 1; s <= 256; ++s)
    for (int sign : {1, -1}) {
      const double f = 1.0 + sign * s * std::ldexp(1.0, -36);
      for (int k = 0; k < 4; ++k) in[k] = q[k] * f;
      if (attempt(in)) return;
    }
  attempt(q);
}

}  // namespace grove::sim
