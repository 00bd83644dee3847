#include "engine/plan/predictive_sampler.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "engine/plan/preview.h"
#include "tests/engine/plan/plan_test_support.h"
#include "engine/model/body_state.h"

namespace grove::plan {
namespace {

using testing::arm_model;
using testing::HeightReward;

PreviewConfig arm_config(bool deterministic, int64_t seed = 3) {
  PreviewConfig c;
  c.control_hz = 30;
  c.physics_hz = 120;
  c.planner.rollouts = 8;
  c.planner.horizon = 0.5;
  c.planner.knots = 3;
  c.planner.noise = 0.2;
  c.planner.deterministic = deterministic;
  c.planner.threads = 2;
  c.planner.seed = seed;
  return c;
}

double hand_z(const PreviewFrame& f, int hand) { return f.body_states[model::body_index(static_cast<size_t>(hand), model::body_state::kPos + 2)]; }

TEST(PredictiveSampler, ArmRaisesItsHandWhileHoldingDoesNot) {
  auto spec = arm_model();
  const int hand = spec->body_index("hand");
  ASSERT_GE(hand, 0);
  auto reward = std::make_shared<HeightReward>(std::vector<int>{hand});

  // Hold: zero noise keeps the nominal = the rest pose.
  PreviewConfig hold_cfg = arm_config(true);
  hold_cfg.planner.noise = 0.0;
  Preview hold(spec, hold_cfg, reward);
  ASSERT_TRUE(hold.run_for(1.5));
  const double hold_z = hand_z(hold.frame(), hand);
  EXPECT_EQ(hold.frame().planner.best_index, 0);

  Preview mpc(spec, arm_config(true), reward);
  ASSERT_TRUE(mpc.run_for(1.5));
  const PreviewFrame f = mpc.frame();
  EXPECT_NEAR(hold_z, 0.4, 0.05);
  EXPECT_GT(hand_z(f, hand), 1.2) << "hold " << hold_z;
  EXPECT_GT(f.reward, 1.2f);
  ASSERT_EQ(f.component_names.size(), 2u);
  EXPECT_EQ(f.component_names[0], "height");
  EXPECT_NEAR(f.components[0], hand_z(f, hand), 1e-5);
  EXPECT_EQ(f.control_steps, 45);
  EXPECT_NEAR(f.sim_time, 1.5, 1e-6);
  EXPECT_GT(f.realtime_factor, 0.0);
  EXPECT_GT(f.planner.mean_rollouts_per_second, 0.0);
  EXPECT_LE(f.planner.best_cost, f.planner.mean_cost);
  EXPECT_LE(f.planner.best_cost, f.planner.nominal_cost);
}

TEST(PredictiveSampler, CallsTheRewardOncePerHorizonStepForTheWholeBatch) {
  auto spec = arm_model();
  auto world = std::make_unique<sim::World>(spec);
  PlannerConfig c;
  c.rollouts = 6;
  c.horizon = 0.3;
  c.deterministic = true;
  PredictiveSampler planner(spec, c, 1.0 / 30.0);
  EXPECT_EQ(planner.substeps(), 4);
  EXPECT_EQ(planner.horizon_steps(), 9);
  HeightReward reward({spec->body_index("hand")});
  const PlanStats& s = planner.plan(*world, reward);
  EXPECT_EQ(reward.calls, 9);
  EXPECT_EQ(reward.last_n, 6);
  EXPECT_EQ(s.rollouts, 6);
  EXPECT_EQ(s.iteration, 1);
  EXPECT_EQ(s.total_rollouts, 6);
  // The real world is only read.
  EXPECT_EQ(world->time(), 0.0);
  // Targets stay inside the joint ranges.
  const auto u = planner.action(0.1);
  ASSERT_EQ(u.size(), 2u);
  EXPECT_LE(std::abs(u[0]), 3.0);
  EXPECT_LE(std::abs(u[1]), 2.5);
}

std::vector<std::vector<double>> executed_controls(int64_t seed, int steps) {
  auto spec = arm_model();
  auto reward = std::make_shared<HeightReward>(std::vector<int>{spec->body_index("hand")});
  Preview p(spec, arm_config(true, seed), reward);
  std::vector<std::vector<double>> out;
  for (int i = 0; i < steps; ++i) {
    EXPECT_TRUE(p.advance(1));
    out.push_back(p.frame().controls);
  }
  return out;
}

TEST(PredictiveSampler, DeterministicModeRepeatsExactly) {
  const auto a = executed_controls(11, 20);
  const auto b = executed_controls(11, 20);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << "control step " << i;
  const auto c = executed_controls(12, 20);
  EXPECT_NE(a, c) << "a different seed should explore differently";
}

// Two rollout threads (their World steps serialised by RolloutPool::step until
// engine/sim gives each World its own ODE threading implementation).
TEST(PredictiveSampler, ParallelModeAlsoImproves) {
  auto spec = arm_model();
  const int hand = spec->body_index("hand");
  auto reward = std::make_shared<HeightReward>(std::vector<int>{hand});
  Preview mpc(spec, arm_config(false), reward);
  ASSERT_TRUE(mpc.run_for(1.5));
  EXPECT_GT(hand_z(mpc.frame(), hand), 1.2);
}

TEST(PredictiveSampler, SoftmaxBlendAndDiscountWork) {
  auto spec = arm_model();
  const int hand = spec->body_index("hand");
  auto reward = std::make_shared<HeightReward>(std::vector<int>{hand});
  PreviewConfig c = arm_config(true);
  c.planner.temperature = 0.1;
  c.planner.discount = 0.95;
  c.planner.interpolation = "linear";
  Preview mpc(spec, c, reward);
  ASSERT_TRUE(mpc.run_for(2.0));
  EXPECT_GT(hand_z(mpc.frame(), hand), 1.0);
}

TEST(PredictiveSampler, ComponentWeightsChangeTheScore) {
  env::RewardTerms t;
  t.total = {1.0f, 2.0f};
  t.names = {"a", "b"};
  t.values = {{1.0f, 0.0f}, {0.0f, 2.0f}};
  auto w = weighted_total(t, {{"b", 0.0}, {"missing", 5.0}});
  EXPECT_FLOAT_EQ(w[0], 1.0f);
  EXPECT_FLOAT_EQ(w[1], 0.0f);
  w = weighted_total(t, {{"a", 3.0}});
  EXPECT_FLOAT_EQ(w[0], 3.0f);
  EXPECT_FLOAT_EQ(w[1], 2.0f);
}

TEST(PredictiveSampler, InvalidConstructionIsRejectedClearly) {
  auto spec = arm_model();
  PlannerConfig c;
  c.rollouts = 0;
  try {
    PredictiveSampler p(spec, c, 1.0 / 30);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("planner.rollouts"), std::string::npos);
  }
  c = {};
  c.horizon = -1;
  EXPECT_THROW(PredictiveSampler(spec, c, 1.0 / 30), std::invalid_argument);
  c = {};
  c.noise = std::nan("");
  EXPECT_THROW(PredictiveSampler(spec, c, 1.0 / 30), std::invalid_argument);
  EXPECT_THROW(PredictiveSampler(spec, PlannerConfig{}, 0.0), std::invalid_argument);
  EXPECT_THROW(PredictiveSampler(nullptr, PlannerConfig{}, 0.1), std::invalid_argument);
  PreviewConfig p;
  p.planner.rollouts = -1;
  EXPECT_THROW(Preview(spec, p), std::invalid_argument);
}

TEST(Preview, WithoutARewardAdvanceThrowsAndARewardErrorIsReported) {
  auto spec = arm_model();
  Preview p(spec, arm_config(true));
  EXPECT_THROW(p.advance(1), std::runtime_error);
  auto reward = std::make_shared<HeightReward>(std::vector<int>{spec->body_index("hand")});
  p.set_reward(reward);
  EXPECT_TRUE(p.advance(2));
  reward->throw_next = true;
  EXPECT_THROW(p.advance(1), std::runtime_error);

  // On the thread, a reward error becomes a Failed state with the message.
  auto bad = std::make_shared<HeightReward>(std::vector<int>{spec->body_index("hand")});
  Preview q(spec, arm_config(true), bad);
  bad->throw_next = true;  // before the thread starts: no race
  q.start();
  for (int i = 0; i < 200 && q.state() != PreviewState::Failed; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(q.state(), PreviewState::Failed);
  EXPECT_NE(q.frame().error.find("test reward failure"), std::string::npos) << q.frame().error;
  q.stop();
}

TEST(Preview, ThreadPublishesFramesPausesResumesAndTakesCommands) {
  auto spec = arm_model();
  const int hand = spec->body_index("hand");
  auto reward = std::make_shared<HeightReward>(std::vector<int>{hand});
  PreviewConfig c = arm_config(true);  // the preview thread is the only stepping thread
  Preview p(spec, c, reward);
  EXPECT_EQ(p.state(), PreviewState::Stopped);
  const uint64_t v0 = p.version();
  p.start();
  auto wait_steps = [&](int64_t n) {
    for (int i = 0; i < 500 && p.frame().control_steps < n; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
  };
  wait_steps(5);
  EXPECT_EQ(p.state(), PreviewState::Running);
  EXPECT_GT(p.version(), v0);
  EXPECT_GE(p.frame().control_steps, 5);

  p.pause();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(p.state(), PreviewState::Paused);
  const int64_t paused_at = p.frame().control_steps;
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(p.frame().control_steps, paused_at);

  // Commands apply while paused, between steps.
  p.reset();
  for (int i = 0; i < 100 && p.frame().control_steps != 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(p.frame().control_steps, 0);
  p.set_weights({{"upright", 2.0}});
  auto other = std::make_shared<HeightReward>(std::vector<int>{hand});
  p.set_reward(other);

  // Real-time pacing: about one simulated second per wall second.
  p.set_realtime(true, 1.0);
  p.resume();
  const auto t0 = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  const PreviewFrame f = p.frame();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LE(f.sim_time, wall * 1.0 + 0.15);
  EXPECT_GT(f.sim_time, 0.0);
  EXPECT_EQ(f.bodies, static_cast<int>(spec->bodies.size()));
  EXPECT_EQ(f.body_states.size(), spec->bodies.size() * model::kBodyStateWidth);
  p.stop();
  EXPECT_EQ(p.state(), PreviewState::Stopped);
  EXPECT_GT(other->calls, 0);
  // After stop, headless stepping works again.
  EXPECT_TRUE(p.advance(1));
}

}  // namespace
}  // namespace grove::plan
