// grove run PROJECT: the whole pipeline headless (author -> solve -> evaluate ->
// videos, plots, report). grove train PROJECT [--resume RUN]: the same with an RL
// solver, resumable from a run folder's checkpoints; --world-size N makes it one rank of a
// distributed PPO run over torch.distributed's Gloo engine.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/process_info.h"
#include "app/cli/run_common.h"
#include "engine/project/run_lock.h"
#include "engine/project/run_pipeline.h"

namespace grove::cli {

namespace {

struct RunArgs {
  std::string project;
  std::string out;
  std::string solver;
  std::string resume;
  int64_t iterations = 0;
  double seconds = 0.0;
  bool no_video = false;
  bool quiet = false;
  // Distributed (grove train): flags override RANK / WORLD_SIZE / MASTER_ADDR:MASTER_PORT.
  int rank = -1, world_size = -1;  // -1: from the environment
  std::string master;
  double preempt = 0.0;
  double peer_timeout = 10.0;
};

learn::DistOptions dist_options(const RunArgs& a) {
  learn::DistOptions d;
  try {
    d = learn::dist_options_from_environment();
    if (a.rank >= 0) d.rank = a.rank;
    if (a.world_size >= 0) d.world_size = a.world_size;
    if (!a.master.empty()) learn::parse_master(a.master, &d);
    d.preempt_fraction = a.preempt;
    d.heartbeat_timeout_s = a.peer_timeout;
    learn::validate(d);
  } catch (const std::invalid_argument& e) {
    throw CliError(kUsage, std::string("distributed training: ") + e.what());
  }
  return d;
}

void add_common(CLI::App* cmd, RunArgs& a) {
  cmd->add_option("PROJECT", a.project, "project file (.toml)")->required();
  cmd->add_option("--out", a.out, "runs folder (default: the project's output.dir)");
  cmd->add_option("--iterations", a.iterations, "training iterations (overrides solver.iterations)");
  cmd->add_flag("--no-video", a.no_video, "skip the result videos (plots and report are still written)");
  cmd->add_flag("-q,--quiet", a.quiet, "no progress bar");
}

int execute(const RunArgs& a, bool training) {
  project::Project p = load_project_or_fail(a.project);
  project::RunOptions o;
  o.runs_root = a.out;
  o.solver = a.solver;
  o.iterations = a.iterations;
  o.seconds = a.seconds;
  if (training && o.solver.empty() && p.solver.name == "mpc")
    throw CliError(kUsage, a.project + ": solver.name is \"mpc\"; grove train needs ppo, sac or dqn (use --solver)");
  if (!a.resume.empty()) {
    if (!std::filesystem::is_directory(a.resume))
      throw CliError(kBadInput, a.resume + ": --resume needs a run folder (runs/NAME-DATE)");
    o.run_dir = a.resume;
    o.resume = true;
  }
  if (training) o.dist = dist_options(a);
  const std::string solver = o.solver.empty() ? p.solver.name : o.solver;
  if (solver != "mpc") {
    const BlasInfo blas = loaded_blas();
    if (blas.reference)
      std::cerr << "grove: warning: LibTorch is using the reference BLAS (" << blas.path
                << "); training runs ~15x slower. Install libopenblas0-openmp (scripts/setup.sh does).\n";
  }
  CliRunObserver observer(a.quiet);
  project::RunResult r;
  try {
    if (o.dist.rank > 0) {
      // Rank 0 owns the run folder; this rank trains in step with it and reports.
      r = project::train_rank(p, o, &observer);
      observer.bar().finish();
      std::cout << "rank " << o.dist.rank << " of " << o.dist.world_size << ": trained to iteration "
                << r.solver_stats.front().second << " (rank 0 writes the run folder)\n";
      return kOk;
    }
    r = project::run_project(p, o, &observer);
  } catch (const project::RunFolderBusy& e) {
    observer.bar().finish();
    throw CliError(kUnavailable, e.what());
  } catch (const project::ResourceUnavailable& e) {
    observer.bar().finish();
    throw CliError(kUnavailable, e.what());
  } catch (const project::ProjectError& e) {
    observer.bar().finish();
    throw CliError(kBadInput, e.what());
  }
  return finish_run(p, r, observer, !a.no_video);
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  auto* run = app.add_subcommand("run", "Run a project end to end: author the reward, solve, evaluate, write videos and a report");
  add_common(run, *a);
  run->add_option("--solver", a->solver, "override solver.name: mpc | ppo | sac | dqn");
  run->add_option("--seconds", a->seconds, "mpc: simulated seconds (overrides the project)");
  run->footer("Writes <output.dir>/<name>-<date>/: project.toml, reward/, metrics.csv, result/ (states.csv, videos),\n"
              "plots/, report.md, report.json (and checkpoints/ + tensorboard/ for ppo/sac/dqn).\n"
              "Exit code 1 when a skill check of the instruction failed.");
  run->callback([a] {
    int rc = execute(*a, false);
    if (rc != kOk) throw CliError(rc, "a skill check failed (see the summary above)");
  });

  auto b = std::make_shared<RunArgs>();
  auto* train = app.add_subcommand("train", "Train a policy for a project (ppo | sac | dqn), resumable");
  add_common(train, *b);
  train->add_option("--solver", b->solver, "override solver.name: ppo | sac | dqn");
  train->add_option("--resume", b->resume,
                    "continue the run in this folder from its last good checkpoint (distributed: rank 0's folder; "
                    "the other ranks receive its state)");
  train->add_option("--rank", b->rank, "distributed: this process's rank, 0..world-size-1 (default: $RANK, else 0)");
  train->add_option("--world-size", b->world_size,
                    "distributed PPO over Gloo with this many ranks (default: $WORLD_SIZE, else 1 = one process)");
  train->add_option("--master", b->master,
                    "distributed: HOST:PORT of rank 0's rendezvous store (default: $MASTER_ADDR:$MASTER_PORT, "
                    "else 127.0.0.1:29500)");
  train->add_option("--preempt", b->preempt,
                    "distributed: DD-PPO straggler threshold; once this fraction of ranks has collected its "
                    "rollout, the rest stop early (after >= 25% of theirs). 0 = off (default; on is not deterministic)")
      ->check(CLI::Range(0.0, 0.99));
  train->add_option("--peer-timeout", b->peer_timeout,
                    "distributed: seconds without a heartbeat after which a rank is reported dead (default 10)")
      ->check(CLI::Range(1.0, 3600.0));
  train->footer(
      "Distributed (DD-PPO): start one `grove train PROJECT --world-size N --rank R --master HOST:PORT` per rank\n"
      "(or set RANK, WORLD_SIZE, MASTER_ADDR, MASTER_PORT). sim.num_envs is the total over all ranks (each steps\n"
      "num_envs/N); gradients are averaged with one Gloo all-reduce per minibatch; rank 0 writes the run folder\n"
      "(checkpoints, metrics, TensorBoard, report) and the others print one line. A rank that dies makes the others\n"
      "stop within --peer-timeout + a few seconds, exit code 4, naming the rank; start every rank again with\n"
      "--resume RUN (same world size) to continue from the last checkpoint. Same seed and world size = same numbers.");
  train->callback([b] {
    int rc = execute(*b, true);
    if (rc != kOk) throw CliError(rc, "a skill check failed (see the summary above)");
  });
}

}  // namespace grove::cli
