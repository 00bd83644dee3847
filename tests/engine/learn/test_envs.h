// Tiny envs for the learning tests (no physics engine): grove::env::Env
// implementations that also implement learn::ResumableEnv.
//
// Seeding: the first reset(seed) seeds the env's own generator; later resets
// (the VecEnv's automatic ones) continue that generator and ignore the seed, so
// the whole episode sequence is part of the env's saved state and a resumed run
// sees the same episodes as an uninterrupted one.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/env/env.h"
#include "engine/env/vec_env.h"
#include "engine/learn/algorithm.h"

namespace grove::test {

class TestEnvBase : public env::Env, public learn::ResumableEnv {
 public:
  const sim::World& world() const override { throw std::logic_error("test env has no World"); }
  sim::World& world() override { throw std::logic_error("test env has no World"); }
  void fill_batch_row(env::StepBatch&, int) const override {}

 protected:
  // Uniform in [lo, hi) from 53 bits: identical on every platform.
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(rng_() >> 11) * (1.0 / 9007199254740992.0));
  }
  void seed_once(uint64_t seed) {
    if (!seeded_) rng_.seed(seed);
    seeded_ = true;
  }
  std::mt19937_64 rng_;
  bool seeded_ = false;
};

// 1-D point mass, velocity controlled: x += 0.2 a. Reward -x^2 - 0.01 a^2 (terms
// "position", "effort"), expert reward 1 - |x|. Episodes of 25 steps (truncated).
// obs = [x, progress]. A good policy drives x to 0 and keeps it there.
class PointMassEnv : public TestEnvBase {
 public:
  static constexpr int kSteps = 25;
  int obs_dim() const override { return 2; }
  int act_dim() const override { return 1; }
  std::vector<float> reset(uint64_t seed, const env::ResetOptions&, env::Info* info) override {
    seed_once(seed);
    x_ = uniform(-1.0, 1.0);
    t_ = 0;
    if (info) *info = env::Info{};
    return obs();
  }
  env::StepResult step(const std::vector<float>& action) override {
    double a = action.at(0);
    if (!std::isfinite(a)) a = 0;
    a = std::max(-1.0, std::min(1.0, a));
    x_ = std::max(-2.0, std::min(2.0, x_ + 0.2 * a));
    ++t_;
    env::StepResult r;
    const double pos = -x_ * x_, effort = -0.01 * a * a;
    r.reward = static_cast<float>(pos + effort);
    r.truncated = t_ >= kSteps;
    r.info.terms = {{"position", static_cast<float>(pos)}, {"effort", static_cast<float>(effort)}};
    r.info.has_expert = true;
    r.info.expert_reward = static_cast<float>(1.0 - std::abs(x_));
    r.info.assist_magnitude = 0.5f;
    r.obs = obs();
    return r;
  }
  std::string save_env_state() const override {
    std::ostringstream os;
    os.precision(17);
    os << x_ << ' ' << t_ << ' ' << seeded_ << ' ' << rng_;
    return os.str();
  }
  void load_env_state(const std::string& s) override {
    std::istringstream is(s);
    is >> x_ >> t_ >> seeded_ >> rng_;
    if (!is) throw std::runtime_error("bad point-mass state");
  }

 private:
  std::vector<float> obs() const { return {static_cast<float>(x_), static_cast<float>(t_) / kSteps}; }
  double x_ = 0;
  int t_ = 0;
};

// Inverted pendulum on a torque motor: th'' = 6 sin th + 8 u, dt 0.05; terminated
// when |th| > 0.6; +1 per step alive (term "alive"); truncated after 100 steps.
// obs = [th, th']. Balancing needs feedback: u ~ -k th - d th'.
class BalanceEnv : public TestEnvBase {
 public:
  static constexpr int kSteps = 100;
  int obs_dim() const override { return 2; }
  int act_dim() const override { return 1; }
  std::vector<float> reset(uint64_t seed, const env::ResetOptions&, env::Info* info) override {
    seed_once(seed);
    th_ = uniform(-0.1, 0.1);
    w_ = uniform(-0.1, 0.1);
    t_ = 0;
    if (info) *info = env::Info{};
    return obs();
  }
  env::StepResult step(const std::vector<float>& action) override {
    double u = action.at(0);
    if (!std::isfinite(u)) u = 0;
    u = std::max(-1.0, std::min(1.0, u));
    const double dt = 0.05;
    w_ += (6.0 * std::sin(th_) + 8.0 * u) * dt;
    th_ += w_ * dt;
    ++t_;
    env::StepResult r;
    r.terminated = std::abs(th_) > 0.6;
    r.truncated = !r.terminated && t_ >= kSteps;
    r.reward = 1.0f;
    r.info.terms = {{"alive", 1.0f}};
    r.obs = obs();
    return r;
  }
  std::string save_env_state() const override {
    std::ostringstream os;
    os.precision(17);
    os << th_ << ' ' << w_ << ' ' << t_ << ' ' << seeded_ << ' ' << rng_;
    return os.str();
  }
  void load_env_state(const std::string& s) override {
    std::istringstream is(s);
    is >> th_ >> w_ >> t_ >> seeded_ >> rng_;
    if (!is) throw std::runtime_error("bad balance state");
  }

 private:
  std::vector<float> obs() const { return {static_cast<float>(th_), static_cast<float>(w_)}; }
  double th_ = 0, w_ = 0;
  int t_ = 0;
};

template <class E>
std::unique_ptr<env::VecEnv> make_vec(int n) {
  env::VecEnvOptions o;
  o.num_envs = n;
  o.deterministic = true;
  return std::make_unique<env::VecEnv>([](int) { return std::make_unique<E>(); }, o);
}

}  // namespace grove::test
