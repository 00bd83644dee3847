#include "engine/project/run_pipeline.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "engine/model/body_state.h"
#include "engine/eval/assist_check.h"
#include "engine/eval/naturalness.h"
#include "engine/eval/reward_distance.h"
#include "engine/eval/skill_checks.h"
#include "engine/model/kinematics.h"
#include "engine/model/model_loader.h"
#include "engine/project/run_lock.h"
#include "engine/project/reward_setup.h"
#include "engine/project/run_folder.h"
#include "engine/project/solvers.h"
#include "engine/project/training.h"
#include "engine/reward/combined_reward.h"
#include "engine/reward/expert_rewards.h"
#include "engine/reward/program/reward_inputs.h"
#include "engine/reward/program/reward_program.h"
#include "engine/sim/state_csv.h"

namespace grove::project {

namespace fs = std::filesystem;

namespace {

std::shared_ptr<const model::ModelSpec> load_spec(const Project& p) {
  model::LoadOptions o;
  o.strict = p.model.strict;
  try {
    return std::make_shared<const model::ModelSpec>(model::load_model(p.resolve(p.model.path), o));
  } catch (const model::ModelError& e) {
    throw ProjectError(p.file + ": model.path: " + e.what());
  }
}

// The task's expert reward, as the combined reward's "task" term, so it is logged
// every step next to the components (seed 000 C.2: tracked independently of the
// reward that is trained on; its weight stays reward.w_task, 0 by default).
bool attach_expert(const Project& p, const model::ModelSpec& spec, RunReward& r) {
  std::string lower = p.task.instruction;
  for (auto& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower.find("bow") == std::string::npos) return false;
  try {
    std::shared_ptr<env::BatchReward> expert = reward::make_humanoid_bow_expert(reward::reward_model_info(spec));
    r.combined->set_task(expert);
    return true;
  } catch (const std::invalid_argument&) {
    return false;  // not a humanoid: no expert for this instruction
  }
}

void write_trajectory(const RunResult& r, const std::string& run_dir) {
  std::string path = RunFolder(run_dir).result_states();
  fs::create_directories(fs::path(path).parent_path());
  sim::StateCsvWriter w(path + ".tmp", r.body_names);
  size_t stride = r.body_names.size() * model::kBodyStateWidth;
  for (int f = 0; f < r.frames; ++f) w.write(f, f * r.frame_dt, r.trajectory.data() + f * stride);
  w.close();
  fs::rename(path + ".tmp", path);
}

// For mpc runs the curve is per control step; keep it as a CSV like training metrics.
void write_mpc_metrics(const RunResult& r, const std::string& run_dir) {
  std::string path = RunFolder(run_dir).metrics_csv();
  std::ofstream out(path + ".tmp");
  out << "time_s,reward";
  if (!r.curve.empty())
    for (const auto& c : r.curve.front().components) out << "," << c.first;
  out << "\n";
  for (const auto& p : r.curve) {
    out << p.x << "," << p.value;
    for (const auto& c : p.components) out << "," << c.second;
    out << "\n";
  }
  out.close();
  fs::rename(path + ".tmp", path);
}

void expert_distance(RunResult& r, bool task_term_is_expert) {
  // ant_forward: env's expert reward (forward speed), r_max 1 m/s (the acceptance speed).
  // bow: the "task" component (bow_angle_score in [0, 1]), r_max 1.
  std::vector<eval::RewardCurvePoint> curve;
  double r_max = 1.0;
  for (const auto& p : r.curve) {
    double e = 0.0;
    bool have = false;
    if (p.has_expert) e = p.expert, have = true;
    if (task_term_is_expert)
      for (const auto& c : p.components)
        if (c.first == "task") e = c.second, have = true;
    if (!have) continue;
    int64_t steps = p.env_steps > 0 ? p.env_steps : static_cast<int64_t>(curve.size() + 1);
    if (!curve.empty() && steps <= curve.back().env_steps) continue;
    curve.push_back({steps, e});
  }
  if (curve.empty()) return;
  r.has_expert = true;
  r.expert_final = curve.back().expert_reward;
  r.expert_distance = eval::expert_reward_distance(curve, r_max).distance;
}

}  // namespace

bool attach_expert_reward(const Project& project, const model::ModelSpec& spec, RunReward& reward) {
  return attach_expert(project, spec, reward);
}

eval::SkillCheckModel skill_check_model(const model::ModelSpec& spec) { return eval::make_check_model(spec); }

void evaluate_naturalness(const Project& project, const model::ModelSpec& spec, RunResult& result) {
  const int bodies = static_cast<int>(spec.bodies.size());
  if (result.frames <= 0 || result.trajectory.size() < size_t(result.frames) * size_t(bodies) * model::kBodyStateWidth) return;
  eval::TrajectoryView view{result.trajectory.data(), result.frames, bodies, result.frame_dt};
  eval::NaturalnessInputs ni;
  ni.assist_torque = &result.assist_torque;
  ni.reference_nm = result.assist_reference_nm;  // 0 (assist off / grove play): the model's m g h
  ni.symmetric = project.task.name == "skill" && eval::symmetric_instruction(project.task.instruction);
  result.naturalness = eval::naturalness(skill_check_model(spec), view, ni);
  result.has_naturalness = true;
}

namespace {

// The project as this run sees it (the --solver override), checked before anything is written.
Project checked_project(const Project& project_in, const RunOptions& options) {
  Project project = project_in;
  if (!options.solver.empty()) project.solver.name = options.solver;
  std::vector<std::string> problems = check_project(project);
  if (!problems.empty()) {
    std::string msg = "project has problems:";
    for (const auto& s : problems) msg += "\n  " + s;
    throw ProjectError(msg);
  }
  check_distributed(project, options.dist);
  return project;
}

}  // namespace

RunResult run_project(const Project& project_in, const RunOptions& options, RunObserver* observer) {
  const Project project = checked_project(project_in, options);
  std::shared_ptr<const model::ModelSpec> spec = load_spec(project);
  RunResult result;
  result.run_dir = options.run_dir.empty() ? create_run_folder(project, options.runs_root) : options.run_dir;
  // One writer per run folder, held until the run is written (a second writer is refused).
  RunFolderLock lock(result.run_dir, this_process_command(std::string("grove ") +
                                                          (options.resume ? "train --resume " : "run ") + project.file));
  result.project_name = project.name;
  result.instruction = project.task.instruction;
  result.task = project.task.name;
  result.solver = project.solver.name;
  result.model_path = project.resolve(project.model.path);
  for (const auto& w : spec->warnings) result.messages.push_back("model warning: " + w);

  RunReward reward;
  bool expert_term = false;
  bool has_reward = project.task.name == "skill";
  if (has_reward) {
    reward = setup_reward(project, *spec, result.run_dir, observer);
    expert_term = attach_expert(project, *spec, reward);
    result.reward_author = reward.author;
    result.reward_source = reward.source;
    result.reward_provenance = reward.provenance;
    result.reward_rewrites = reward.rewrites;
  }

  SolveOptions so;
  so.run_dir = result.run_dir;
  so.resume = options.resume;
  so.iterations = options.iterations;
  so.seconds = options.seconds;
  so.dist = options.dist;
  if (project.solver.name == "mpc") solve_mpc(project, spec, has_reward ? &reward : nullptr, so, result, observer);
  else solve_rl(project, spec, has_reward ? &reward : nullptr, so, result, observer);

  if (project.solver.name == "mpc") {
    eval::TrajectoryView view{result.trajectory.data(), result.frames, static_cast<int>(spec->bodies.size()),
                              result.frame_dt};
    result.checks = eval::run_skill_checks(project.task.instruction, project.task.name, skill_check_model(*spec), view);
    write_mpc_metrics(result, result.run_dir);
  }
  // The assist as a visible crutch: its share of m g h, checked against the project's limit.
  if (project.assist.upright) {
    result.assist_reference_nm =
        spec->total_mass() * std::abs(spec->option.gravity[2]) * model::standing_height(*spec);
    const eval::AssistShare share = eval::assist_share(result.assist_torque, result.assist_reference_nm);
    result.checks.push_back(eval::check_assist_share(share, project.assist.max_share));
    result.solver_stats.emplace_back("assist_mean_share", share.mean);
    result.solver_stats.emplace_back("assist_max_share", share.max);
  }
  // Naturalness figures of the result trajectory (rl: the first evaluation episode).
  evaluate_naturalness(project, *spec, result);
  expert_distance(result, expert_term);
  write_trajectory(result, result.run_dir);
  return result;
}

RunResult train_rank(const Project& project_in, const RunOptions& options, RunObserver* observer) {
  const Project project = checked_project(project_in, options);
  std::shared_ptr<const model::ModelSpec> spec = load_spec(project);
  // The same reward as rank 0 (its program arrives with rank 0's state and replaces this
  // one if they differ), so the logged components line up.
  RunReward reward;
  const bool has_reward = project.task.name == "skill";
  if (has_reward) {
    reward = setup_reward(project, *spec, "", observer);
    attach_expert(project, *spec, reward);
  }
  std::shared_ptr<RunReward> shared(&reward, [](RunReward*) {});
  TrainingOptions to;
  to.iterations = options.iterations;
  to.dist = options.dist;
  Training training(project, spec, has_reward ? shared : nullptr, to, observer);
  training.run_blocking();
  RunResult result;
  result.project_name = project.name;
  result.solver = project.solver.name;
  training.collect(result);
  return result;
}

}  // namespace grove::project
