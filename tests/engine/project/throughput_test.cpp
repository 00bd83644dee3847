// The bench helpers count what they step: the VecEnv measurement steps rounds x envs x
// substeps physics steps, PPO's timed iterations cover iterations x envs x rollout_steps env
// steps, and bad counts are refused before anything is built. (Counts only: no timing asserts.)
#include "engine/project/throughput.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace grove;

TEST(Throughput, VecEnvStepsWholeRoundsOfEveryEnv) {
  project::VecEnvThroughputConfig c;
  c.envs = 2;
  c.workers = 1;
  c.physics_steps = 400;
  const project::VecEnvThroughput r = project::measure_vecenv_throughput(c);
  // hold runs 30 Hz control over 120 Hz physics: 4 substeps; 400 / 4 / 2 = 50 rounds.
  EXPECT_EQ(r.physics_steps, 400);
  EXPECT_GE(r.wall_seconds, 0.0);
  c.physics_steps = 1;  // fewer than one round still steps one round
  EXPECT_EQ(project::measure_vecenv_throughput(c).physics_steps, 2 * 4);
}

TEST(Throughput, PpoCountsTheTimedIterations) {
  project::PpoThroughputConfig c;
  c.envs = 2;
  c.workers = 1;
  c.rollout_steps = 4;
  c.iterations = 2;
  c.hidden = "16,16";
  const project::PpoThroughput r = project::measure_ppo_throughput(c);
  EXPECT_EQ(r.env_steps, 2 * 2 * 4);
  EXPECT_GE(r.collect_seconds, 0.0);
  EXPECT_GE(r.update_seconds, 0.0);
}

TEST(Throughput, RefusesNonPositiveCounts) {
  project::PpoThroughputConfig p;
  p.envs = 0;
  EXPECT_THROW(project::measure_ppo_throughput(p), std::invalid_argument);
  project::VecEnvThroughputConfig v;
  v.physics_steps = 0;
  EXPECT_THROW(project::measure_vecenv_throughput(v), std::invalid_argument);
  v.physics_steps = 10;
  v.task = "no-such-task";
  EXPECT_ANY_THROW(project::measure_vecenv_throughput(v));
}
