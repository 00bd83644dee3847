// grove bench learn: PPO throughput on humanoid15 (JSON on stdout).
//
//   PPO (humanoid net [400,200,100], seed 000 Table A3) on the hold task of
//   humanoid15 (30 Hz policy / 120 Hz physics), with 1 worker (deterministic
//   VecEnv, one LibTorch thread) and 2 workers (parallel VecEnv, two LibTorch
//   threads): collection throughput (env steps/s while stepping the envs and
//   running the policy) and update throughput (env steps of the rollout per second
//   of PPO update), after one warm-up iteration. Process CPU time is reported next
//   to wall time (CPU/wall near 1 per worker means the machine gave us the cores),
//   and /proc/loadavg before and after, because other work competes for the CPU.
//   Then the MPC numbers of `grove bench mpc` (rollouts/s, real-time factor).
//   --ranks N instead: distributed PPO of a project (bow by default), N ranks against one
//   process in the same run (bench_learn_ranks.h).
#include <CLI/CLI.hpp>

#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "app/bench/bench_learn_ranks.h"
#include "app/bench/bench_mpc.h"
#include "app/cli/commands.h"
#include "app/cli/process_info.h"
#include "engine/env/task_registry.h"
#include "engine/project/throughput.h"

namespace grove::cli {

namespace {

using nlohmann::ordered_json;

struct LearnArgs {
  int iterations = 10;  // 3 iterations of 8 envs were too short: collection scaling read 0.9-1.06x
  int envs = 16;
  int rollout_steps = 32;
  double mpc_seconds = 2.0;
  bool no_mpc = false;
  std::string model = "models/humanoid15.xml";
  std::string task = "hold";
  int ranks = 1;
  std::string project = "projects/bow_ppo.toml";
};

// The engine measures (project::measure_ppo_throughput assembles the VecEnv and PPO);
// this front end only turns the counts into rates.
ordered_json bench_ppo(const LearnArgs& a, int workers, int torch_threads) {
  project::PpoThroughputConfig c;
  c.model = a.model;
  c.task = a.task;
  c.envs = a.envs;
  c.workers = workers;
  c.torch_threads = torch_threads;
  c.rollout_steps = a.rollout_steps;
  c.iterations = a.iterations;
  const project::PpoThroughput r = project::measure_ppo_throughput(c);
  const double steps = (double)r.env_steps, collect = r.collect_seconds, update = r.update_seconds;
  const double wall = r.wall_seconds, cpu = r.cpu_seconds;
  ordered_json j;
  j["workers"] = workers;
  j["mode"] = workers == 1 ? "deterministic" : "parallel";
  j["torch_threads"] = workers == 1 ? 1 : torch_threads;
  j["num_envs"] = a.envs;
  j["rollout_steps"] = a.rollout_steps;
  j["iterations"] = a.iterations;
  j["env_steps"] = r.env_steps;
  j["collect_seconds"] = collect;
  j["update_seconds"] = update;
  j["collect_steps_per_s"] = collect > 0 ? steps / collect : 0.0;
  j["update_steps_per_s"] = update > 0 ? steps / update : 0.0;
  j["overall_steps_per_s"] = wall > 0 ? steps / wall : 0.0;
  j["wall_seconds"] = wall;
  j["cpu_seconds"] = cpu;
  j["cpu_per_wall"] = wall > 0 ? cpu / wall : 0.0;
  j["overall_steps_per_cpu_s"] = cpu > 0 ? steps / cpu : 0.0;
  return j;
}

void run(const LearnArgs& a) {
  ordered_json out;
  out["benchmark"] = "learn";
  const BlasInfo blas = loaded_blas();
  out["blas"] = blas.path;
  if (blas.reference) out["blas_warning"] = "reference BLAS: LibTorch runs ~15x slower; install libopenblas0-openmp";
  out["model"] = a.model;
  out["task"] = a.task;
  out["algorithm"] = "ppo";
  out["network"] = {400, 200, 100};
  out["loadavg_before"] = loadavg_text();
  ordered_json ppo = ordered_json::array();
  // 1 worker; 2 env workers with LibTorch on 2 and on 1 intra-op thread (the update's
  // minibatches are small, so a second thread may cost more than it gives).
  ppo.push_back(bench_ppo(a, 1, 1));
  ppo.push_back(bench_ppo(a, 2, 2));
  ppo.push_back(bench_ppo(a, 2, 1));
  out["ppo"] = ppo;
  auto ratio = [&](size_t i, const char* key) {
    const double base = ppo[0][key].get<double>();
    return base > 0 ? ppo[i][key].get<double>() / base : 0.0;
  };
  out["collect_speedup_2_workers"] = ratio(1, "collect_steps_per_s");
  out["overall_speedup_2_workers_torch_2"] = ratio(1, "overall_steps_per_s");
  out["overall_speedup_2_workers_torch_1"] = ratio(2, "overall_steps_per_s");
  if (!a.no_mpc) {
    // The PPO numbers are kept when the MPC half cannot run (e.g. no reward sandbox).
    try {
      out["mpc"] = bench_mpc(env::resolve_model_path(a.model), a.mpc_seconds);
    } catch (const std::exception& e) {
      out["mpc"] = {{"error", e.what()}};
    }
  }
  out["loadavg_after"] = loadavg_text();
  std::cout << out.dump(2) << std::endl;
}

}  // namespace

void add_bench_learn(CLI::App& bench) {
  auto a = std::make_shared<LearnArgs>();
  CLI::App* cmd = bench.add_subcommand(
      "learn", "PPO collection/update env steps/s on humanoid15 (1 and 2 workers) and MPC rollouts/s + real-time factor");
  cmd->add_option("--iterations", a->iterations, "timed PPO iterations per worker count (default 10)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--envs", a->envs, "envs in the VecEnv (default 16)")->check(CLI::PositiveNumber);
  cmd->add_option("--rollout-steps", a->rollout_steps, "PPO rollout steps per env (default 32)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--task", a->task, "humanoid15 task: hold (default) or skill-free tasks of the registry");
  cmd->add_option("--mpc-seconds", a->mpc_seconds, "simulated seconds of the MPC measurement (default 2)");
  cmd->add_flag("--no-mpc", a->no_mpc, "skip the MPC measurement");
  cmd->add_option("--ranks", a->ranks,
                  "distributed instead: `grove train --project` with N ranks on 127.0.0.1 (Gloo) against 1 process, "
                  "env steps/s of each from rank 0's metrics, the speedup (target >= 1.7 for 2 ranks)")
      ->check(CLI::Range(2, 64));
  cmd->add_option("--project", a->project, "--ranks: the project to train (default projects/bow_ppo.toml)");
  cmd->callback([a] {
    try {
      if (a->ranks > 1) {
        RanksBenchArgs r;
        r.project = a->project;
        r.ranks = a->ranks;
        r.iterations = a->iterations;
        std::cout << bench_learn_ranks(r).dump(2) << std::endl;
        return;
      }
      run(*a);
    } catch (const std::invalid_argument& e) {
      throw CliError(kBadInput, e.what());
    }
  });
}

}  // namespace grove::cli
