// PPO, SAC and DQN learn the point-mass task; state save/load; act().
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/learn/algorithm.h"
#include "test_envs.h"

using namespace grove;
using namespace grove::learn;

namespace {

struct Curve {
  double first = 0, last = 0;
};

// Mean episode return of the first and the last `window` iterations that finished episodes.
Curve train(Algorithm& algo, env::VecEnv& venv, int iterations, int window, uint64_t seed = 3) {
  algo.start(venv, seed);
  std::vector<double> returns;
  for (int i = 0; i < iterations; ++i) {
    IterationStats s = algo.iterate(venv);
    if (s.episodes_finished > 0) returns.push_back(s.mean_episode_return);
  }
  Curve c;
  EXPECT_GE(returns.size(), static_cast<size_t>(2 * window));
  for (int i = 0; i < window; ++i) {
    c.first += returns[i] / window;
    c.last += returns[returns.size() - 1 - i] / window;
  }
  std::printf("[ curve    ] %s: mean episode return %.2f -> %.2f\n", algo.name().c_str(), c.first, c.last);
  return c;
}

KeyValues small_net(KeyValues kv) {
  kv["net.hidden"] = "32,32";
  return kv;
}

}  // namespace

TEST(Ppo, LearnsPointMass) {
  set_torch_deterministic(1);
  auto venv = test::make_vec<test::PointMassEnv>(8);
  auto ppo = make_algorithm("ppo", small_net({{"rollout_steps", "25"}, {"learning_rate", "3e-3"}, {"epochs", "4"}}), 2, 1, 7);
  Curve c = train(*ppo, *venv, 40, 4);
  // Random actions: about -9 per episode; x -> 0 quickly: about -1.5.
  EXPECT_GT(c.last, c.first + 2.0) << "first " << c.first << " last " << c.last;
  EXPECT_GT(c.last, -3.0);
  // Deterministic act: pushes x toward 0 from both sides.
  auto a = ppo->act({0.8f, 0.f, -0.8f, 0.f}, 2, true);
  EXPECT_LT(a[0], 0.f);
  EXPECT_GT(a[1], 0.f);
}

TEST(Ppo, StatsCarryComponentsExpertAndDiagnostics) {
  set_torch_deterministic(1);
  auto venv = test::make_vec<test::PointMassEnv>(2);
  auto ppo = make_algorithm("ppo", small_net({{"rollout_steps", "30"}}), 2, 1, 1);
  ppo->start(*venv, 1);
  IterationStats s = ppo->iterate(*venv);
  EXPECT_EQ(s.iteration, 1);
  EXPECT_EQ(s.env_steps, 60);
  EXPECT_EQ(s.steps_this_iteration, 60);
  EXPECT_EQ(s.episodes_finished, 2);
  ASSERT_EQ(s.components.size(), 2u);
  EXPECT_EQ(s.components[0].first, "position");
  EXPECT_EQ(s.components[1].first, "effort");
  EXPECT_NEAR(s.components[0].second + s.components[1].second, s.mean_step_reward, 1e-5);
  EXPECT_TRUE(s.has_expert);
  EXPECT_FLOAT_EQ(s.mean_assist, 0.5);
  bool has_kl = false, has_lr = false;
  for (auto& d : s.diagnostics) {
    has_kl |= d.first == "kl";
    has_lr |= d.first == "lr";
  }
  EXPECT_TRUE(has_kl && has_lr);
}

TEST(Sac, LearnsPointMass) {
  set_torch_deterministic(1);
  auto venv = test::make_vec<test::PointMassEnv>(4);
  auto sac = make_algorithm(
      "sac", small_net({{"steps_per_iteration", "25"}, {"updates_per_iteration", "25"}, {"warmup_steps", "200"},
                        {"batch_size", "64"}, {"replay_capacity", "20000"}, {"actor_lr", "1e-3"}, {"critic_lr", "1e-3"}}),
      2, 1, 5);
  Curve c = train(*sac, *venv, 30, 3);
  EXPECT_GT(c.last, c.first + 2.0) << "first " << c.first << " last " << c.last;
  EXPECT_GT(c.last, -3.0);
}

TEST(Dqn, LearnsPointMass) {
  set_torch_deterministic(1);
  auto venv = test::make_vec<test::PointMassEnv>(4);
  auto dqn = make_algorithm("dqn",
                            {{"net.hidden", "64,64"}, {"steps_per_iteration", "25"}, {"updates_per_iteration", "25"},
                             {"warmup_steps", "200"}, {"batch_size", "64"}, {"epsilon_decay_steps", "600"},
                             {"target_sync_steps", "50"}, {"replay_capacity", "20000"}},
                            2, 1, 5);
  Curve c = train(*dqn, *venv, 40, 3);
  EXPECT_GT(c.last, c.first + 2.0) << "first " << c.first << " last " << c.last;
  // Greedy actions are bin values.
  auto a = dqn->act({0.9f, 0.f}, 1, true);
  EXPECT_TRUE(a[0] == -1.f || a[0] == -0.5f || a[0] == 0.f || a[0] == 0.5f || a[0] == 1.f);
  EXPECT_LT(a[0], 0.f);
}

// save_state -> load_state into a fresh object continues identically (in-process).
TEST(Algorithms, StateRoundTripContinuesIdentically) {
  for (const std::string name : {"ppo", "sac", "dqn"}) {
    SCOPED_TRACE(name);
    set_torch_deterministic(1);
    KeyValues kv = small_net({});
    if (name == "ppo") kv["rollout_steps"] = "10";
    else {
      kv["steps_per_iteration"] = "10";
      kv["warmup_steps"] = "20";
      kv["batch_size"] = "16";
      kv["replay_capacity"] = "1000";
      kv["updates_per_iteration"] = "4";
    }
    auto env_a = test::make_vec<test::PointMassEnv>(2);
    auto a = make_algorithm(name, kv, 2, 1, 9);
    a->start(*env_a, 4);
    for (int i = 0; i < 3; ++i) a->iterate(*env_a);
    const std::string state = a->save_state();
    std::vector<std::string> env_states;
    for (int i = 0; i < 2; ++i) env_states.push_back(dynamic_cast<ResumableEnv&>(env_a->env(i)).save_env_state());

    auto env_b = test::make_vec<test::PointMassEnv>(2);
    auto b = make_algorithm(name, kv, 2, 1, 12345);  // another seed: everything must come from the state
    b->start(*env_b, 999);
    b->load_state(state);
    for (int i = 0; i < 2; ++i) dynamic_cast<ResumableEnv&>(env_b->env(i)).load_env_state(env_states[i]);
    EXPECT_EQ(b->iterations(), 3);
    for (int i = 0; i < 3; ++i) {
      IterationStats sa = a->iterate(*env_a), sb = b->iterate(*env_b);
      EXPECT_EQ(sa.mean_step_reward, sb.mean_step_reward);
      ASSERT_EQ(sa.diagnostics.size(), sb.diagnostics.size());
      for (size_t k = 0; k < sa.diagnostics.size(); ++k) EXPECT_EQ(sa.diagnostics[k].second, sb.diagnostics[k].second) << sa.diagnostics[k].first;
    }
    // (State bytes are not compared: LibTorch keys optimiser state by tensor address.)
    // Wrong algorithm or dims: a clear error.
    auto other = make_algorithm(name == "ppo" ? "dqn" : "ppo", small_net({}), 2, 1, 1);
    EXPECT_THROW(other->load_state(state), std::runtime_error);
    auto wrong_dims = make_algorithm(name, kv, 3, 1, 1);
    EXPECT_THROW(wrong_dims->load_state(state), std::runtime_error);
    EXPECT_THROW(b->load_state("garbage"), std::runtime_error);
  }
}

// The balance task needs state feedback (an unstable pendulum, episodes end on a fall).
TEST(Dqn, LearnsBalance) {
  set_torch_deterministic(1);
  auto venv = test::make_vec<test::BalanceEnv>(4);
  auto dqn = make_algorithm("dqn",
                            {{"net.hidden", "64,64"}, {"steps_per_iteration", "25"}, {"updates_per_iteration", "25"},
                             {"warmup_steps", "300"}, {"batch_size", "64"}, {"epsilon_decay_steps", "1500"},
                             {"target_sync_steps", "100"}, {"replay_capacity", "20000"}, {"gamma", "0.95"}},
                            2, 1, 3);
  Curve c = train(*dqn, *venv, 60, 3);
  // Random actions fall after ~15 steps; balancing lasts the full 100.
  EXPECT_GT(c.last, c.first + 20.0) << "first " << c.first << " last " << c.last;
}

TEST(Sac, LearnsBalance) {
  set_torch_deterministic(1);
  auto venv = test::make_vec<test::BalanceEnv>(4);
  auto sac = make_algorithm(
      "sac", small_net({{"steps_per_iteration", "25"}, {"updates_per_iteration", "25"}, {"warmup_steps", "300"},
                        {"batch_size", "64"}, {"replay_capacity", "20000"}, {"actor_lr", "1e-3"}, {"critic_lr", "1e-3"},
                        {"gamma", "0.95"}}),
      2, 1, 3);
  Curve c = train(*sac, *venv, 60, 3);
  EXPECT_GT(c.last, c.first + 20.0) << "first " << c.first << " last " << c.last;
}
