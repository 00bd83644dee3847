// run_project: a project end to end, headless — the engine half of `grove run`.
//
//   1. load and validate the model; create the run folder (copy of the project)
//   2. skill task: author the reward (offline or LLM, or read reward.program),
//      validate it in the sandbox, save it as reward/program_v1.py
//   3. solve: mpc (sampling planner, instant) or ppo | sac | dqn (Trainer with
//      resume checkpoints, metrics.csv/jsonl, TensorBoard events)
//   4. evaluate: skill checks on the result trajectory, expert reward distance
//   5. write result/states.csv (the result trajectory) and metrics for mpc runs
// Media (videos in both styles, plots) and report.md/json are written after it by
// app/cli/run_media.h and run_report.h, because engine/ never draws.
#pragma once

#include <string>

namespace grove::model { struct ModelSpec; }

#include "engine/eval/skill_checks.h"
#include "engine/learn/distributed/dist_options.h"
#include "engine/project/project_file.h"
#include "engine/project/reward_setup.h"
#include "engine/project/run_observer.h"
#include "engine/project/run_result.h"

namespace grove::project {

struct RunOptions {
  std::string runs_root;      // overrides output.dir when non-empty
  std::string run_dir;        // use this existing folder (resume / play) instead of a new one
  bool resume = false;        // rl: continue from run_dir/checkpoints
  int64_t iterations = 0;     // overrides solver.iterations when > 0
  double seconds = 0.0;       // overrides the mpc simulated time when > 0
  std::string solver;         // overrides solver.name when non-empty
  learn::DistOptions dist;    // rl: distributed rank (run_project is rank 0's; see train_rank)
};

// Throws ProjectError (bad project, refused instruction, failed solver) with a
// message naming what was wrong.
RunResult run_project(const Project& project, const RunOptions& options, RunObserver* observer = nullptr);

// A rank > 0 of a distributed run (options.dist): trains in step with rank 0 and writes
// nothing (rank 0 owns the run folder, its checkpoints, metrics and report). Returns
// the iterations and env steps of the job in solver_stats. Throws like run_project
// (ResourceUnavailable when a rank stopped).
RunResult train_rank(const Project& project, const RunOptions& options, RunObserver* observer = nullptr);

// Wraps reward.combined so the instruction's expert reward (bow: the torso-thigh
// angle score) is logged as its "task" term, as run_project does. Returns false
// (reward unchanged) when the instruction has no expert for this model.
bool attach_expert_reward(const Project& project, const model::ModelSpec& spec, RunReward& reward);

// What the skill checks need to know of a model (names, rest pose, head height).
eval::SkillCheckModel skill_check_model(const model::ModelSpec& spec);

// Naturalness figures of result.trajectory (with result.assist_torque when recorded) into
// result.naturalness; run_project calls it for every solver, `grove play` for its episode.
void evaluate_naturalness(const Project& project, const model::ModelSpec& spec, RunResult& result);

}  // namespace grove::project
