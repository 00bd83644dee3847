#include "engine/project/settings_check.h"

#include <cmath>
#include <cstdio>

#include "engine/project/solver_sections.h"

namespace grove::project {

namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

struct Checks {
  const std::function<void(const std::string&, const std::string&)>& bad;

  // lo < v <= hi (open below) or lo <= v <= hi.
  void in(const std::string& key, double v, double lo, double hi, bool open_lo = false) const {
    bool ok = std::isfinite(v) && (open_lo ? v > lo : v >= lo) && v <= hi;
    if (!ok)
      bad(key, num(v) + " is outside its range " + (open_lo ? "(" : "[") + num(lo) + ", " + num(hi) + "]");
  }
  void net(const std::string& key, const learn::NetworkConfig& n) const {
    if (n.hidden.empty() || n.hidden.size() > 16) bad(key + ".hidden", "must list 1 to 16 layer sizes");
    for (int h : n.hidden)
      if (h < 1 || h > 4096) bad(key + ".hidden", "layer size " + std::to_string(h) + " is outside [1, 4096]");
    if (n.activation != "elu" && n.activation != "relu" && n.activation != "tanh")
      bad(key + ".activation", "unknown activation '" + n.activation + "' (elu, relu, tanh)");
  }
  // A replay buffer of `capacity` transitions of a model with ~`width` floats per transition.
  void replay(const std::string& key, int capacity, double width) const {
    in(key, capacity, 1, 1e7);
    double bytes = (double)capacity * width * 4.0;
    if (bytes > kMaxPlannedBytes)
      bad(key, "a replay buffer of " + std::to_string(capacity) + " transitions needs about " +
                   num(bytes / (1 << 30)) + " GiB (limit " + num(kMaxPlannedBytes / (1 << 30)) + " GiB)");
  }
};

}  // namespace

void check_settings(const Project& p, const std::function<void(const std::string&, const std::string&)>& bad) {
  Checks c{bad};
  // Rates: at least one control step per second of episode and a physics step per control step.
  c.in("sim.control_hz", p.sim.control_hz, 1, 10000);
  c.in("task.episode_seconds", p.task.episode_seconds, 0, 3600, true);
  if (p.sim.control_hz > 0 && p.task.episode_seconds > 0 && p.sim.control_hz * p.task.episode_seconds < 1)
    bad("task.episode_seconds", "an episode must last at least one control step");
  c.in("sim.seed", (double)p.sim.seed, 0, 9007199254740992.0);

  const SolverSection& s = p.solver;
  c.in("solver.iterations", (double)s.iterations, 1, 1e7);
  c.in("solver.checkpoint_every", s.checkpoint_every, 1, 1e6);
  c.in("solver.eval_episodes", s.eval_episodes, 0, 10000);
  c.in("solver.mpc_seconds", s.mpc_seconds, 0, 3600);
  // The planner keeps one batch of every rollout's state per horizon step: rollouts x
  // ceil(horizon x control_hz) x ~1000 floats for a large character. Inside their own ranges,
  // 4096 rollouts over a 60 s horizon at 30 Hz reached 7.6 GB (issue #21): estimated here.
  const plan::PlannerConfig& mpc = s.mpc;
  if (mpc.rollouts > 0 && std::isfinite(mpc.horizon) && mpc.horizon > 0 && std::isfinite(p.sim.control_hz) &&
      p.sim.control_hz > 0) {
    const double steps = std::ceil(mpc.horizon * p.sim.control_hz);
    const double bytes = (double)mpc.rollouts * steps * 1000.0 * 4.0;
    if (bytes > kMaxPlannedBytes)
      bad("solver.mpc.rollouts", std::to_string(mpc.rollouts) + " rollouts over " + num(steps) +
                                     " horizon steps (solver.mpc.horizon x sim.control_hz) need about " +
                                     num(bytes / (1 << 30)) + " GiB (limit " + num(kMaxPlannedBytes / (1 << 30)) +
                                     " GiB)");
  }

  const learn::PpoConfig& ppo = s.ppo;
  c.in("solver.ppo.rollout_steps", ppo.rollout_steps, 1, 100000);
  c.in("solver.ppo.epochs", ppo.epochs, 1, 1000);
  c.in("solver.ppo.minibatches", ppo.minibatches, 1, 100000);
  if (ppo.minibatches > (double)ppo.rollout_steps * p.sim.num_envs)
    bad("solver.ppo.minibatches", "more minibatches than samples per iteration (rollout_steps x sim.num_envs)");
  c.in("solver.ppo.gamma", ppo.gamma, 0, 1, true);
  c.in("solver.ppo.gae_lambda", ppo.gae_lambda, 0, 1);
  c.in("solver.ppo.clip", ppo.clip, 0, 1, true);
  c.in("solver.ppo.learning_rate", ppo.learning_rate, 0, 1, true);
  c.in("solver.ppo.lr_min", ppo.lr_min, 0, 1, true);
  c.in("solver.ppo.lr_max", ppo.lr_max, 0, 1, true);
  if (ppo.lr_min > ppo.lr_max) bad("solver.ppo.lr_min", "is above solver.ppo.lr_max");
  c.in("solver.ppo.kl_threshold", ppo.kl_threshold, 0, 10, true);
  c.in("solver.ppo.value_coef", ppo.value_coef, 0, 1000);
  c.in("solver.ppo.entropy_coef", ppo.entropy_coef, 0, 1000);
  c.in("solver.ppo.max_grad_norm", ppo.max_grad_norm, 0, 1e6, true);
  c.in("solver.ppo.init_log_std", ppo.init_log_std, -20, 5);
  c.in("solver.ppo.obs_clip", ppo.obs_clip, 0, 1e6, true);
  c.net("solver.ppo.net", ppo.net);

  // Transition width estimate: two observations and an action of a large character (~1000
  // floats) plus reward and done; the real width is smaller for every shipped model.
  const double width = 2 * 1000.0 + 100.0 + 2.0;
  const learn::SacConfig& sac = s.sac;
  c.replay("solver.sac.replay_capacity", sac.replay_capacity, width);
  c.in("solver.sac.batch_size", sac.batch_size, 1, 65536);
  c.in("solver.sac.steps_per_iteration", sac.steps_per_iteration, 1, 1e6);
  c.in("solver.sac.updates_per_iteration", sac.updates_per_iteration, 0, 1e6);
  c.in("solver.sac.warmup_steps", sac.warmup_steps, 0, 1e8);
  c.in("solver.sac.gamma", sac.gamma, 0, 1, true);
  c.in("solver.sac.tau", sac.tau, 0, 1, true);
  c.in("solver.sac.actor_lr", sac.actor_lr, 0, 1, true);
  c.in("solver.sac.critic_lr", sac.critic_lr, 0, 1, true);
  c.in("solver.sac.alpha_lr", sac.alpha_lr, 0, 1, true);
  c.in("solver.sac.init_alpha", sac.init_alpha, 0, 1e3, true);
  c.in("solver.sac.obs_clip", sac.obs_clip, 0, 1e6, true);
  c.net("solver.sac.net", sac.net);

  const learn::DqnConfig& dqn = s.dqn;
  c.in("solver.dqn.bins", dqn.bins, 2, 101);
  c.replay("solver.dqn.replay_capacity", dqn.replay_capacity, width);
  c.in("solver.dqn.batch_size", dqn.batch_size, 1, 65536);
  c.in("solver.dqn.steps_per_iteration", dqn.steps_per_iteration, 1, 1e6);
  c.in("solver.dqn.updates_per_iteration", dqn.updates_per_iteration, 0, 1e6);
  c.in("solver.dqn.warmup_steps", dqn.warmup_steps, 0, 1e8);
  c.in("solver.dqn.gamma", dqn.gamma, 0, 1, true);
  c.in("solver.dqn.learning_rate", dqn.learning_rate, 0, 1, true);
  c.in("solver.dqn.epsilon_start", dqn.epsilon_start, 0, 1);
  c.in("solver.dqn.epsilon_end", dqn.epsilon_end, 0, 1);
  c.in("solver.dqn.epsilon_decay_steps", dqn.epsilon_decay_steps, 1, 1e9);
  c.in("solver.dqn.target_sync_steps", dqn.target_sync_steps, 1, 1e8);
  c.in("solver.dqn.max_grad_norm", dqn.max_grad_norm, 0, 1e6, true);
  c.net("solver.dqn.net", dqn.net);

  const reward::LlmConfig& llm = p.llm.config;
  c.in("llm.temperature", llm.temperature, 0, 2);
  c.in("llm.samples", llm.samples, 1, 64);
  c.in("llm.timeout_s", llm.timeout_s, 0, 3600, true);
  c.in("llm.rounds", llm.max_rounds, 1, 100);
  c.in("llm.max_tokens", llm.max_tokens, 1, 1000000);
  c.in("llm.max_retries", llm.max_retries, 0, 20);
}

}  // namespace grove::project
