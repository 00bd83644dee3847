#include <chrono>
#include <cmath>

#include "engine/model/body_state.h"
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
#include "engine/project/training.h"
#include "engine/project/policy_player.h"
#include "engine/reward/combined_reward.h"
#include "engine/reward/program/reward_inputs.h"
#include "engine/sim/world.h"

namespace grove::project {

void evaluate_policy(const Project& p, std::shared_ptr<const model::ModelSpec> spec, RunReward* reward,
                     learn::Algorithm& algo, int episodes_in, RunResult& result, RunObserver* observer) {
  // The play loop every front end uses (policy_player.h); the algorithm is the caller's.
  std::shared_ptr<RunReward> shared_reward(reward, [](RunReward*) {});
  PolicyPlayer player(p, spec, reward ? shared_reward : nullptr,
                      std::shared_ptr<learn::Algorithm>(&algo, [](learn::Algorithm*) {}));
  const env::TaskConfig& tc = player.task();
  eval::SkillCheckModel info = skill_check_model(*spec);
  int episodes = std::max(1, episodes_in > 0 ? episodes_in : p.solver.eval_episodes);
  int bodies = static_cast<int>(spec->bodies.size());
  std::map<std::string, int> passed;
  std::vector<std::string> order;
  double return_sum = 0.0, length_sum = 0.0;
  result.checks.clear();
  for (int ep = 0; ep < episodes; ++ep) {
    player.reset(static_cast<uint64_t>(p.sim.seed) + 100000 + ep);
    std::vector<float> traj = player.body_states();
    std::vector<float> assist(tc.upright_assist ? 1 : 0, 0.0f);
    double ret = 0.0;
    int steps = 0;
    bool fell = false;
    NamedValues last_terms;
    for (int step = 0; step < tc.max_steps; ++step) {
      env::StepResult r = player.step();
      ret += r.reward;
      ++steps;
      std::vector<float> s = player.body_states();
      traj.insert(traj.end(), s.begin(), s.end());
      if (tc.upright_assist) assist.push_back(static_cast<float>(r.info.assist_magnitude));
      last_terms.clear();
      for (const auto& t : r.info.terms) last_terms.emplace_back(t.first, t.second);
      if (r.terminated) fell = true;
      if (r.terminated || r.truncated) break;
    }
    return_sum += ret;
    length_sum += steps;
    eval::TrajectoryView view{traj.data(), static_cast<int>(traj.size() / (bodies * model::kBodyStateWidth)), bodies, 1.0 / p.sim.control_hz};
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
  // The run's reward is the caller's: the Training shares it without owning it.
  std::shared_ptr<RunReward> shared(reward, [](RunReward*) {});
  TrainingOptions to;
  to.run_dir = options.run_dir;
  to.resume = options.resume;
  to.iterations = options.iterations;
  to.dist = options.dist;
  Training training(p, spec, reward ? shared : nullptr, to, observer);
  if (options.resume) training.resume(result);
  training.run_blocking();
  training.collect(result);
  evaluate_policy(p, spec, reward, training.algorithm(), 0, result, observer);
}

}  // namespace grove::project
