// Distributed training settings (torch-free): who this process is in the job and how
// to reach the others. Rendezvous follows torch.distributed's conventions: rank 0 hosts
// a TCPStore at MASTER_ADDR:MASTER_PORT, every rank connects to it, and the Gloo process
// group is built over that store.
#pragma once

#include <cstdint>
#include <string>

namespace grove::learn {

struct DistOptions {
  int rank = 0;
  int world_size = 1;                  // 1 = not distributed (no store, no process group)
  std::string master_addr = "127.0.0.1";
  int master_port = 29500;
  double rendezvous_timeout_s = 300;   // how long ranks wait for each other at the start
  double collective_timeout_s = 20;    // Gloo's per-collective timeout, once every rank has arrived
  double heartbeat_timeout_s = 10;     // a rank whose heartbeat stalls this long is reported dead
  // DD-PPO's straggler rule (Wijmans et al. 2020): once this fraction of ranks has
  // finished collecting, the others stop their rollout early (but not before
  // preempt_min_fraction of it). 0 = off (the default; a preempted run is not deterministic).
  double preempt_fraction = 0;
  double preempt_min_fraction = 0.25;

  bool distributed() const { return world_size > 1; }
};

// Fills rank / world_size / master from the conventional variables RANK, WORLD_SIZE,
// MASTER_ADDR, MASTER_PORT when they are set (unset ones keep `base`). Throws
// std::invalid_argument naming the variable on a malformed value.
DistOptions dist_options_from_environment(DistOptions base = {});

// "HOST:PORT" (or "HOST") into master_addr / master_port; throws std::invalid_argument.
void parse_master(const std::string& text, DistOptions* options);

// Range checks of every field; throws std::invalid_argument naming the field.
void validate(const DistOptions& options);

// The reset seed of rank `rank`'s VecEnv: rank 0 keeps the project's seed (one rank = the
// single-process run); rank r > 0 starts 2^32 r above it, so the ranks' episode seed
// streams (VecEnv: env i, episode k -> seed + i + envs_per_rank k) never overlap. `restart`
// > 0 (a resume, where ranks > 0 restart their episodes) moves to streams no earlier start
// used.
uint64_t rank_env_seed(uint64_t seed, int rank, int envs_per_rank, int world_size, int64_t restart = 0);
// The seed of rank `rank`'s samplers (exploration noise, minibatch order); rank 0 keeps
// the algorithm's own (so one rank = the single-process run).
uint64_t rank_sampler_seed(uint64_t seed, int rank, int64_t iteration);

// A TCP port on 127.0.0.1 that was free a moment ago (for a job on one machine: the bench,
// the tests); 29500 when none can be found.
int free_loopback_port();

}  // namespace grove::learn
