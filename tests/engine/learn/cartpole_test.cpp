// Smoke tests on the real cartpole task (engine/env, ODE): SAC and DQN must learn
// to balance noticeably longer than a random policy within a short budget. The
// full "learns cartpole" benchmark is a longer run (acceptance 2), not a test.
#include <gtest/gtest.h>

#include <cstdio>

#include "engine/env/task_registry.h"
#include "engine/env/vec_env.h"
#include "engine/learn/algorithm.h"

using namespace grove;
using namespace grove::learn;

namespace {

std::unique_ptr<env::VecEnv> cartpole(int n) {
  env::VecEnvOptions o;
  o.num_envs = n;
  o.deterministic = true;
  return std::make_unique<env::VecEnv>(
      [](int) {
        env::TaskConfig c;
        c.task = "cartpole";
        c.max_steps = 200;
        return env::make_task(c);
      },
      o);
}

// Mean episode return over the first and last `window` iterations with episodes.
std::pair<double, double> curve(Algorithm& algo, env::VecEnv& venv, int iterations, int window) {
  algo.start(venv, 1);
  std::vector<double> r;
  for (int i = 0; i < iterations; ++i) {
    IterationStats s = algo.iterate(venv);
    if (s.episodes_finished) r.push_back(s.mean_episode_return);
  }
  double first = 0, last = 0;
  const int w = std::min<int>(window, static_cast<int>(r.size()) / 2);
  for (int i = 0; i < w; ++i) {
    first += r[i] / w;
    last += r[r.size() - 1 - i] / w;
  }
  std::printf("[ curve    ] cartpole %s: %.1f -> %.1f (%lld env steps)\n", algo.name().c_str(), first, last,
              static_cast<long long>(algo.env_steps()));
  return {first, last};
}

}  // namespace

TEST(Cartpole, DqnSmoke) {
  set_torch_deterministic(1);
  auto venv = cartpole(4);
  auto dqn = make_algorithm("dqn",
                            {{"net.hidden", "64,64"}, {"steps_per_iteration", "25"}, {"updates_per_iteration", "25"},
                             {"warmup_steps", "400"}, {"batch_size", "64"}, {"epsilon_decay_steps", "2000"},
                             {"target_sync_steps", "100"}, {"replay_capacity", "50000"}, {"gamma", "0.98"}},
                            venv->obs_dim(), venv->act_dim(), 2);
  auto [first, last] = curve(*dqn, *venv, 80, 3);
  EXPECT_GT(last, 2.0 * first) << first << " -> " << last;
}

TEST(Cartpole, SacSmoke) {
  set_torch_deterministic(1);
  auto venv = cartpole(4);
  auto sac = make_algorithm("sac",
                            {{"net.hidden", "64,64"}, {"steps_per_iteration", "25"}, {"updates_per_iteration", "25"},
                             {"warmup_steps", "400"}, {"batch_size", "64"}, {"replay_capacity", "50000"},
                             {"actor_lr", "1e-3"}, {"critic_lr", "1e-3"}, {"gamma", "0.98"}},
                            venv->obs_dim(), venv->act_dim(), 2);
  auto [first, last] = curve(*sac, *venv, 60, 3);
  EXPECT_GT(last, 2.0 * first) << first << " -> " << last;
}

TEST(Cartpole, PpoSmoke) {
  set_torch_deterministic(1);
  auto venv = cartpole(8);
  auto ppo = make_algorithm("ppo",
                            {{"net.hidden", "64,64"}, {"rollout_steps", "32"}, {"epochs", "4"},
                             {"learning_rate", "1e-3"}, {"gamma", "0.98"}},
                            venv->obs_dim(), venv->act_dim(), 2);
  auto [first, last] = curve(*ppo, *venv, 30, 3);
  EXPECT_GT(last, 2.0 * first) << first << " -> " << last;
}
