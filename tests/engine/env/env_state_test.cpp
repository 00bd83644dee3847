// Exact resume: Env / VecEnv save_state() + load_state() continue bit-identically in
// deterministic mode; malformed or mismatched blobs are rejected clearly.
#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>

#include "engine/env/task_registry.h"
#include "engine/env/vec_env.h"
#include "engine/sim/ode_runtime.h"
#include "tests/engine/sim/sim_test_util.h"

namespace grove::env {
namespace {

using sim::testing::OdeMessagesFail;  // tests/engine/sim/sim_test_util.h

std::unique_ptr<VecEnv> make_vec(const std::string& task, int n, int max_steps = 0) {
  TaskConfig c;
  c.task = task;
  c.max_steps = max_steps;
  VecEnvOptions o;
  o.num_envs = n;
  return std::make_unique<VecEnv>([c](int) { return make_task(c); }, o);
}

// Every output of M steps, flattened to bytes (obs, rewards, dones, final obs, info).
std::string record(VecEnv& v, int steps, std::mt19937& rng, int* episodes_ended) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::string out;
  auto put = [&](const void* p, size_t n) { out.append(static_cast<const char*>(p), n); };
  for (int t = 0; t < steps; ++t) {
    std::vector<float> a((size_t)v.num_envs() * v.act_dim());
    for (float& x : a) x = u(rng);
    VecStep s = v.step(a);
    put(s.obs.data(), s.obs.size() * sizeof(float));
    put(s.reward.data(), s.reward.size() * sizeof(float));
    put(s.terminated.data(), s.terminated.size());
    put(s.truncated.data(), s.truncated.size());
    put(s.final_obs.data(), s.final_obs.size() * sizeof(float));
    for (const Info& inf : s.info) {
      for (const auto& term : inf.terms) {
        out += term.first;
        put(&term.second, sizeof(float));
      }
      put(&inf.expert_reward, sizeof(float));
      put(&inf.assist_magnitude, sizeof(float));
      out.push_back(inf.diverged ? 1 : 0);
    }
    for (size_t i = 0; i < s.terminated.size(); ++i)
      if (episodes_ended && (s.terminated[i] || s.truncated[i])) ++*episodes_ended;
  }
  return out;
}

// Run N steps, save, run M more (recorded); a fresh VecEnv (reset with another seed and
// stepped elsewhere first) loads the state and replays the same M actions.
void expect_exact_resume(const std::string& task, int n_envs, int N, int M, int max_steps) {
  SCOPED_TRACE(task);
  OdeMessagesFail guard;
  auto a = make_vec(task, n_envs, max_steps);
  a->reset(42);
  std::mt19937 rng(7);
  int ended_before = 0, ended_after = 0;
  record(*a, N, rng, &ended_before);
  const std::string state = a->save_state();
  const std::mt19937 rng_at_save = rng;
  const std::string expected = record(*a, M, rng, &ended_after);

  auto b = make_vec(task, n_envs, max_steps);
  b->reset(999);
  std::mt19937 other(123);
  record(*b, 17, other, nullptr);
  b->load_state(state);
  std::mt19937 rng2 = rng_at_save;
  const std::string replay = record(*b, M, rng2, nullptr);
  EXPECT_GT(ended_before + ended_after, 0) << "the run should cross episode ends (autoreset seeds)";
  ASSERT_EQ(replay.size(), expected.size());
  EXPECT_TRUE(replay == expected) << "resumed run differs from the uninterrupted one";
  // Saving again right after loading gives the same blob; so does the original after M steps
  // compared with the replay after M steps.
  EXPECT_TRUE(a->save_state() == b->save_state());
}

TEST(EnvState, CartpoleVecEnvResumesBitIdentically) { expect_exact_resume("cartpole", 3, 60, 120, 0); }

TEST(EnvState, HumanoidHoldVecEnvResumesBitIdentically) { expect_exact_resume("hold", 2, 40, 60, 50); }

TEST(EnvState, SingleEnvRoundTrip) {
  OdeMessagesFail guard;
  TaskConfig c;
  c.task = "hold";
  auto e = make_task(c);
  auto f = make_task(c);
  e->reset(3, ResetOptions{}, nullptr);
  std::vector<float> act(e->act_dim(), 0.3f);
  for (int i = 0; i < 5; ++i) e->step(act);
  const std::string s = e->save_state();
  StepResult r1 = e->step(act);
  f->reset(11, ResetOptions{}, nullptr);
  f->load_state(s);
  StepResult r2 = f->step(act);
  ASSERT_EQ(r1.obs.size(), r2.obs.size());
  EXPECT_EQ(std::memcmp(r1.obs.data(), r2.obs.data(), r1.obs.size() * sizeof(float)), 0);
  EXPECT_EQ(r1.reward, r2.reward);
  EXPECT_EQ(f->world().steps(), e->world().steps());
  EXPECT_TRUE(e->save_state() == f->save_state());
}

void expect_rejected(const std::function<void()>& f, const std::string& fragment) {
  try {
    f();
    ADD_FAILURE() << "expected std::runtime_error mentioning '" << fragment << "'";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(EnvState, MalformedOrMismatchedStatesAreRejectedAndChangeNothing) {
  OdeMessagesFail guard;
  auto cart = make_vec("cartpole", 2);
  auto hold = make_vec("hold", 2);
  auto cart3 = make_vec("cartpole", 3);
  cart->reset(1);
  hold->reset(1);
  cart3->reset(1);
  const std::string good = cart->save_state();
  const std::string hold_state = hold->save_state();

  expect_rejected([&] { cart->load_state(""); }, "truncated");
  expect_rejected([&] { cart->load_state("hello world, not a state"); }, "not a GROVE state");
  expect_rejected([&] { cart->load_state(good.substr(0, good.size() / 2)); }, "truncated");
  expect_rejected([&] { cart->load_state(good + "x"); }, "unexpected bytes");
  expect_rejected([&] { cart3->load_state(good); }, "2 envs");
  expect_rejected([&] { cart->load_state(hold_state); }, "obs/act sizes");
  // An env-level blob of another task/model.
  TaskConfig c;
  c.task = "cartpole";
  auto e = make_task(c);
  c.task = "hold";
  auto h = make_task(c);
  expect_rejected([&] { e->load_state(h->save_state()); }, "different env");
  expect_rejected([&] { e->load_state(good); }, "expected a 'grove.CharacterEnv' state");
  c.task = "cartpole";
  c.max_steps = 77;
  auto e77 = make_task(c);
  expect_rejected([&] { e->load_state(e77->save_state()); }, "max_steps");
  // Nothing changed after the rejections above.
  EXPECT_TRUE(cart->save_state() == good);
  // A VecEnv blob whose second env part is broken leaves the first env unchanged too.
  auto other = make_vec("cartpole", 2);
  other->reset(5);
  std::mt19937 rng(1);
  record(*other, 9, rng, nullptr);
  std::string broken = other->save_state();
  broken.resize(broken.size() - 3);
  expect_rejected([&] { cart->load_state(broken); }, "truncated");
  EXPECT_TRUE(cart->save_state() == good);
}

TEST(EnvState, ParallelVecEnvLoadsState) {
  OdeMessagesFail guard;
  TaskConfig c;
  c.task = "cartpole";
  auto det = make_vec("cartpole", 2);
  det->reset(4);
  VecEnvOptions o;
  o.num_envs = 2;
  o.workers = 2;
  o.deterministic = false;
  VecEnv par([c](int) { return make_task(c); }, o);
  par.reset(8);
  par.load_state(det->save_state());
  EXPECT_TRUE(par.save_state() == det->save_state());
  std::mt19937 rng(2);
  record(par, 20, rng, nullptr);
}

}  // namespace
}  // namespace grove::env
