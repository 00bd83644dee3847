// Worlds stepped concurrently on several threads ("parallel mode", sim/ode_runtime.h):
// no crash, finite states, and the deterministic (one stepping thread) results unchanged.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "engine/sim/ode_runtime.h"
#include "engine/sim/world.h"
#include "tests/engine/sim/sim_test_util.h"

namespace grove::sim {
namespace {

using testing::OdeMessagesFail;

// Random PD targets inside the joint ranges, changed every 40 steps, so the character
// flails and falls: joints, limits and floor contacts are all active.
void drive(World& w, int steps, uint32_t seed, std::vector<float>* out_states, std::string* error) {
  const model::ModelSpec& s = w.spec();
  std::mt19937 rng(seed);
  std::vector<double> target(w.actuator_count(), 0.0);
  for (int i = 0; i < steps; ++i) {
    if (i % 40 == 0)
      for (size_t a = 0; a < target.size(); ++a) {
        int j = s.actuators[a].joint;
        double lo = -1.0, hi = 1.0;
        if (j >= 0 && s.joints[j].limited) {
          lo = s.joints[j].range_lo;
          hi = s.joints[j].range_hi;
        }
        target[a] = std::uniform_real_distribution<double>(lo, hi)(rng);
      }
    w.set_controls(target, ControlMode::Position);
    if (w.step() != Status::Ok) {
      if (error) *error = "step " + std::to_string(i) + ": " + w.last_warning();
      return;
    }
  }
  std::vector<float> st = w.body_states();
  for (float v : st)
    if (!std::isfinite(v)) {
      if (error) *error = "non-finite state";
      return;
    }
  if (out_states) *out_states = std::move(st);
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// Several rounds of N threads, each building its own World (construction and destruction
// are concurrent too), stepping it a few thousand times and destroying it.
void concurrent_rounds(const char* model, int threads, int rounds, int steps) {
  OdeMessagesFail guard;
  auto spec = testing::load(model);
  for (int r = 0; r < rounds; ++r) {
    SCOPED_TRACE(std::string(model) + " round " + std::to_string(r));
    std::vector<std::string> errors(threads);
    std::vector<std::vector<float>> states(threads);
    std::vector<std::thread> pool;
    std::atomic<int> ready{0};
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        OdeThreadScope ode;
        try {
          World w(spec);
          // Start stepping together so the steps really overlap.
          ++ready;
          while (ready.load() < threads) std::this_thread::yield();
          drive(w, steps, 100u + (uint32_t)t, &states[t], &errors[t]);
        } catch (const std::exception& e) {
          errors[t] = e.what();
        }
      });
    for (auto& th : pool) th.join();
    for (int t = 0; t < threads; ++t) {
      EXPECT_EQ(errors[t], "") << "thread " << t;
      EXPECT_EQ(states[t].size(), spec->bodies.size() * kBodyStateWidth) << "thread " << t;
    }
  }
}

TEST(WorldThreads, TwoHumanoidsSteppedConcurrently) { concurrent_rounds("humanoid15.xml", 2, 4, 2500); }

TEST(WorldThreads, FourWorldsSteppedConcurrently) {
  concurrent_rounds("humanoid15.xml", 4, 2, 1500);
  concurrent_rounds("ant.xml", 4, 2, 1500);
}

// One long-lived World per thread, stepped in many short bursts interleaved with
// snapshot/restore on the same thread (the planner's pattern).
TEST(WorldThreads, ConcurrentSnapshotRestoreBursts) {
  OdeMessagesFail guard;
  auto spec = testing::load("humanoid15.xml");
  const int threads = 3;
  std::vector<std::string> errors(threads);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      OdeThreadScope ode;
      try {
        World w(spec);
        Snapshot start = w.snapshot();
        for (int k = 0; k < 40 && errors[t].empty(); ++k) {
          w.restore(start);
          drive(w, 60, 7u * (uint32_t)t + (uint32_t)k, nullptr, &errors[t]);
          if (k % 5 == 4) start = w.snapshot();
        }
      } catch (const std::exception& e) {
        errors[t] = e.what();
      }
    });
  for (auto& th : pool) th.join();
  for (int t = 0; t < threads; ++t) EXPECT_EQ(errors[t], "") << "thread " << t;
}

// Deterministic mode is unaffected: runs on one thread are bit-identical before and after
// concurrent stepping elsewhere in the process, and each World gives the same result
// whichever thread steps it (alone).
TEST(WorldThreads, DeterministicModeUnaffected) {
  OdeMessagesFail guard;
  auto spec = testing::load("humanoid15.xml");
  auto run_here = [&](uint32_t seed) {
    World w(spec);
    std::vector<float> st;
    std::string err;
    drive(w, 600, seed, &st, &err);
    EXPECT_EQ(err, "");
    return st;
  };
  const auto a = run_here(5), b = run_here(6);
  concurrent_rounds("humanoid15.xml", 2, 1, 500);
  EXPECT_TRUE(same_bits(a, run_here(5)));
  // The same World stepped alone on another thread.
  std::vector<float> other;
  std::thread th([&] {
    OdeThreadScope ode;
    other = run_here(6);
  });
  th.join();
  EXPECT_TRUE(same_bits(b, other));
  // Two Worlds interleaved step by step on one thread equal each alone (per-World generator).
  World wa(spec), wb(spec);
  std::string ea, eb;
  std::vector<float> sa, sb;
  for (int chunk = 0; chunk < 15; ++chunk) {
    // drive() restarts its target sequence; use one chunk of 40 steps per call and seed by chunk.
    drive(wa, 40, 5000u + (uint32_t)chunk, &sa, &ea);
    drive(wb, 40, 6000u + (uint32_t)chunk, &sb, &eb);
  }
  World ra(spec);
  std::vector<float> solo;
  std::string es;
  for (int chunk = 0; chunk < 15; ++chunk) drive(ra, 40, 5000u + (uint32_t)chunk, &solo, &es);
  EXPECT_EQ(ea + eb + es, "");
  EXPECT_TRUE(same_bits(sa, solo));
}

}  // namespace
}  // namespace grove::sim
