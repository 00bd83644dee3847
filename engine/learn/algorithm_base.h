// INTERNAL to engine/learn: what PPO, SAC and DQN keep the same way — their dims,
// iteration and env-step counters, the pending observations of the envs they drive
// and the per-iteration episode bookkeeping — so each algorithm file holds only its
// own method. Torch-free.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "engine/env/vec_env.h"
#include "engine/learn/algorithm.h"
#include "engine/learn/episode_stats.h"

namespace grove::learn {

class AlgorithmBase : public Algorithm {
 public:
  int obs_dim() const override { return obs_dim_; }
  int act_dim() const override { return act_dim_; }
  int64_t iterations() const override { return iter_; }
  int64_t env_steps() const override { return steps_; }

  void start(env::VecEnv& env, uint64_t seed) override {
    check_env(env);
    num_envs_ = env.num_envs();
    obs_ = env.reset(seed);
    stats_.reset(num_envs_);
  }

 protected:
  AlgorithmBase(const char* name, int obs_dim, int act_dim) : tag_(name), obs_dim_(obs_dim), act_dim_(act_dim) {}

  // The networks were made for fixed dims: a VecEnv of other dims is a caller error.
  void check_env(const env::VecEnv& env) const {
    if (env.obs_dim() != obs_dim_ || env.act_dim() != act_dim_)
      throw std::invalid_argument(tag_ + ": the VecEnv has obs_dim " + std::to_string(env.obs_dim()) + ", act_dim " +
                                  std::to_string(env.act_dim()) + "; the networks were made for " +
                                  std::to_string(obs_dim_) + ", " + std::to_string(act_dim_));
  }

  // What iterate() returns: this iteration's episodes and counters, the method's own
  // diagnostics and the time of its two phases.
  IterationStats iteration_stats(std::vector<std::pair<std::string, double>> diagnostics, double collect_seconds,
                                 double update_seconds) const {
    IterationStats out;
    stats_.fill(out);
    out.iteration = iter_;
    out.env_steps = steps_;
    out.diagnostics = std::move(diagnostics);
    out.collect_seconds = collect_seconds;
    out.update_seconds = update_seconds;
    return out;
  }

  std::string tag_;
  int obs_dim_, act_dim_;
  int num_envs_ = 0;
  int64_t iter_ = 0, steps_ = 0;
  std::vector<float> obs_;
  EpisodeStats stats_;
};

}  // namespace grove::learn
