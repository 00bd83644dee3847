// grove sweep SWEEP.toml: a project over instructions x seeds x settings (engine/project/
// sweep.h), run locally on free cores, or --slurm: an sbatch job-array script that runs
// the same expansion by SLURM_ARRAY_TASK_ID (--task N). --summary: the table of results.
#include <CLI/CLI.hpp>

#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <thread>

#include "app/cli/commands.h"
#include "engine/project/project_error.h"
#include "engine/project/sweep.h"

extern char** environ;

namespace grove::cli {

namespace {

namespace fs = std::filesystem;

struct SweepArgs {
  std::string file;
  int jobs = 0;  // 0 = free cores
  int task = -1;
  bool slurm = false;
  bool summary = false;
  bool dry_run = false;
  bool video = false;
};

std::string self_exe() { return fs::read_symlink("/proc/self/exe").string(); }

std::string job_command(const project::SweepSpec& s, const project::SweepJob& j, bool video) {
  std::string c = "'" + self_exe() + "' " + s.command + " '" + j.project_file + "' -q --out '" +
                  (fs::path(j.dir) / "runs").string() + "'";
  if (!video) c += " --no-video";
  return c;
}

// Cores not busy with other work (1-minute load average), at least 1.
int free_cores() {
  const int cpus = std::max(1u, std::thread::hardware_concurrency());
  double load = 0;
  std::ifstream("/proc/loadavg") >> load;
  return std::max(1, cpus - static_cast<int>(std::lround(load)));
}

pid_t start_job(const project::SweepSpec& s, const project::SweepJob& j, bool video) {
  project::mark_started(j);
  const std::string cmd = "exec " + job_command(s, j, video) + " > '" + (fs::path(j.dir) / "log.txt").string() + "' 2>&1";
  const char* argv[] = {"/bin/sh", "-c", cmd.c_str(), nullptr};
  pid_t pid = -1;
  if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ) != 0)
    throw CliError(kFailure, "cannot start job " + std::to_string(j.index) + ": " + cmd);
  return pid;
}

int exit_code(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status); }

int run_sweep(const SweepArgs& a) {
  project::SweepSpec spec;
  std::vector<project::SweepJob> jobs;
  try {
    spec = project::load_sweep(a.file);
    jobs = project::expand_sweep(spec);
  } catch (const project::ProjectError& e) {
    throw CliError(kBadInput, e.what());
  }
  if (a.summary) {
    std::cout << project::sweep_summary(spec, jobs) << (fs::path(spec.out_dir) / "summary.csv").string() << "\n";
    return kOk;
  }
  if (a.slurm) {
    fs::create_directories(spec.out_dir);
    for (const auto& j : jobs) project::write_job(j);
    const fs::path script = fs::path(spec.out_dir) / "sweep.sbatch";
    {
      std::ofstream out(script);
      out << project::slurm_script(spec, static_cast<int>(jobs.size()), self_exe());
      if (!out) throw CliError(kFailure, "cannot write " + script.string());
    }
    fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
    std::cout << script.string() << " (" << jobs.size() << " array tasks; submit with: sbatch " << script.string() << ")\n";
    return kOk;
  }
  try {
    if (a.task >= 0) {
      if (a.task >= static_cast<int>(jobs.size()))
        throw CliError(kUsage, "--task " + std::to_string(a.task) + ": the sweep has jobs 0.." +
                                   std::to_string(jobs.size() - 1));
      const project::SweepJob& j = jobs[a.task];
      project::write_job(j);
      if (a.dry_run) {
        std::cout << "job " << j.index << ": " << j.label << "\n  " << j.project_file << "\n  " << job_command(spec, j, a.video)
                  << "\n";
        return kOk;
      }
      pid_t pid = start_job(spec, j, a.video);
      int st = 0;
      ::waitpid(pid, &st, 0);
      project::mark_finished(j, exit_code(st));
      std::cout << "job " << j.index << " " << project::job_status(j) << " (exit " << exit_code(st) << "): " << j.label
                << "\n";
      return project::job_status(j) == "done" ? kOk : kFailure;
    }
    for (const auto& j : jobs) project::write_job(j);
  } catch (const project::ProjectError& e) {
    throw CliError(kBadInput, e.what());
  }
  // Local: every job not done yet, `parallel` at a time (a job killed mid-run is "running"
  // without a process: it runs again, and grove's own resume is per run folder).
  const int parallel = a.jobs > 0 ? a.jobs : free_cores();
  std::vector<const project::SweepJob*> pending;
  for (const auto& j : jobs)
    if (project::job_status(j) != "done") pending.push_back(&j);
  std::cout << "sweep " << spec.name << ": " << jobs.size() << " jobs, " << pending.size() << " to run, " << parallel
            << " at a time, in " << spec.out_dir << "\n";
  if (a.dry_run) {
    for (const auto* j : pending) std::cout << "  job " << j->index << ": " << job_command(spec, *j, a.video) << "\n";
    return kOk;
  }
  std::map<pid_t, const project::SweepJob*> running;
  size_t next = 0;
  int failed = 0;
  while (next < pending.size() || !running.empty()) {
    while (next < pending.size() && static_cast<int>(running.size()) < parallel) {
      const project::SweepJob* j = pending[next++];
      running[start_job(spec, *j, a.video)] = j;
    }
    int st = 0;
    const pid_t pid = ::wait(&st);
    if (pid < 0) break;
    auto it = running.find(pid);
    if (it == running.end()) continue;
    project::mark_finished(*it->second, exit_code(st));
    const std::string status = project::job_status(*it->second);
    if (status != "done") ++failed;
    std::cout << "  job " << it->second->index << " " << status << " (exit " << exit_code(st) << "): " << it->second->label
              << "\n";
    running.erase(it);
  }
  std::cout << project::sweep_summary(spec, jobs) << (fs::path(spec.out_dir) / "summary.csv").string() << "\n";
  return failed ? kFailure : kOk;
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  auto* cmd = app.add_subcommand("sweep", "Expand a project over instructions x seeds x settings and run every job "
                                          "(locally, or as a Slurm job array)");
  cmd->add_option("SWEEP", a->file, "sweep file (.toml): project, instructions, seeds, [settings], iterations")
      ->required();
  cmd->add_option("--jobs", a->jobs, "local: jobs at a time (default: the cores the load average leaves free)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--task", a->task, "run job N only (what each Slurm array task does)")->check(CLI::NonNegativeNumber);
  cmd->add_flag("--slurm", a->slurm, "write OUT/sweep.sbatch (an sbatch-ready job array of --task runs) and stop");
  cmd->add_flag("--summary", a->summary, "print the table over the jobs' results (and write OUT/summary.csv)");
  cmd->add_flag("--dry-run", a->dry_run, "write the job projects and print the commands, run nothing");
  cmd->add_flag("--video", a->video, "let each run render its videos (default: --no-video)");
  cmd->footer(
      "Each job is OUT/job-NNN/project.toml (the base project with the job's instruction, sim.seed and settings;\n"
      "paths made absolute) run with `grove run|train ... --out OUT/job-NNN/runs`; started.json / finished.json\n"
      "record its state, so running the sweep again runs only the jobs not done. Exit code 1 when a job failed.");
  cmd->callback([a] {
    const int rc = run_sweep(*a);
    if (rc != kOk) throw CliError(rc, "some sweep jobs failed (see the table above)");
  });
}

}  // namespace grove::cli
