// Env and VecEnv with Gymnasium semantics.
//
//   reset(seed, options) -> obs, info
//   step(action)         -> obs, reward, terminated, truncated, info
//
// Actions are float32 in [-1, 1] per actuator (non-finite values are treated as 0
// and counted in info); the task maps them to PD targets or torques. info carries
// every reward term by name, the expert reward where the task has one, and the
// magnitude of the upright assist so results stay honest.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "engine/env/step_batch.h"

namespace grove::model { struct ModelSpec; }
namespace grove::sim { class World; }

namespace grove::env {

struct Info {
  std::vector<std::pair<std::string, float>> terms;  // per-term rewards of this step
  float expert_reward = 0.0f;     // task's expert reward (seed 000 C.2), 0 when none
  bool has_expert = false;
  float assist_magnitude = 0.0f;  // |virtual torque| of the upright assist this step (N m)
  bool diverged = false;          // the World diverged; the episode was ended
  int sanitized_actions = 0;      // non-finite action entries replaced by 0
};

struct StepResult {
  std::vector<float> obs;
  float reward = 0.0f;
  bool terminated = false;
  bool truncated = false;
  Info info;
};

struct ResetOptions {
  bool randomize = true;  // small random perturbation of the initial pose (seeded)
};

class Env {
 public:
  virtual ~Env() = default;
  virtual int obs_dim() const = 0;
  virtual int act_dim() const = 0;
  virtual std::vector<float> reset(uint64_t seed, const ResetOptions& options, Info* info) = 0;
  virtual StepResult step(const std::vector<float>& action) = 0;
  // For rendering, rewards and the planner.
  virtual const sim::World& world() const = 0;
  virtual sim::World& world() = 0;
  // Fills row `row` of a StepBatch with this env's current state.
  virtual void fill_batch_row(StepBatch& batch, int row) const = 0;
  // Everything that determines this env's future transitions (the World snapshot, RNG
  // state, episode counters, held controls, task state) as an opaque byte string.
  // load_state() on an env of the same kind, model and config continues bit-identically
  // (deterministic mode). load_state() throws std::runtime_error on a malformed blob or
  // one from a different env, leaving the env unchanged. The defaults throw: the env
  // is not resumable.
  virtual std::string save_state() const {
    throw std::runtime_error("this env does not support save_state()");
  }
  virtual void load_state(const std::string&) {
    throw std::runtime_error("this env does not support load_state()");
  }
};

// One transition of all N envs. Envs that end are reset automatically (Gymnasium
// vector-env semantics): obs is then the first observation of the new episode and
// final_obs holds the last observation of the old one.
struct VecStep {
  std::vector<float> obs;            // [n, obs_dim]
  std::vector<float> reward;         // [n]
  std::vector<uint8_t> terminated;   // [n]
  std::vector<uint8_t> truncated;    // [n]
  std::vector<float> final_obs;      // [n, obs_dim], valid where terminated|truncated
  std::vector<Info> info;            // [n]
};

}  // namespace grove::env
