// Sweeps: one project expanded over instructions x seeds x settings into jobs, each a
// complete project file in its own folder (SWEEP_OUT/job-NNN/project.toml), so a local
// runner and a Slurm job array (SLURM_ARRAY_TASK_ID = job index) run the same expansion.
//
// Sweep file (TOML, paths relative to it):
//   project = "../projects/bow_ppo.toml"      the base project
//   name = "bow-seeds"                    default: the file's stem
//   out = "sweeps/bow-seeds"              default: sweeps/<name> beside the sweep file
//   command = "train"                     grove run | train (default run)
//   iterations = 50                       solver.iterations of every job (optional)
//   instructions = ["bow", "wave"]        task.instruction values (optional)
//   seeds = [1, 2, 3]                     sim.seed values (optional)
//   [settings]                            dotted project keys -> lists of values (optional)
//   "solver.ppo.learning_rate" = [3e-4, 1e-3]
// Job order: instructions, then seeds, then settings in file order (the last varies fastest).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace grove::project {

struct SweepSpec {
  std::string file;      // the sweep file
  std::string name;
  std::string project;   // absolute path of the base project
  std::string out_dir;   // absolute
  std::string command = "run";
  int64_t iterations = 0;
  std::vector<std::string> instructions;
  std::vector<int64_t> seeds;
  // Dotted key -> its values as TOML text ("3e-4", "\"elu\"", "[64, 64]").
  std::vector<std::pair<std::string, std::vector<std::string>>> settings;
};

struct SweepJob {
  int index = 0;
  std::string dir;           // out_dir/job-NNN
  std::string project_file;  // dir/project.toml
  std::string instruction;   // "" = the base project's
  int64_t seed = -1;         // -1 = the base project's
  std::vector<std::pair<std::string, std::string>> settings;  // key, value text
  std::string label;         // "instruction=... seed=2 solver.ppo.learning_rate=0.001"
  std::string project_text;  // the job's complete project file
};

// Throws ProjectError naming the file, line and key.
SweepSpec load_sweep(const std::string& path);
// Every job's project, checked by the project loader (a misspelt settings key is reported
// with the nearest valid one). Throws ProjectError naming the job.
std::vector<SweepJob> expand_sweep(const SweepSpec& spec);
// Writes job.project_file (atomically) unless it holds the same text already; a changed
// expansion of an existing job is refused (ProjectError) so finished runs never mix settings.
void write_job(const SweepJob& job);

// State of a job folder: "done" (finished.json with exit 0 or 1: 1 = a skill check failed),
// "failed", "running" (a started.json without finished.json) or "pending".
std::string job_status(const SweepJob& job);
// The runner's records: started.json before and finished.json (exit code) after a job.
void mark_started(const SweepJob& job);
void mark_finished(const SweepJob& job, int exit_code);

// The summary over the jobs: a fixed-width table (index, status, label, iterations, best
// smoothed return, eval return, checks passed, wall seconds from each run's report.json)
// and out_dir/summary.csv with the same columns. Returns the table.
std::string sweep_summary(const SweepSpec& spec, const std::vector<SweepJob>& jobs);

// An sbatch-ready job-array script: #SBATCH --array=0-(jobs-1), one CPU per task, logs in
// out_dir/slurm/, and `grove sweep SWEEP --task $SLURM_ARRAY_TASK_ID` ($GROVE_SWEEP_DRY_RUN=1
// adds --dry-run). `grove` is the binary's absolute path (overridable with $GROVE).
std::string slurm_script(const SweepSpec& spec, int jobs, const std::string& grove);

}  // namespace grove::project
