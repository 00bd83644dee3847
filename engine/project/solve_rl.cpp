#include <chrono>
#include <cmath>

#include "engine/env/task_registry.h"
#include "engine/env/vec_env.h"
#include "engine/learn/sha256.h"
#include "engine/learn/trainer.h"
#include "engine/model/model_spec.h"
#include "engine/project/run_lock.h"
#include "engine/project/run_configs.h"
#include "engine/project/run_pipeline.h"
#include "engine/project/regeneration_driver.h"
#include "engine/project/settings_diff.h"
#include "engine/project/solvers.h"
#include "engine/reward/combined_reward.h"
#include "engine/reward/reward_inputs.h"
#include "engine/sim/world.h"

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

}  // namespace

void evaluate_policy(const Project& p, std::shared_ptr<const model::ModelSpec> spec, RunReward* reward,
                     learn::Algorithm& algo, int episodes_in, RunResult& result, RunObserver* observer) {
  env::TaskConfig tc = task_config(p, spec, reward ? std::shared_ptr<env::BatchReward>(reward->combined) : nullptr);
  std::unique_ptr<env::Env> e = env::make_task(tc);
  eval::SkillCheckModel info = skill_check_model(e->world().spec());
  int episodes = std::max(1, episodes_in > 0 ? episodes_in : p.solver.eval_episodes);
  int bodies = e->world().body_count();
  std::map<std::string, int> passed;
  std::vector<std::string> order;
  double return_sum = 0.0, length_sum = 0.0;
  result.checks.clear();
  for (int ep = 0; ep < episodes; ++ep) {
    env::Info info0;
    std::vector<float> obs = e->reset(static_cast<uint64_t>(p.sim.seed) + 100000 + ep, env::ResetOptions{}, &info0);
    std::vector<float> traj = e->world().body_states();
    std::vector<float> assist(tc.upright_assist ? 1 : 0, 0.0f);
    double ret = 0.0;
    int steps = 0;
    bool fell = false;
    NamedValues last_terms;
    for (int step = 0; step < tc.max_steps; ++step) {
      std::vector<float> act = algo.act(obs, 1, true);
      env::StepResult r = e->step(act);
      ret += r.reward;
      ++steps;
      std::vector<float> s = e->world().body_states();
      traj.insert(traj.end(), s.begin(), s.end());
      if (tc.upright_assist) assist.push_back(static_cast<float>(r.info.assist_magnitude));
      last_terms.clear();
      for (const auto& t : r.info.terms) last_terms.emplace_back(t.first, t.second);
      obs = std::move(r.obs);
      if (r.terminated) fell = true;
      if (r.terminated || r.truncated) break;
    }
    return_sum += ret;
    length_sum += steps;
    eval::TrajectoryView view{traj.data(), static_cast<int>(traj.size() / (bodies * 13)), bodies, 1.0 / p.sim.control_hz};
    auto checks = eval::run_skill_checks(p.task.instruction, p.task.name, info, view);
    if (p.task.name == "cartpole") {
      // Balance: the episode ran to its time limit without the pole falling or the cart leaving the rail.
      eval::SkillCheck c{"balance"};
      c.passed = !fell && steps >= tc.max_steps;
      c.value = steps / p.sim.control_hz;
      char d[160];
      std::snprintf(d, sizeof d, "pole up for %.2f s of %.2f s", steps / p.sim.control_hz, tc.max_steps / p.sim.control_hz);
      c.detail = d;
      checks.push_back(c);
    }
    for (const auto& c : checks) {
      if (!passed.count(c.name)) order.push_back(c.name);
      passed[c.name] += c.passed ? 1 : 0;
    }
    if (ep == 0) {
      result.trajectory = traj;
      result.assist_torque = assist;
      result.frames = view.frames;
      result.final_components = last_terms;
      result.checks = checks;
    }
    if (observer) observer->progress("eval", double(ep + 1) / episodes, "episode " + std::to_string(ep + 1));
  }
  // Over all evaluation episodes: the fraction that passed each check.
  for (auto& c : result.checks) {
    double frac = double(passed[c.name]) / episodes;
    c.detail += " [first episode]; passed in " + std::to_string(passed[c.name]) + "/" + std::to_string(episodes) +
                " evaluation episodes";
    c.value = frac;
    c.passed = frac >= 0.8;
  }
  result.body_names.clear();
  for (const auto& b : spec->bodies) result.body_names.push_back(b.name);
  result.frame_dt = 1.0 / p.sim.control_hz;
  result.sim_seconds = result.frames * result.frame_dt;
  result.solver_stats.emplace_back("eval_episodes", episodes);
  result.solver_stats.emplace_back("eval_mean_return", return_sum / episodes);
  result.solver_stats.emplace_back("eval_mean_length", length_sum / episodes);
}

void solve_rl(const Project& p, std::shared_ptr<const model::ModelSpec> spec, RunReward* reward,
              const SolveOptions& options, RunResult& result, RunObserver* observer) {
  env::TaskConfig tc = task_config(p, spec, reward ? std::shared_ptr<env::BatchReward>(reward->combined) : nullptr);
  env::VecEnvOptions vo;
  vo.num_envs = p.sim.num_envs;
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
  to.max_iterations = options.iterations > 0 ? options.iterations : p.solver.iterations;
  to.checkpoint_every = p.solver.checkpoint_every;
  to.seed = static_cast<uint64_t>(p.sim.seed);
  to.project_settings = training_settings(p);
  to.project_hash = learn::sha256_hex(to.project_settings);
  to.project_differences = [now = to.project_settings](const std::string& stored) {
    return settings_differences(stored, now);
  };
  if (reward) to.reward_source = reward->source;
  to.reward_weights = {{"language", p.reward.w_language}, {"vision", p.reward.w_vision},
                       {"task", p.reward.w_task}, {"assist", p.reward.w_assist},
                       {"posture", p.reward.w_posture}};
  learn::Trainer trainer(std::move(algo), std::move(vec), to);
  // Exact resume: the VecEnv's complete state (worlds, task RNGs, episode counters,
  // autoreset seeds) travels in every checkpoint.
  trainer.set_env_state_hooks([](env::VecEnv& e) { return e.save_state(); },
                              [](env::VecEnv& e, const std::string& s) { e.load_state(s); });
  if (reward && reward->combined) {
    std::shared_ptr<reward::CombinedReward> combined = reward->combined;
    trainer.set_weights_hook([combined](const std::map<std::string, double>& w) {
      reward::RewardWeights rw = combined->weights();
      if (w.count("language")) rw.language = w.at("language");
      if (w.count("vision")) rw.vision = w.at("vision");
      if (w.count("task")) rw.task = w.at("task");
      if (w.count("assist")) rw.assist = w.at("assist");
      if (w.count("posture")) rw.posture = w.at("posture");
      combined->set_weights(rw);
    });
  }
  // Seed 000 C.1: with a vision scorer, a falling R_V makes the author write a new
  // program, swapped in between iterations.
  std::unique_ptr<RegenerationDriver> regen;
  if (reward && reward->vision && p.reward.regenerate) {
    regen = std::make_unique<RegenerationDriver>(p, *spec, options.run_dir, reward);
    trainer.set_reward_swap_hook([&regen](const std::string& source) { return regen->install(source); });
  }
  int64_t total = to.max_iterations;
  trainer.set_iteration_hook([observer, total, &regen, &trainer](const learn::TrainerStats& s) {
    if (regen) {
      std::string source = regen->after_iteration();
      if (!source.empty()) trainer.swap_reward_program(source);
    }
    if (!observer) return;
    char detail[160];
    std::snprintf(detail, sizeof detail, "it %lld/%lld return %.3f %.0f steps/s", static_cast<long long>(s.iteration),
                  static_cast<long long>(total), s.mean_episode_return, s.steps_per_second);
    observer->progress("train", double(s.iteration) / double(total), detail);
  });
  if (options.resume) {
    std::string report;
    bool resumed = trainer.resume(&report);
    result.messages.push_back(resumed ? "resumed: " + report : "nothing to resume, starting fresh: " + report);
    // A fresh start never overwrites the metrics of the run that was there.
    if (!resumed && !options.run_dir.empty())
      for (const std::string& k : keep_earlier_metrics(options.run_dir))
        result.messages.push_back("kept the earlier metrics as " + k);
  }
  auto t0 = std::chrono::steady_clock::now();
  trainer.run_blocking();
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::shared_ptr<const learn::TrainerStats> stats = trainer.stats();
  if (stats->state == learn::TrainerState::Failed) throw ProjectError("training failed: " + stats->error);
  for (const auto& m : stats->messages) result.messages.push_back(m);
  if (regen)
    for (const auto& m : regen->messages()) result.messages.push_back(m);
  if (reward && reward->version > 1) {
    result.reward_versions = reward->version;
    result.reward_source = reward->source;
    result.reward_provenance = reward->provenance;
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
  evaluate_policy(p, spec, reward, trainer.algorithm(), 0, result, observer);
}

}  // namespace grove::project
