// Throughput measurements that `grove bench` reports: the engine assembles the VecEnv and the
// algorithm here (as it does for a run), the front end only formats the figures as JSON.
// Results are raw counts and seconds; rates are the caller's arithmetic.
#pragma once

#include <cstdint>
#include <string>

namespace grove::project {

// PPO on a registry task (upright assist on, as in the skill runs): one warm-up iteration,
// then `iterations` timed ones. workers == 1 is deterministic mode (one LibTorch thread);
// more workers are parallel mode with `torch_threads` intra-op threads.
struct PpoThroughputConfig {
  std::string model = "models/humanoid15.xml";
  std::string task = "hold";
  std::string hidden = "400,200,100";  // net.hidden (seed 000 Table A3's humanoid net)
  std::string learning_rate = "5e-4";
  int envs = 16;
  int workers = 1;
  int torch_threads = 1;
  int rollout_steps = 32;
  int iterations = 10;
};

struct PpoThroughput {
  int64_t env_steps = 0;  // over the timed iterations
  double collect_seconds = 0, update_seconds = 0;
  double wall_seconds = 0, cpu_seconds = 0;  // process CPU time over the same span
};

// Throws std::invalid_argument on a bad task/model or non-positive counts.
PpoThroughput measure_ppo_throughput(const PpoThroughputConfig& config);

// Zero actions through a VecEnv of the task (parallel stepping, max_steps unbounded),
// about `physics_steps` physics steps in total after one warm-up step.
struct VecEnvThroughputConfig {
  std::string task = "hold";
  int envs = 4;
  int workers = 1;
  int64_t physics_steps = 20000;
};

struct VecEnvThroughput {
  int64_t physics_steps = 0;  // actually stepped (rounds x envs x substeps)
  double wall_seconds = 0, cpu_seconds = 0;
};

VecEnvThroughput measure_vecenv_throughput(const VecEnvThroughputConfig& config);

}  // namespace grove::project
