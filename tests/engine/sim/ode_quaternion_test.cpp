// The replica of ODE's quaternion normalisation against ODE itself, and canonicalisation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/sim/ode_quaternion.h"
#include "engine/sim/ode_runtime.h"

namespace grove::sim {
namespace {

struct OdeBody {
  OdeThreadScope scope;
  dWorldID world = dWorldCreate();
  dBodyID body = dBodyCreate(world);
  ~OdeBody() { dWorldDestroy(world); }
  bool stores_unchanged(const double q[4]) {
    dQuaternion qq{q[0], q[1], q[2], q[3]};
    dBodySetQuaternion(body, qq);
    const dReal* r = dBodyGetQuaternion(body);
    return r[0] == q[0] && r[1] == q[1] && r[2] == q[2] && r[3] == q[3];
  }
};

// Unit quaternions and ODE-like step outputs (norm off by up to ~1e-6, then renormalised):
// the replica's verdict must equal what ODE does, both ways, every time.
TEST(OdeQuaternion, ReplicaAgreesWithOdeOnAMillionQuaternions) {
  OdeBody ode;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> off(-1e-6, 1e-6);
  int kept = 0;
  for (int i = 0; i < 1000000; ++i) {
    double q[4] = {n(rng), n(rng), n(rng), n(rng)};
    const double l = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    const double s = (i % 2 ? 1.0 + off(rng) : 1.0) / l;
    for (double& x : q) x *= s;
    const bool replica = ode_normalization_keeps(q);
    ASSERT_EQ(replica, ode.stores_unchanged(q))
        << "quaternion " << i << ": " << q[0] << " " << q[1] << " " << q[2] << " " << q[3];
    kept += replica;
  }
  // Both verdicts occur: the comparison above tested something.
  EXPECT_GT(kept, 100000);
  EXPECT_LT(kept, 900000);
}

TEST(OdeQuaternion, CanonicalQuaternionsAreStoredExactly) {
  OdeBody ode;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  int canonical = 0;
  for (int i = 0; i < 20000; ++i) {
    dQuaternion qq{n(rng), n(rng), n(rng), n(rng)};
    dBodySetQuaternion(ode.body, qq);
    if (!canonicalize_quaternion(ode.body)) continue;
    ++canonical;
    const dReal* r = dBodyGetQuaternion(ode.body);
    const double q[4] = {r[0], r[1], r[2], r[3]};
    EXPECT_TRUE(ode_normalization_keeps(q));
    set_body_quaternion_exact(ode.body, q);
    const dReal* back = dBodyGetQuaternion(ode.body);
    ASSERT_TRUE(back[0] == q[0] && back[1] == q[1] && back[2] == q[2] && back[3] == q[3]);
  }
  EXPECT_GT(canonical, 19000);  // a fixed point within one ulp exists for ~98%
}

TEST(OdeQuaternion, NonFiniteAndZeroAreNeverFixedPoints) {
  const double zero[4] = {0, 0, 0, 0};
  const double nan[4] = {std::nan(""), 0, 0, 1};
  const double inf[4] = {INFINITY, 0, 0, 0};
  EXPECT_FALSE(ode_normalization_keeps(zero));
  EXPECT_FALSE(ode_normalization_keeps(nan));
  EXPECT_FALSE(ode_normalization_keeps(inf));
}

}  // namespace
}  // namespace grove::sim
