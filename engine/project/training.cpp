#include "engine/project/training.h"

#include <chrono>
#include <cstdio>

#include "engine/env/task_registry.h"
#include "engine/env/vec_env.h"
#include "engine/env/weighted_reward.h"
#include "engine/learn/distributed/communicator.h"
#include "engine/learn/sha256.h"
#include "engine/learn/trainer.h"
#include "engine/model/model_spec.h"
#include "engine/project/regeneration_driver.h"
#include "engine/project/run_configs.h"
#include "engine/project/run_folder.h"
#include "engine/project/run_lock.h"
#include "engine/project/settings_diff.h"
#include "engine/reward/combined_reward.h"
#include "engine/reward/program/reward_inputs.h"
#include "engine/reward/program/reward_program.h"

namespace grove::project {

namespace {

// What a resume must agree on: everything that shapes the training trajectory. Names, the
// output folder and videos, the budget, checkpoint cadence, evaluation and the LLM endpoint
// (the reward source itself is in the checkpoint) may change between the run and its resume.
std::string training_settings(const Project& p) {
  Project h = p;
  h.name.clear();
  h.description.clear();
  h.output = OutputSection{};
  h.llm = LlmSection{};
  h.solver.iterations = 0;
  h.solver.checkpoint_every = 0;
  h.solver.eval_episodes = 0;
  return to_toml(h);
}

learn::KeyValues algorithm_config(const Project& p) {
  const std::string& n = p.solver.name;
  if (n == "ppo") return learn::to_kv(p.solver.ppo);
  if (n == "sac") return learn::to_kv(p.solver.sac);
  return learn::to_kv(p.solver.dqn);
}

const char* const kCombinedTerms[] = {"language", "vision", "task", "assist", "posture"};

}  // namespace

void check_distributed(const Project& p, const learn::DistOptions& dist) {
  if (!dist.distributed()) return;
  if (p.solver.name != "ppo")
    throw ProjectError(p.file + ": solver.name = \"" + p.solver.name +
                       "\": distributed training (world size > 1) is implemented for ppo only");
  if (p.sim.num_envs % dist.world_size != 0)
    throw ProjectError(p.file + ": sim.num_envs = " + std::to_string(p.sim.num_envs) +
                       " is not divisible by the world size " + std::to_string(dist.world_size) +
                       " (distributed, sim.num_envs is the total over all ranks)");
}

std::map<std::string, double> training_weights(const Project& p) {
  std::map<std::string, double> w = {{"language", p.reward.w_language}, {"vision", p.reward.w_vision},
                                     {"task", p.reward.w_task},         {"assist", p.reward.w_assist},
                                     {"posture", p.reward.w_posture}};
  for (const auto& [name, v] : p.reward.component_weights) w["language/" + name] = v;
  return w;
}

Training::Training(const Project& p, std::shared_ptr<const model::ModelSpec> spec, std::shared_ptr<RunReward> reward,
                   const TrainingOptions& options, RunObserver* observer)
    : project_(p), spec_(std::move(spec)), reward_(std::move(reward)), options_(options), observer_(observer) {
  env::TaskConfig tc = task_config(p, spec_, reward_ ? std::shared_ptr<env::BatchReward>(reward_->combined) : nullptr);
  const learn::DistOptions& dist = options.dist;
  check_distributed(p, dist);
  env::VecEnvOptions vo;
  vo.num_envs = p.sim.num_envs / std::max(1, dist.world_size);
  vo.workers = p.sim.workers;
  vo.deterministic = p.sim.deterministic;
  auto vec = std::make_unique<env::VecEnv>([tc](int) { return env::make_task(tc); }, vo);
  if (p.sim.deterministic) learn::set_torch_deterministic(static_cast<uint64_t>(p.sim.seed));
  else learn::set_torch_threads(std::max(1, p.sim.workers));
  std::unique_ptr<learn::Algorithm> algo;
  try {
    algo = learn::make_algorithm(p.solver.name, algorithm_config(p), vec->obs_dim(), vec->act_dim(),
                                 static_cast<uint64_t>(p.sim.seed));
  } catch (const std::invalid_argument& e) {
    throw ProjectError(p.file + ": solver." + p.solver.name + ": " + e.what());
  }
  learn::TrainerOptions to;
  to.run_dir = options.run_dir;
  to.max_iterations = options.iterations > 0 ? options.iterations : options.iterations < 0 ? 0 : p.solver.iterations;
  target_ = to.max_iterations;
  to.checkpoint_every = p.solver.checkpoint_every;
  to.seed = static_cast<uint64_t>(p.sim.seed);
  to.project_settings = training_settings(p);
  to.project_hash = learn::sha256_hex(to.project_settings);
  to.project_differences = [now = to.project_settings](const std::string& stored) {
    return settings_differences(stored, now);
  };
  if (reward_) to.reward_source = reward_->source;
  to.reward_weights = training_weights(p);
  if (dist.distributed()) {
    try {
      to.comm = learn::connect_gloo(dist);
    } catch (const std::invalid_argument& e) {
      throw ProjectError(std::string("distributed training: ") + e.what());
    } catch (const learn::DistributedError& e) {
      throw ResourceUnavailable(e.what());
    }
  }
  trainer_ = std::make_unique<learn::Trainer>(std::move(algo), std::move(vec), to);
  // Exact resume: the VecEnv's complete state (worlds, task RNGs, episode counters,
  // autoreset seeds) travels in every checkpoint.
  trainer_->set_env_state_hooks([](env::VecEnv& e) { return e.save_state(); },
                                [](env::VecEnv& e, const std::string& s) { e.load_state(s); });
  if (reward_ && reward_->combined) {
    std::shared_ptr<reward::CombinedReward> combined = reward_->combined;
    std::shared_ptr<env::WeightedReward> weighted = reward_->weighted;
    trainer_->set_weights_hook([combined, weighted](const std::map<std::string, double>& w) {
      reward::RewardWeights rw = combined->weights();
      double* slot[] = {&rw.language, &rw.vision, &rw.task, &rw.assist, &rw.posture};
      for (int i = 0; i < 5; ++i)
        if (w.count(kCombinedTerms[i])) *slot[i] = w.at(kCombinedTerms[i]);
      combined->set_weights(rw);
      std::map<std::string, double> components;
      for (const auto& [k, v] : w)
        if (k.rfind("language/", 0) == 0) components[k.substr(9)] = v;
      if (weighted && !components.empty()) weighted->set_weights(components);
    });
  }
  // Seed 000 C.1: with a vision scorer, a falling R_V makes the author write a new
  // program, swapped in between iterations. Without it, a swap (the studio's editor)
  // compiles the new source here.
  if (reward_ && reward_->vision && p.reward.regenerate) {
    regen_ = std::make_unique<RegenerationDriver>(p, *spec_, options.run_dir, reward_.get());
    trainer_->set_reward_swap_hook([this](const std::string& source) { return regen_->install(source); });
  } else if (reward_) {
    trainer_->set_reward_swap_hook([this](const std::string& source) -> std::string {
      try {
        RunReward& r = *reward_;
        r.program = std::shared_ptr<reward::RewardProgram>(
            reward::RewardProgram::create_for(swap_author_, source, reward::reward_model_info(*spec_)));
        r.source = source;
        r.author = swap_author_;
        r.provenance = "swapped in during training";
        ++r.version;
        install_language_program(r);
        if (!options_.run_dir.empty()) save_reward_version(r, options_.run_dir);
      } catch (const std::exception& e) {
        return e.what();
      }
      return "";
    });
  }
  int64_t total = to.max_iterations;
  trainer_->set_iteration_hook([this, total](const learn::TrainerStats& s) {
    if (regen_) {
      std::string source = regen_->after_iteration();
      if (!source.empty()) trainer_->swap_reward_program(source);
    }
    if (!observer_) return;
    char detail[160];
    std::snprintf(detail, sizeof detail, "it %lld/%lld return %.3f %.0f steps/s", static_cast<long long>(s.iteration),
                  static_cast<long long>(total), s.mean_episode_return, s.steps_per_second);
    observer_->progress("train", total > 0 ? double(s.iteration) / double(total) : 0.0, detail);
  });
}

Training::~Training() {
  if (trainer_ && trainer_->running()) trainer_->stop();
}

void Training::resume(RunResult& result) {
  std::string report;
  bool resumed = trainer_->resume(&report);
  result.messages.push_back(resumed ? "resumed: " + report : "nothing to resume, starting fresh: " + report);
  // A fresh start never overwrites the metrics of the run that was there.
  if (!resumed && !options_.run_dir.empty())
    for (const std::string& k : keep_earlier_metrics(options_.run_dir))
      result.messages.push_back("kept the earlier metrics as " + k);
}

void Training::run_blocking() {
  auto t0 = std::chrono::steady_clock::now();
  trainer_->run_blocking();
  wall_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::shared_ptr<const learn::TrainerStats> s = trainer_->stats();
  if (s->state == learn::TrainerState::Failed && s->peer_failure) throw ResourceUnavailable("training failed: " + s->error);
  if (s->state == learn::TrainerState::Failed) throw ProjectError("training failed: " + s->error);
}

void Training::start() { trainer_->start(); }
void Training::pause() { trainer_->pause(); }
void Training::resume_training() { trainer_->resume_training(); }
void Training::stop(bool checkpoint) {
  if (!trainer_->running()) return;
  if (checkpoint) trainer_->request_checkpoint();
  trainer_->stop();
}
void Training::wait() { trainer_->wait(); }
bool Training::running() const { return trainer_->running(); }
std::shared_ptr<const learn::TrainerStats> Training::stats() const { return trainer_->stats(); }
void Training::set_weights(const std::map<std::string, double>& w) { trainer_->set_reward_weights(w); }
learn::Algorithm& Training::algorithm() { return trainer_->algorithm(); }

void Training::swap_program(const std::string& source, const std::string& author) {
  // Read by the swap hook on the trainer thread after this command is queued; one program
  // swap at a time is what the studio sends.
  swap_author_ = author == "offline" ? "offline" : "untrusted";
  trainer_->swap_reward_program(source);
}

void Training::collect(RunResult& result) const {
  result.wall_seconds = wall_seconds_;
  std::shared_ptr<const learn::TrainerStats> stats = trainer_->stats();
  for (const auto& m : stats->messages) result.messages.push_back(m);
  if (regen_)
    for (const auto& m : regen_->messages()) result.messages.push_back(m);
  if (reward_ && reward_->version > 1) {
    result.reward_versions = reward_->version;
    result.reward_source = reward_->source;
    result.reward_provenance = reward_->provenance;
  }
  result.curve_x = "iteration";
  for (const auto& h : stats->history) {
    CurvePoint c;
    c.x = static_cast<double>(h->iteration);
    c.env_steps = h->env_steps;
    c.value = h->mean_episode_return;
    c.components = h->components;
    c.has_expert = h->has_expert;
    c.expert = h->mean_expert_reward;
    result.curve.push_back(std::move(c));
  }
  result.env_steps = stats->env_steps;
  result.solver_stats = {{"iterations", static_cast<double>(stats->iteration)},
                         {"env_steps", static_cast<double>(stats->env_steps)},
                         {"steps_per_second", stats->steps_per_second},
                         {"best_smoothed_return", stats->best_smoothed_return},
                         {"mean_assist_nm", stats->assist_magnitude}};
}

}  // namespace grove::project
