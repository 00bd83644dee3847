// The solvers a run can use, behind one call each. Both fill the RunResult's
// trajectory, curves and final components; the pipeline does the rest.
//   mpc: predictive-sampling MPC (plan/preview.h) from the defined pose for
//        solver.mpc_seconds (or task.episode_seconds) of simulated time.
//   ppo | sac | dqn: a Trainer (learn/trainer.h) on a VecEnv of the task for
//        solver.iterations, then evaluation episodes with the deterministic policy.
#pragma once

#include <memory>
#include <string>

#include "engine/learn/distributed/dist_options.h"
#include "engine/project/project_file.h"
#include "engine/project/reward_setup.h"
#include "engine/project/run_observer.h"
#include "engine/project/run_result.h"

namespace grove::model { struct ModelSpec; }
namespace grove::learn { class Algorithm; }

namespace grove::project {

struct SolveOptions {
  std::string run_dir;       // "" = write nothing (tests)
  bool resume = false;       // rl: continue from run_dir/checkpoints
  int64_t iterations = 0;    // rl: override solver.iterations when > 0
  double seconds = 0.0;      // mpc: override the simulated time when > 0
  learn::DistOptions dist;   // rl: this process's rank of a distributed run (ppo)
};

void solve_mpc(const Project& project, std::shared_ptr<const model::ModelSpec> spec, RunReward* reward,
               const SolveOptions& options, RunResult& result, RunObserver* observer);
void solve_rl(const Project& project, std::shared_ptr<const model::ModelSpec> spec, RunReward* reward,
              const SolveOptions& options, RunResult& result, RunObserver* observer);

// Evaluation of a trained policy (used by solve_rl after training and by
// `grove play`): `episodes` episodes (<= 0: solver.eval_episodes) of the project's
// task with deterministic actions, reset seeds sim.seed + 100000 + episode. Fills
// result.trajectory / frames / frame_dt / body_names / sim_seconds from the first
// episode, final_components from its last step, and result.checks with the
// fraction of episodes that passed each skill check (passed when >= 80%); the
// cartpole task gets a "balance" check (the pole stayed up for the whole episode).
// Adds eval_episodes, eval_mean_return and eval_mean_length to solver_stats.
void evaluate_policy(const Project& project, std::shared_ptr<const model::ModelSpec> spec, RunReward* reward,
                     learn::Algorithm& algorithm, int episodes, RunResult& result, RunObserver* observer);

}  // namespace grove::project
