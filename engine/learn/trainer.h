// Trainer: runs one Algorithm on a VecEnv on a background thread.
//
//   - Publishes an immutable TrainerStats snapshot after every iteration; any
//     thread may call stats() at any time (one atomic shared_ptr copy).
//   - Takes commands from a queue, applied between iterations in the order sent:
//     pause, resume, stop, set reward weights, swap reward program, checkpoint now.
//     Weight changes and reward swaps go through hooks the integrator wires to the
//     combined reward (the Trainer itself knows nothing about reward programs
//     beyond their source text, which it stores in checkpoints).
//   - Stop is clean: the running iteration finishes, a checkpoint is written, the
//     thread is joined.
//   - Writes, when run_dir is set: run_dir/metrics.csv, metrics.jsonl,
//     tensorboard/events.out.tfevents.*, checkpoints/{latest,latest.prev,best}.ckpt.
//     `best` is chosen by the smoothed mean episode return (seed 001 IV.C).
//
// Resume: construct a Trainer with a fresh Algorithm of the same name/config and a
// fresh VecEnv, call resume() before start(). With a deterministic VecEnv whose
// envs implement ResumableEnv, a resumed run reproduces the uninterrupted one
// exactly (same metrics). Call set_torch_deterministic(seed) (algorithm.h) before
// making the algorithm in deterministic mode: it pins LibTorch to one thread.
// Auto-reset episodes must then not depend on VecEnv-internal counters that the
// checkpoint cannot see (the envs' own generators should carry the sequence).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/learn/algorithm.h"

namespace grove::env { class VecEnv; }

namespace grove::learn {

class Communicator;

struct TrainerOptions {
  std::string run_dir;              // "" = no files at all (tests, previews)
  int64_t max_iterations = 0;       // stop after this many iterations (0 = no limit)
  int64_t max_env_steps = 0;        // stop after this many env steps (0 = no limit)
  int checkpoint_every = 10;        // iterations between `latest` checkpoints (0 = only on stop / command)
  double return_smoothing = 0.9;    // EMA factor of the smoothed return (0 = no smoothing)
  uint64_t seed = 1;                // VecEnv reset seed (Algorithm::start)
  bool write_metrics = true;        // metrics.csv / metrics.jsonl
  bool write_tensorboard = true;
  std::string project_hash;         // stored in checkpoints, checked on resume when non-empty
  std::string project_settings;     // the text the hash is of, stored in checkpoints
  // On a hash mismatch: given the checkpoint's project_settings, the settings that differ
  // ("sim.seed: 1 -> 2"). Empty means compatible (keys only added or removed, e.g. by a newer
  // schema) and the resume goes on. Unset: any mismatch refuses.
  std::function<std::vector<std::string>(const std::string& stored_settings)> project_differences;
  std::string reward_source;        // reward program source stored in checkpoints
  std::map<std::string, double> reward_weights;  // current weights, stored in checkpoints
  // Distributed training (null = one process). Every rank runs a Trainer; before the first
  // iteration rank 0 broadcasts its state (fresh or resumed: weights, optimiser, normaliser,
  // counters, reward weights and program) and the other ranks load it and restart their
  // episodes from rank seeds (distributed/dist_options.h). Only rank 0 should be given a
  // run_dir. Iteration statistics are reduced over all ranks before they are recorded.
  std::shared_ptr<Communicator> comm;
};

enum class TrainerState { Idle, Running, Paused, Finished, Stopped, Failed };
const char* to_string(TrainerState s);

// One immutable snapshot. `history` holds one entry per iteration (for plots);
// entries are shared between snapshots, so publishing stays cheap on long runs.
struct TrainerStats {
  TrainerState state = TrainerState::Idle;
  std::string algorithm;
  int64_t iteration = 0;
  int64_t env_steps = 0;
  double steps_per_second = 0;      // over the last iteration (collection + update)
  double mean_episode_return = 0;   // last iteration with finished episodes (NaN before)
  double smoothed_return = 0;       // EMA of the above (NaN before any episode)
  double best_smoothed_return = 0;  // NaN before any episode
  std::vector<std::pair<std::string, double>> components;  // mean per step, last iteration
  bool has_expert = false;
  double expert_reward = 0;
  double assist_magnitude = 0;
  double eta_seconds = -1;          // to max_iterations / max_env_steps; -1 = unknown
  double elapsed_seconds = 0;       // training wall time in this process
  IterationStats last;              // everything of the last iteration
  std::vector<std::shared_ptr<const IterationStats>> history;
  std::string last_checkpoint;      // path of the newest checkpoint written
  std::vector<std::string> messages;  // notable events (resume, rejected checkpoints, swaps)
  std::string error;                // set when state == Failed
  bool peer_failure = false;        // with Failed: a distributed collective failed (a rank stopped)
};

class Trainer {
 public:
  // Receives the new weights; runs on the trainer thread between iterations.
  using WeightsHook = std::function<void(const std::map<std::string, double>& weights)>;
  // Installs a new reward program; returns "" on success or the error text (the
  // old program stays). Runs on the trainer thread between iterations.
  using RewardSwapHook = std::function<std::string(const std::string& source)>;
  // Called on the trainer thread after each iteration's snapshot is published.
  using IterationHook = std::function<void(const TrainerStats& stats)>;

  Trainer(std::unique_ptr<Algorithm> algorithm, std::unique_ptr<env::VecEnv> env, TrainerOptions options);
  ~Trainer();  // stops (with a checkpoint) and joins if still running
  Trainer(const Trainer&) = delete;
  Trainer& operator=(const Trainer&) = delete;

  // Saves / restores the complete environment state (VecEnv counters, worlds, task
  // RNGs) for resume checkpoints. When set, it replaces the per-env ResumableEnv
  // path; the integrator wires it to whatever snapshot API the envs offer, so
  // learn/ needs no knowledge of them. Both run between iterations.
  using EnvSaveHook = std::function<std::string(env::VecEnv& env)>;
  using EnvLoadHook = std::function<void(env::VecEnv& env, const std::string& state)>;
  void set_env_state_hooks(EnvSaveHook save, EnvLoadHook load);

  void set_weights_hook(WeightsHook hook);
  void set_reward_swap_hook(RewardSwapHook hook);
  void set_iteration_hook(IterationHook hook);

  // Before start(): loads the newest good checkpoint of run_dir/checkpoints
  // (latest, else latest.prev, else best; each rejected file is reported with its
  // reason in stats().messages and *report). Restores the algorithm, the envs
  // (when they are ResumableEnv), counters, the smoothed/best returns, the reward
  // weights and program (through the hooks), and truncates the metrics logs to the
  // checkpoint's iteration. Returns false when there is nothing usable to resume
  // (then training starts fresh), throws std::runtime_error on a checkpoint of a
  // different algorithm / project.
  bool resume(std::string* report = nullptr);

  void start();                    // launches the background thread
  void pause();
  void resume_training();
  void stop();                     // finish the iteration, checkpoint, join
  void request_checkpoint();
  void set_reward_weights(const std::map<std::string, double>& weights);
  void swap_reward_program(const std::string& source);
  void wait();                     // join once the run ends by itself (limits) or stop()

  // Runs synchronously on the calling thread until a limit is reached (CLI, tests).
  void run_blocking();

  std::shared_ptr<const TrainerStats> stats() const;
  bool running() const;

  // Only while the trainer thread is not running.
  Algorithm& algorithm();
  env::VecEnv& env();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// For play / evaluation / reports: rebuilds the algorithm stored in a checkpoint
// file (name, config, dims from its meta; weights, normaliser... from its state),
// ready for act(). `meta_json`, when given, receives the checkpoint's meta as JSON
// text (iteration, env_steps, project_hash, smoothed returns...). Throws
// CheckpointError for a corrupt file, std::runtime_error for an unusable one.
std::unique_ptr<Algorithm> load_algorithm_from_checkpoint(const std::string& path, std::string* meta_json = nullptr);

}  // namespace grove::learn
