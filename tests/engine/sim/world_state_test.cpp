// Snapshots, determinism, divergence.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "engine/sim/world.h"
#include "tests/engine/sim/sim_test_util.h"
#include "tests/engine/sim/spec_builders.h"
#include "engine/model/body_state.h"

namespace grove::sim {
namespace {

using testing::OdeMessagesFail;

std::vector<double> random_targets(const model::ModelSpec& s, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> c(s.actuators.size());
  for (size_t a = 0; a < c.size(); ++a) {
    const auto& j = s.joints[s.actuators[a].joint];
    c[a] = j.range_lo + (j.range_hi - j.range_lo) * u(rng);
  }
  return c;
}

bool same(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(WorldState, SnapshotRestoreContinuesBitIdentically) {
  OdeMessagesFail guard;
  auto spec = testing::load("humanoid15.xml");
  World a(spec), b(spec);
  std::mt19937 rng(7);
  std::vector<std::vector<double>> controls;
  for (int i = 0; i < 200; ++i) controls.push_back(random_targets(*spec, rng));
  // a: runs 300 steps straight. b: runs 100, snapshots, wanders off, restores, continues.
  for (int i = 0; i < 100; ++i) {
    a.set_controls(controls[i % 200], ControlMode::Position);
    a.step();
    b.set_controls(controls[i % 200], ControlMode::Position);
    b.step();
  }
  Snapshot snap = b.snapshot();
  for (int i = 0; i < 77; ++i) {
    b.set_controls(controls[(i * 7) % 200], ControlMode::Position);
    b.step();
  }
  b.restore(snap);
  EXPECT_TRUE(same(a.body_states(), b.body_states()));
  EXPECT_EQ(a.steps(), b.steps());
  for (int i = 100; i < 300; ++i) {
    a.set_controls(controls[i % 200], ControlMode::Position);
    a.step();
    b.set_controls(controls[i % 200], ControlMode::Position);
    b.step();
    ASSERT_TRUE(same(a.body_states(), b.body_states())) << "diverged at step " << i;
  }
  // The raw ODE state matches bit for bit too (the snapshot holds it).
  Snapshot sa = a.snapshot(), sb = b.snapshot();
  ASSERT_EQ(sa.data.size(), sb.data.size());
  for (size_t i = 0; i < sa.data.size(); ++i)
    if (std::memcmp(&sa.data[i], &sb.data[i], sizeof(double)) != 0) {
      ADD_FAILURE() << "snapshot entry " << i << ": " << sa.data[i] << " vs " << sb.data[i];
      break;
    }
  EXPECT_EQ(std::memcmp(sa.data.data(), sb.data.data(), sa.data.size() * sizeof(double)), 0);
  EXPECT_EQ(a.time(), b.time());
}

TEST(WorldState, RestoreIntoAFreshWorld) {
  OdeMessagesFail guard;
  auto spec = testing::load("humanoid15.xml");
  World a(spec);
  std::mt19937 rng(3);
  for (int i = 0; i < 60; ++i) {
    a.set_controls(random_targets(*spec, rng), ControlMode::Position);
    a.step();
  }
  Snapshot s = a.snapshot();
  World b(spec);
  b.restore(s);
  Snapshot sb = b.snapshot();
  ASSERT_EQ(sb.data.size(), s.data.size());
  EXPECT_EQ(std::memcmp(sb.data.data(), s.data.data(), s.data.size() * sizeof(double)), 0);
  for (int i = 0; i < 100; ++i) {
    auto c = random_targets(*spec, rng);
    a.set_controls(c, ControlMode::Position);
    b.set_controls(c, ControlMode::Position);
    a.step();
    b.step();
  }
  EXPECT_TRUE(same(a.body_states(), b.body_states()));
  Snapshot ea = a.snapshot(), eb = b.snapshot();
  EXPECT_EQ(std::memcmp(ea.data.data(), eb.data.data(), ea.data.size() * sizeof(double)), 0);
}

TEST(WorldState, SameSeedRunsAreIdentical) {
  OdeMessagesFail guard;
  auto spec = testing::load("humanoid15.xml");
  auto run = [&](World& w) {
    std::mt19937 rng(11);
    for (int i = 0; i < 400; ++i) {
      w.set_controls(random_targets(*spec, rng), ControlMode::Position);
      w.step();
    }
    return w.body_states();
  };
  World a(spec);
  auto first = run(a);
  // Another world stepped in between must not disturb the next run (per-World RNG).
  World noise(spec);
  for (int i = 0; i < 33; ++i) noise.step();
  World b(spec);
  EXPECT_TRUE(same(first, run(b)));
  a.reset();
  EXPECT_TRUE(same(first, run(a)));
}

void expect_all_finite(const World& w) {
  for (float v : w.body_states()) ASSERT_TRUE(std::isfinite(v));
  for (double v : w.dof_positions()) ASSERT_TRUE(std::isfinite(v));
  for (double v : w.dof_velocities()) ASSERT_TRUE(std::isfinite(v));
  for (double v : w.applied_torques()) ASSERT_TRUE(std::isfinite(v));
  auto c = w.center_of_mass();
  for (double v : c) ASSERT_TRUE(std::isfinite(v));
}

TEST(WorldState, HostileControlsNeverLeakNonFiniteValues) {
  OdeMessagesFail guard;
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity(), 1e30, -1e30};
  for (const char* name : {"humanoid15.xml", "ant.xml", "cartpole.xml"}) {
    SCOPED_TRACE(name);
    auto spec = testing::load(name);
    World w(spec);
    int i = 0;
    for (; i < 10000; ++i) {
      std::vector<double> c(w.actuator_count(), bad[i % 5]);
      w.set_controls(c, i % 2 ? ControlMode::Position : ControlMode::Torque);
      w.set_body_torque(0, {bad[(i + 1) % 5], 0, bad[(i + 2) % 5]});
      w.step();
      if (i % 500 == 0) expect_all_finite(w);
      if (w.status() == Status::Diverged) {
        EXPECT_GT(w.divergence_warnings(), 0);
        EXPECT_FALSE(w.last_warning().empty());
        expect_all_finite(w);
        w.reset();  // recoverable
        EXPECT_EQ(w.status(), Status::Ok);
      }
    }
    expect_all_finite(w);
  }
}

// A state blown up on purpose is caught, rolled back and reported.
TEST(WorldState, DivergenceIsDetectedAndRolledBack) {
  auto spec = testing::load("humanoid15.xml");
  WorldOptions opt;
  opt.divergence_bound = 5.0;  // m and m/s: a push of 1e5 N m exceeds it at once
  World w(spec, opt);
  w.step();
  auto before = w.body_states();
  w.set_body_torque(2, {1e5, 0, 0});
  EXPECT_EQ(w.step(), Status::Diverged);
  EXPECT_EQ(w.divergence_warnings(), 1);
  EXPECT_TRUE(same(before, w.body_states()));  // the last good state
  EXPECT_EQ(w.step(), Status::Diverged);       // stays stopped
  w.reset();
  w.clear_external();
  EXPECT_EQ(w.step(), Status::Ok);
  EXPECT_EQ(w.divergence_warnings(), 0);
}

TEST(WorldState, MujocoHumanoidStandsOnTheFloor) {
  const std::string path = "/usr/share/mujoco/model/humanoid/humanoid.xml";
  if (FILE* f = std::fopen(path.c_str(), "r")) {
    std::fclose(f);
  } else {
    GTEST_SKIP() << path << " is absent (Debian package libmujoco-samples)";
  }
  OdeMessagesFail guard;
  auto spec = std::make_shared<const model::ModelSpec>(model::load_model(path));
  World w(spec);
  EXPECT_EQ(w.dof_count(), 21);  // 27 DoF = free root (6) + 21 hinges
  // Settle with zero controls for 2 s: it rests on the floor, never falls through it.
  double min_z = 1e9;
  for (int i = 0; i < 400; ++i) {
    ASSERT_EQ(w.step(), Status::Ok) << w.last_warning();
    auto s = w.body_states();
    for (int b = 0; b < w.body_count(); ++b) min_z = std::min(min_z, (double)s[model::body_index(b, model::body_state::kPos + 2)]);
  }
  EXPECT_GT(min_z, -0.02);
  auto c = w.body_contacts();
  int touching = 0;
  for (auto x : c) touching += x;
  EXPECT_GT(touching, 0);
}

}  // namespace
}  // namespace grove::sim
