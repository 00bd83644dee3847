#include "engine/learn/trainer.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <filesystem>
#include <limits>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "engine/env/vec_env.h"
#include "engine/learn/checkpoint.h"
#include "engine/learn/distributed/communicator.h"
#include "engine/learn/distributed/iteration_stats_reduce.h"
#include "engine/learn/iteration_row.h"
#include "engine/learn/metrics_log.h"
#include "engine/learn/tensorboard_writer.h"

namespace grove::learn {
namespace fs = std::filesystem;

const char* to_string(TrainerState s) {
  switch (s) {
    case TrainerState::Idle: return "idle";
    case TrainerState::Running: return "running";
    case TrainerState::Paused: return "paused";
    case TrainerState::Finished: return "finished";
    case TrainerState::Stopped: return "stopped";
    case TrainerState::Failed: return "failed";
  }
  return "?";
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double wall_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

struct Command {
  enum Kind { Pause, Resume, Stop, Weights, Swap, Checkpoint } kind;
  std::map<std::string, double> weights;
  std::string source;
};

// Per-env state blobs, length-prefixed.
std::string pack(const std::vector<std::string>& parts) {
  std::string out;
  for (const auto& p : parts) {
    uint64_t n = p.size();
    out.append(reinterpret_cast<const char*>(&n), 8);
    out += p;
  }
  return out;
}
std::vector<std::string> unpack(const std::string& s) {
  std::vector<std::string> parts;
  size_t pos = 0;
  while (pos < s.size()) {
    if (s.size() - pos < 8) throw std::runtime_error("env state blob is malformed");
    uint64_t n;
    std::memcpy(&n, s.data() + pos, 8);
    pos += 8;
    if (s.size() - pos < n) throw std::runtime_error("env state blob is truncated");
    parts.push_back(s.substr(pos, n));
    pos += n;
  }
  return parts;
}

}  // namespace

struct Trainer::Impl {
  std::unique_ptr<Algorithm> algo;
  std::unique_ptr<env::VecEnv> env;
  TrainerOptions opt;
  WeightsHook weights_hook;
  RewardSwapHook swap_hook;
  IterationHook iteration_hook;
  EnvSaveHook env_save;
  EnvLoadHook env_load;

  std::mutex m;
  std::condition_variable cv;
  std::deque<Command> queue;
  std::thread thread;
  bool thread_running = false;

  mutable std::mutex stats_m;
  std::shared_ptr<const TrainerStats> published = std::make_shared<TrainerStats>();
  TrainerStats work;  // owned by the training thread

  bool algo_started = false;
  int64_t resumed_iteration = -1;
  int64_t last_checkpoint_iteration = -1;
  std::unique_ptr<MetricsLog> metrics;
  std::unique_ptr<TensorBoardWriter> tb;
  std::unique_ptr<CheckpointStore> store;
  double iteration_seconds_ema = 0;
  std::chrono::steady_clock::time_point started_at;
  double elapsed_before = 0;

  void publish() {
    auto snap = std::make_shared<const TrainerStats>(work);
    std::lock_guard<std::mutex> lock(stats_m);
    published = std::move(snap);
  }

  void message(const std::string& s) { work.messages.push_back(s); }

  CheckpointStore* checkpoints() {
    if (opt.run_dir.empty()) return nullptr;
    if (!store) store = std::make_unique<CheckpointStore>((fs::path(opt.run_dir) / "checkpoints").string());
    return store.get();
  }

  bool envs_resumable() {
    for (int i = 0; i < env->num_envs(); ++i)
      if (!dynamic_cast<ResumableEnv*>(&env->env(i))) return false;
    return env->num_envs() > 0;
  }

  Checkpoint make_checkpoint(const char* kind) {
    Checkpoint c;
    c.meta = {{"format", "grove-run-checkpoint"},
              {"version", 1},
              {"kind", kind},
              {"algorithm", algo->name()},
              {"config", algo->config_kv()},
              {"obs_dim", algo->obs_dim()},
              {"act_dim", algo->act_dim()},
              {"num_envs", env->num_envs()},
              {"iteration", algo->iterations()},
              {"env_steps", algo->env_steps()},
              {"seed", opt.seed},
              {"world_size", opt.comm ? opt.comm->world_size() : 1},
              {"project_hash", opt.project_hash},
              {"project_settings", opt.project_settings},
              {"smoothed_return", std::isfinite(work.smoothed_return) ? nlohmann::json(work.smoothed_return) : nlohmann::json(nullptr)},
              {"best_smoothed_return", std::isfinite(work.best_smoothed_return) ? nlohmann::json(work.best_smoothed_return) : nlohmann::json(nullptr)},
              {"reward_weights", opt.reward_weights},
              {"elapsed_seconds", work.elapsed_seconds},
              {"wall_time", wall_now()}};
    c.blobs["algorithm"] = algo->save_state();
    c.blobs["reward_program"] = opt.reward_source;
    if (env_save) {
      c.blobs["env_state_hook"] = env_save(*env);
    } else if (envs_resumable()) {
      std::vector<std::string> parts;
      for (int i = 0; i < env->num_envs(); ++i)
        parts.push_back(dynamic_cast<ResumableEnv&>(env->env(i)).save_env_state());
      c.blobs["env_state"] = pack(parts);
    }
    return c;
  }

  void write_latest() {
    CheckpointStore* s = checkpoints();
    if (!s) return;
    flush_best();
    if (algo->iterations() == last_checkpoint_iteration) return;
    work.last_checkpoint = s->save_latest(make_checkpoint("latest"));
    last_checkpoint_iteration = algo->iterations();
  }

  // The smoothed return improves on most early iterations, and writing `best` each time (a few
  // MB, fsynced and hashed) took ~10% of a PPO run. The best state is serialised in memory when
  // it happens and written with the next `latest` (checkpoint cadence, commands, stop).
  void write_best() {
    if (checkpoints()) pending_best = make_checkpoint("best");
  }
  void flush_best() {
    CheckpointStore* s = checkpoints();
    if (!s || !pending_best) return;
    s->save_best(*pending_best);
    pending_best.reset();
  }
  std::optional<Checkpoint> pending_best;

  void open_logs() {
    if (opt.run_dir.empty()) return;
    if (opt.write_metrics && !metrics) metrics = std::make_unique<MetricsLog>(opt.run_dir, resumed_iteration);
    if (opt.write_tensorboard && !tb)
      tb = std::make_unique<TensorBoardWriter>((fs::path(opt.run_dir) / "tensorboard").string());
  }

  void record(const IterationStats& s) {
    work.iteration = s.iteration;
    work.env_steps = s.env_steps;
    const double secs = s.collect_seconds + s.update_seconds;
    work.steps_per_second = secs > 0 ? s.steps_this_iteration / secs : 0;
    iteration_seconds_ema = iteration_seconds_ema == 0 ? secs : 0.8 * iteration_seconds_ema + 0.2 * secs;
    if (s.episodes_finished > 0 && std::isfinite(s.mean_episode_return)) {
      work.mean_episode_return = s.mean_episode_return;
      const double a = opt.return_smoothing;
      work.smoothed_return = std::isfinite(work.smoothed_return) ? a * work.smoothed_return + (1 - a) * s.mean_episode_return
                                                                 : s.mean_episode_return;
    }
    work.components = s.components;
    work.has_expert = s.has_expert;
    work.expert_reward = s.mean_expert_reward;
    work.assist_magnitude = s.mean_assist;
    work.last = s;
    work.history.push_back(std::make_shared<const IterationStats>(s));
    work.elapsed_seconds = elapsed_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - started_at).count();
    // ETA from whichever limit is set (the nearer one when both are).
    double eta = -1;
    if (opt.max_iterations > 0) eta = std::max<int64_t>(0, opt.max_iterations - s.iteration) * iteration_seconds_ema;
    if (opt.max_env_steps > 0 && work.steps_per_second > 0) {
      const double e2 = std::max<int64_t>(0, opt.max_env_steps - s.env_steps) / work.steps_per_second;
      eta = eta < 0 ? e2 : std::min(eta, e2);
    }
    work.eta_seconds = eta;
    if (metrics) metrics->append(make_row(s, work));
    if (tb) {
      MetricsRow r = make_row(s, work);
      tb->add_scalars(s.env_steps, r.values, r.wall_time);
    }
  }

  bool limits_reached() const {
    return (opt.max_iterations > 0 && algo->iterations() >= opt.max_iterations) ||
           (opt.max_env_steps > 0 && algo->env_steps() >= opt.max_env_steps);
  }

  void apply(const Command& c, bool* paused, bool* stop) {
    switch (c.kind) {
      case Command::Pause: *paused = true; break;
      case Command::Resume: *paused = false; break;
      case Command::Stop: *stop = true; break;
      case Command::Checkpoint:
        last_checkpoint_iteration = -1;  // force even at the same iteration
        write_latest();
        message("checkpoint written at iteration " + std::to_string(algo->iterations()));
        break;
      case Command::Weights:
        for (const auto& [k, v] : c.weights) opt.reward_weights[k] = v;
        if (weights_hook) weights_hook(opt.reward_weights);
        message("reward weights changed at iteration " + std::to_string(algo->iterations()));
        break;
      case Command::Swap: {
        std::string err = swap_hook ? swap_hook(c.source) : std::string();
        if (err.empty()) {
          opt.reward_source = c.source;
          message("reward program swapped at iteration " + std::to_string(algo->iterations()));
        } else {
          message("reward program swap rejected: " + err);
        }
        break;
      }
    }
  }

  // Applies queued commands; blocks while paused. Returns false on stop.
  bool process_commands() {
    bool paused = work.state == TrainerState::Paused, stop = false;
    for (;;) {
      std::deque<Command> batch;
      {
        std::unique_lock<std::mutex> lock(m);
        if (paused && queue.empty()) {
          if (work.state != TrainerState::Paused) {
            work.state = TrainerState::Paused;
            lock.unlock();
            publish();
            lock.lock();
          }
          cv.wait(lock, [&] { return !queue.empty(); });
        }
        batch.swap(queue);
      }
      for (const auto& c : batch) {
        apply(c, &paused, &stop);
        if (stop) return false;
      }
      if (!paused) work.state = TrainerState::Running;
      if (!batch.empty()) publish();
      if (!paused) return true;
    }
  }

  // Distributed: every rank continues from rank 0's state (see TrainerOptions::comm).
  void join_job() {
    Communicator& c = *opt.comm;
    std::string package;
    if (c.rank() == 0) {
      nlohmann::json meta = {{"iteration", algo->iterations()},
                             {"reward_weights", opt.reward_weights},
                             {"reward_source", opt.reward_source},
                             {"elapsed_seconds", elapsed_before}};
      package = pack({meta.dump(), algo->save_state()});
    }
    c.broadcast_bytes(&package, "initial state");
    if (c.rank() > 0) {
      const std::vector<std::string> parts = unpack(package);
      if (parts.size() != 2) throw DistributedError("rank " + std::to_string(c.rank()) + ": rank 0's state is malformed");
      const nlohmann::json meta = nlohmann::json::parse(parts[0]);
      algo->load_state(parts[1]);
      const int64_t it = meta.value("iteration", int64_t{0});
      algo->start(*env, rank_env_seed(opt.seed, c.rank(), env->num_envs(), c.world_size(), it));
      opt.reward_weights = meta.value("reward_weights", opt.reward_weights);
      if (weights_hook && !opt.reward_weights.empty()) weights_hook(opt.reward_weights);
      const std::string src = meta.value("reward_source", std::string());
      if (!src.empty() && src != opt.reward_source) {
        std::string err = swap_hook ? swap_hook(src) : std::string();
        if (!err.empty())
          throw DistributedError("rank " + std::to_string(c.rank()) + ": rank 0's reward program does not install: " + err);
        opt.reward_source = src;
      }
      elapsed_before = meta.value("elapsed_seconds", 0.0);
      if (it > 0) message("rank " + std::to_string(c.rank()) + ": continuing rank 0's state at iteration " + std::to_string(it) + " (episodes restart)");
    }
    algo->set_communicator(opt.comm.get());
  }

  void loop() {
    try {
      started_at = std::chrono::steady_clock::now();
      if (!algo_started) {
        algo->start(*env, opt.seed);
        algo_started = true;
      }
      if (opt.comm) join_job();
      open_logs();
      work.algorithm = algo->name();
      work.state = TrainerState::Running;
      publish();
      bool finished = false;
      for (;;) {
        if (!process_commands()) break;
        if (limits_reached()) {
          finished = true;
          break;
        }
        IterationStats s = algo->iterate(*env);
        if (opt.comm) reduce_iteration_stats(s, *opt.comm);
        record(s);
        if (std::isfinite(work.smoothed_return) &&
            (!std::isfinite(work.best_smoothed_return) || work.smoothed_return > work.best_smoothed_return)) {
          work.best_smoothed_return = work.smoothed_return;
          write_best();
        }
        if (opt.checkpoint_every > 0 && algo->iterations() % opt.checkpoint_every == 0) write_latest();
        publish();
        if (iteration_hook) iteration_hook(work);
      }
      write_latest();
      work.state = finished ? TrainerState::Finished : TrainerState::Stopped;
      publish();
    } catch (const std::exception& e) {
      work.state = TrainerState::Failed;
      work.error = e.what();
      work.peer_failure = dynamic_cast<const DistributedError*>(&e) != nullptr;
      try {
        flush_best();  // keep the best policy found before the failure
      } catch (const std::exception&) {
      }
      publish();
    }
  }

  void push(Command c) {
    {
      std::lock_guard<std::mutex> lock(m);
      queue.push_back(std::move(c));
    }
    cv.notify_all();
  }
};

Trainer::Trainer(std::unique_ptr<Algorithm> algorithm, std::unique_ptr<env::VecEnv> env, TrainerOptions options)
    : impl_(std::make_unique<Impl>()) {
  if (!algorithm || !env) throw std::invalid_argument("Trainer needs an algorithm and a VecEnv");
  impl_->algo = std::move(algorithm);
  impl_->env = std::move(env);
  impl_->opt = std::move(options);
  impl_->work.algorithm = impl_->algo->name();
  impl_->work.mean_episode_return = kNaN;
  impl_->work.smoothed_return = kNaN;
  impl_->work.best_smoothed_return = kNaN;
  impl_->publish();
}

Trainer::~Trainer() {
  if (impl_->thread.joinable()) stop();
}

void Trainer::set_env_state_hooks(EnvSaveHook save, EnvLoadHook load) {
  impl_->env_save = std::move(save);
  impl_->env_load = std::move(load);
}
void Trainer::set_weights_hook(WeightsHook hook) { impl_->weights_hook = std::move(hook); }
void Trainer::set_reward_swap_hook(RewardSwapHook hook) { impl_->swap_hook = std::move(hook); }
void Trainer::set_iteration_hook(IterationHook hook) { impl_->iteration_hook = std::move(hook); }

bool Trainer::resume(std::string* report) {
  Impl& I = *impl_;
  if (I.thread.joinable()) throw std::logic_error("Trainer::resume() while running");
  CheckpointStore* store = I.checkpoints();
  if (!store) return false;
  std::vector<std::string> why;
  auto loaded = store->load_latest(&why);
  std::string text;
  for (const auto& w : why) {
    I.message(w);
    text += w + "\n";
  }
  if (!loaded) {
    text += "no usable checkpoint in " + store->dir() + ": starting fresh\n";
    I.message("no usable checkpoint: starting fresh");
    if (report) *report = text;
    I.publish();
    return false;
  }
  const auto& meta = loaded->ckpt.meta;
  const std::string algo_name = meta.value("algorithm", "");
  if (algo_name != I.algo->name())
    throw std::runtime_error("checkpoint " + loaded->path + " is for algorithm '" + algo_name + "', this run uses '" +
                             I.algo->name() + "'");
  const std::string hash = meta.value("project_hash", "");
  if (!I.opt.project_hash.empty() && !hash.empty() && hash != I.opt.project_hash) {
    const std::string stored = meta.value("project_settings", "");
    if (!I.opt.project_differences || stored.empty())
      throw std::runtime_error("checkpoint " + loaded->path + " belongs to another project (hash " + hash + ", this " +
                               I.opt.project_hash + ")");
    const std::vector<std::string> diff = I.opt.project_differences(stored);
    if (!diff.empty()) {
      std::string list;
      for (const auto& d : diff) list += (list.empty() ? "" : "; ") + d;
      throw std::runtime_error("checkpoint " + loaded->path + " belongs to another project: " + list +
                               " (checkpoint -> this project)");
    }
  }
  const int ranks = meta.value("world_size", 1), now_ranks = I.opt.comm ? I.opt.comm->world_size() : 1;
  if (ranks != now_ranks)
    throw std::runtime_error("checkpoint " + loaded->path + " was written by a run of " + std::to_string(ranks) +
                             " rank(s); this run has " + std::to_string(now_ranks) +
                             ": resume with the same world size (--world-size " + std::to_string(ranks) + ")");
  // start() resets the envs (fixing the VecEnv size), load_state() overwrites the rest.
  I.algo->start(*I.env, I.opt.seed);
  I.algo_started = true;
  try {
    I.algo->load_state(loaded->ckpt.blobs.at("algorithm"));
  } catch (const std::exception& e) {
    throw std::runtime_error("checkpoint " + loaded->path + ": " + e.what());
  }
  auto env_blob = loaded->ckpt.blobs.find("env_state");
  auto hook_blob = loaded->ckpt.blobs.find("env_state_hook");
  if (hook_blob != loaded->ckpt.blobs.end() && I.env_load) {
    try {
      I.env_load(*I.env, hook_blob->second);
    } catch (const std::exception& e) {
      throw std::runtime_error("checkpoint " + loaded->path + ": env state does not restore: " + e.what());
    }
  } else if (env_blob != loaded->ckpt.blobs.end() && I.envs_resumable()) {
    auto parts = unpack(env_blob->second);
    if (static_cast<int>(parts.size()) != I.env->num_envs())
      throw std::runtime_error("checkpoint " + loaded->path + " holds " + std::to_string(parts.size()) +
                               " env states, the VecEnv has " + std::to_string(I.env->num_envs()) + " envs");
    for (int i = 0; i < I.env->num_envs(); ++i) dynamic_cast<ResumableEnv&>(I.env->env(i)).load_env_state(parts[i]);
  } else {
    I.message("envs could not be restored: episodes restart (resume is not bit-exact)");
  }
  auto num = [&](const char* k) { return meta.contains(k) && meta[k].is_number() ? meta[k].get<double>() : kNaN; };
  I.work.smoothed_return = num("smoothed_return");
  I.work.best_smoothed_return = num("best_smoothed_return");
  I.work.iteration = I.algo->iterations();
  I.work.env_steps = I.algo->env_steps();
  I.elapsed_before = meta.value("elapsed_seconds", 0.0);
  I.work.elapsed_seconds = I.elapsed_before;
  I.resumed_iteration = I.algo->iterations();
  I.last_checkpoint_iteration = I.algo->iterations();
  I.work.last_checkpoint = loaded->path;
  if (meta.contains("reward_weights") && meta["reward_weights"].is_object()) {
    I.opt.reward_weights = meta["reward_weights"].get<std::map<std::string, double>>();
    if (I.weights_hook && !I.opt.reward_weights.empty()) I.weights_hook(I.opt.reward_weights);
  }
  auto src = loaded->ckpt.blobs.find("reward_program");
  if (src != loaded->ckpt.blobs.end() && !src->second.empty()) {
    if (I.swap_hook) {
      std::string err = I.swap_hook(src->second);
      if (!err.empty()) throw std::runtime_error("checkpoint " + loaded->path + ": its reward program does not install: " + err);
    }
    I.opt.reward_source = src->second;
  }
  // Plot history up to the checkpoint, from the metrics log.
  if (!I.opt.run_dir.empty()) {
    for (const auto& r : MetricsLog::read_jsonl((fs::path(I.opt.run_dir) / "metrics.jsonl").string()))
      if (r.iteration <= I.resumed_iteration) I.work.history.push_back(std::make_shared<const IterationStats>(from_row(r)));
    if (!I.work.history.empty()) I.work.last = *I.work.history.back();
  }
  const std::string msg = "resumed from " + loaded->path + " at iteration " + std::to_string(I.resumed_iteration);
  I.message(msg);
  text += msg + "\n";
  if (report) *report = text;
  I.publish();
  return true;
}

void Trainer::start() {
  Impl& I = *impl_;
  if (I.thread.joinable()) throw std::logic_error("Trainer::start() twice");
  I.thread = std::thread([this] { impl_->loop(); });
}

void Trainer::run_blocking() {
  if (impl_->thread.joinable()) throw std::logic_error("Trainer::run_blocking() while running");
  impl_->loop();
}

void Trainer::pause() { impl_->push({Command::Pause, {}, {}}); }
void Trainer::resume_training() { impl_->push({Command::Resume, {}, {}}); }
void Trainer::request_checkpoint() { impl_->push({Command::Checkpoint, {}, {}}); }
void Trainer::set_reward_weights(const std::map<std::string, double>& w) { impl_->push({Command::Weights, w, {}}); }
void Trainer::swap_reward_program(const std::string& s) { impl_->push({Command::Swap, {}, s}); }

void Trainer::stop() {
  impl_->push({Command::Stop, {}, {}});
  wait();
}

void Trainer::wait() {
  if (impl_->thread.joinable()) impl_->thread.join();
}

std::shared_ptr<const TrainerStats> Trainer::stats() const {
  std::lock_guard<std::mutex> lock(impl_->stats_m);
  return impl_->published;
}

bool Trainer::running() const {
  auto s = stats();
  return impl_->thread.joinable() && (s->state == TrainerState::Running || s->state == TrainerState::Paused ||
                                      s->state == TrainerState::Idle);
}

Algorithm& Trainer::algorithm() { return *impl_->algo; }
env::VecEnv& Trainer::env() { return *impl_->env; }

std::unique_ptr<Algorithm> load_algorithm_from_checkpoint(const std::string& path, std::string* meta_json) {
  Checkpoint c = load_checkpoint_file(path);
  try {
    const auto& m = c.meta;
    KeyValues kv = m.at("config").get<KeyValues>();
    auto algo = make_algorithm(m.at("algorithm").get<std::string>(), kv, m.at("obs_dim").get<int>(),
                               m.at("act_dim").get<int>(), m.value("seed", uint64_t{1}));
    algo->load_state(c.blobs.at("algorithm"));
    if (meta_json) *meta_json = m.dump();
    return algo;
  } catch (const CheckpointError&) {
    throw;
  } catch (const std::exception& e) {
    throw std::runtime_error("checkpoint " + path + " cannot be loaded as a policy: " + e.what());
  }
}

}  // namespace grove::learn
