// VecEnv: N environments stepped together, batched arrays out.
//
// Modes: deterministic (default) steps the envs one after another on the calling
// thread, so ODE's process-wide QuickStep random generator is used in a fixed
// order and the same seed gives the same numbers; parallel steps them on
// `workers` threads at once: the calling thread and workers - 1 helpers (faster, not
// bit-reproducible across runs).
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "engine/env/env.h"

namespace grove::env {

struct VecEnvOptions {
  int num_envs = 1;
  int workers = 1;            // threads stepping at once in parallel mode (caller included)
  bool deterministic = true;  // one stepping thread, reproducible
};

using EnvFactory = std::function<std::unique_ptr<Env>(int index)>;

class VecEnv {
 public:
  VecEnv(EnvFactory factory, VecEnvOptions options);
  ~VecEnv();
  VecEnv(const VecEnv&) = delete;
  VecEnv& operator=(const VecEnv&) = delete;

  int num_envs() const;
  int obs_dim() const;
  int act_dim() const;
  // Resets every env; env i gets seed + i.
  std::vector<float> reset(uint64_t seed);
  // actions: [n, act_dim].
  VecStep step(const std::vector<float>& actions);
  Env& env(int i);
  const Env& env(int i) const;
  // The current state of all envs as one batch (for reward programs, the planner).
  void fill_batch(StepBatch& batch) const;

  // Exact resume: every env's save_state() plus the VecEnv's own state (the reset seed and
  // the per-env episode counters that choose the autoreset seeds). load_state() into a
  // VecEnv of the same size, envs and config continues bit-identically in deterministic
  // mode (parallel mode: valid but not reproducible, like any parallel run). It throws
  // std::runtime_error on a malformed or mismatched blob and then leaves every env as it
  // was. Call between step()s (never concurrently with one). Wire it into the trainer with
  // Trainer::set_env_state_hooks([](VecEnv& e) { return e.save_state(); },
  //                              [](VecEnv& e, const std::string& s) { e.load_state(s); }).
  std::string save_state() const;
  void load_state(const std::string& state);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace grove::env
