// The KL-adaptive learning rate of PPO (seed 002 Table 6: lr 1e-3, desired KL 0.01, bounded in
// [1e-5, 1e-2]): the KL estimate has no offset, and the per-epoch schedule keeps the rate where
// an update moves the policy by about the desired KL instead of dropping to its floor.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>

#include "engine/learn/algorithm.h"
#include "test_envs.h"

using namespace grove;
using namespace grove::learn;

namespace {

std::map<std::string, double> diagnostics(const IterationStats& s) {
  std::map<std::string, double> d;
  for (const auto& kv : s.diagnostics) d[kv.first] = kv.second;
  return d;
}

// Table 6's schedule on the point mass with a narrow policy (std e^-2, the tracker's).
KeyValues table6(const std::string& schedule, const std::string& lr = "1e-3") {
  return {{"net.hidden", "64,64"}, {"rollout_steps", "25"}, {"epochs", "5"}, {"minibatches", "4"},
          {"learning_rate", lr},   {"kl_threshold", "0.01"}, {"lr_min", "1e-5"}, {"lr_max", "1e-2"},
          {"init_log_std", "-2"},  {"kl_schedule", schedule}};
}

}  // namespace

TEST(AdaptiveLr, TheKlEstimateIsZeroWhenThePolicyDoesNotMove) {
  set_torch_deterministic(1);
  auto venv = test::make_vec<test::PointMassEnv>(4);
  KeyValues kv = table6("minibatch", "0");
  kv["lr_min"] = "0", kv["lr_max"] = "0";
  auto ppo = make_algorithm("ppo", kv, 2, 1, 3);
  ppo->start(*venv, 3);
  for (int i = 0; i < 2; ++i) {
    auto d = diagnostics(ppo->iterate(*venv));
    EXPECT_EQ(d.at("kl"), 0.0);
    EXPECT_EQ(d.at("kl_update"), 0.0);
  }
}

TEST(AdaptiveLr, PerEpochTheRateStaysOffTheFloorThatPerMinibatchHits) {
  double min_lr[2] = {1, 1}, kl_update[2] = {0, 0};
  const char* schedules[2] = {"minibatch", "epoch"};
  const int iterations = 12, last = 4;
  for (int k = 0; k < 2; ++k) {
    set_torch_deterministic(1);
    auto venv = test::make_vec<test::PointMassEnv>(8);
    auto ppo = make_algorithm("ppo", table6(schedules[k]), 2, 1, 5);
    ppo->start(*venv, 5);
    for (int i = 0; i < iterations; ++i) {
      auto d = diagnostics(ppo->iterate(*venv));
      std::printf("[ %-9s ] iter %2d  kl %.5f  kl_update %.5f  lr %.2e  lr_mean %.2e\n", schedules[k], i + 1, d["kl"],
                  d["kl_update"], d["lr"], d["lr_mean"]);
      min_lr[k] = std::min(min_lr[k], d["lr"]);
      if (i >= iterations - last) kl_update[k] += d["kl_update"] / last;
    }
  }
  // Per minibatch: the KL from the rollout policy only grows through an update, so late
  // minibatches divide the rate down run after run and some updates end at the floor (1e-5)
  // although the KL of the whole update is in the desired band: the collapse the G1 tracker logged.
  EXPECT_LT(min_lr[0], 1.5e-5);
  // Per epoch: the rate never comes near the floor, and a whole update moves the policy by the
  // desired KL's order (0.01).
  EXPECT_GT(min_lr[1], 10 * 1e-5);
  EXPECT_GT(kl_update[1], 0.01 / 4);
  EXPECT_LT(kl_update[1], 0.01 * 4);
}

TEST(AdaptiveLr, AnUnknownScheduleIsRefused) {
  EXPECT_THROW(make_algorithm("ppo", {{"kl_schedule", "sometimes"}}, 2, 1, 1), std::invalid_argument);
}
