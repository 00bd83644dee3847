// Algorithm: one interface over PPO, SAC and DQN (torch-free; LibTorch stays in
// the .cpp files of engine/learn).
//
// Life cycle: make_algorithm(...) -> start(env, seed) once (resets the envs) ->
// iterate(env) repeatedly (collect + update, one "iteration") -> act() for play.
// A resume checkpoint is save_state() bytes; load_state() on a freshly made
// algorithm of the same name/config/dims continues exactly (deterministic mode),
// provided the envs are restored too (see ResumableEnv) — otherwise call
// start() with a new seed first, then load_state(), and the envs restart episodes.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "engine/learn/hyperparams.h"

namespace grove::env { class VecEnv; }

namespace grove::learn {

class Communicator;

// What one iteration did. Means are over the env steps of this iteration unless
// said otherwise.
struct IterationStats {
  int64_t iteration = 0;          // 1-based count of completed iterations
  int64_t env_steps = 0;          // total env steps (all envs) since start
  int64_t steps_this_iteration = 0;
  int episodes_finished = 0;      // episodes that ended during this iteration
  double mean_episode_return = 0; // over episodes finished this iteration (NaN if none)
  double mean_episode_length = 0; // idem
  double mean_step_reward = 0;
  // Mean per step of every Info.terms entry, in first-seen order.
  std::vector<std::pair<std::string, double>> components;
  bool has_expert = false;
  double mean_expert_reward = 0;  // mean per step of Info.expert_reward where has_expert
  double mean_assist = 0;         // mean per step of Info.assist_magnitude
  double diverged_fraction = 0;   // steps whose Info.diverged was set
  // Algorithm diagnostics ("policy_loss", "value_loss", "kl", "lr", "entropy",
  // "alpha", "q_loss", "epsilon", ...), in a fixed order per algorithm.
  std::vector<std::pair<std::string, double>> diagnostics;
  double collect_seconds = 0;
  double update_seconds = 0;
};

class Algorithm {
 public:
  virtual ~Algorithm() = default;
  virtual std::string name() const = 0;          // "ppo" | "sac" | "dqn"
  virtual KeyValues config_kv() const = 0;       // the hyperparameters in use
  virtual int obs_dim() const = 0;
  virtual int act_dim() const = 0;

  // Resets every env (env i with seed + i) and keeps the first observations.
  virtual void start(env::VecEnv& env, uint64_t seed) = 0;
  // One collect + update round. Requires start() (or a load_state() after start()).
  virtual IterationStats iterate(env::VecEnv& env) = 0;

  // Actions [n, act_dim] in [-1, 1] for observations [n, obs_dim]; deterministic
  // = mean / argmax, without exploration. Does not change training state.
  virtual std::vector<float> act(const std::vector<float>& obs, int n, bool deterministic) = 0;

  // Everything needed to continue: weights, optimiser state, normaliser, RNG
  // states, counters, the pending observations, episode accumulators and (SAC,
  // DQN, if configured) the replay buffer. Opaque bytes (LibTorch archive).
  virtual std::string save_state() const = 0;
  // Throws std::runtime_error with a clear message on a malformed blob or a
  // blob of another algorithm / shape.
  virtual void load_state(const std::string& bytes) = 0;

  // Counters (also restored by load_state).
  virtual int64_t iterations() const = 0;
  virtual int64_t env_steps() const = 0;

  // Distributed training (distributed/communicator.h): from the next iterate() on, the
  // update averages over every rank of `comm` (null = back to one process) and
  // env_steps() counts the steps of all ranks. Ranks > 0 reseed their samplers from the
  // rank. Throws std::invalid_argument for an algorithm without a distributed update.
  virtual void set_communicator(Communicator* comm) {
    if (comm) throw std::invalid_argument(name() + ": distributed training is implemented for ppo only");
  }
};

// An env that can save and restore its complete state (simulation, episode
// counters, RNG). The Trainer stores it in resume checkpoints when every env of
// the VecEnv implements it; otherwise a resumed run restarts episodes.
class ResumableEnv {
 public:
  virtual ~ResumableEnv() = default;
  virtual std::string save_env_state() const = 0;
  virtual void load_env_state(const std::string& bytes) = 0;
};

// name: "ppo" | "sac" | "dqn". config: key/values of the matching *Config (missing
// keys keep defaults). seed seeds network init and every sampler. Throws
// std::invalid_argument for an unknown name or bad config (message lists keys).
std::unique_ptr<Algorithm> make_algorithm(const std::string& name, const KeyValues& config,
                                          int obs_dim, int act_dim, uint64_t seed);
std::vector<std::string> algorithm_names();

// Process-wide LibTorch settings for reproducible runs: one intra-op thread and
// the global generator seeded. Call before making algorithms in deterministic mode.
void set_torch_deterministic(uint64_t seed);
// Sets the LibTorch intra-op thread count (parallel mode).
void set_torch_threads(int threads);

// Scope of experience collection: small-batch policy inference between VecEnv steps
// gains nothing from a second intra-op thread, which would only compete with the
// VecEnv's parallel workers for the cores (measured: 2-worker collection ran at 0.9x of
// one worker). One thread inside, the previous count restored on exit.
class CollectionThreads {
 public:
  CollectionThreads();
  ~CollectionThreads();
  CollectionThreads(const CollectionThreads&) = delete;
  CollectionThreads& operator=(const CollectionThreads&) = delete;

 private:
  int saved_;
};

}  // namespace grove::learn
