// The grove CLI: one file per subcommand, each adding itself to the CLI11 app.
// A command reports failure by throwing CliError (message to stderr, exit code kept).
#pragma once

#include <stdexcept>
#include <string>

namespace CLI { class App; }

namespace grove::cli {

// Exit codes, documented in `grove --help`.
enum ExitCode : int {
  kOk = 0,
  kFailure = 1,      // the command ran and the result is a failure (e.g. a check found errors)
  kUsage = 2,        // bad command line
  kBadInput = 3,     // a model, project or data file is invalid
  kUnavailable = 4,  // a needed resource is missing (GL backend, model weights, endpoint)
};

struct CliError : std::runtime_error {
  CliError(int code, const std::string& what) : std::runtime_error(what), code(code) {}
  int code;
};

// Each subcommand file defines one of these; main.cpp registers them in help order.
void add_info_command(CLI::App& app);
void add_sim_command(CLI::App& app);
void add_check_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_score_command(CLI::App& app);
void add_models_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_rate_command(CLI::App& app);
void add_reward_command(CLI::App& app);
void add_play_command(CLI::App& app);
void add_list_command(CLI::App& app);
void add_gallery_command(CLI::App& app);
void add_pose_command(CLI::App& app);
void add_pose_check_command(CLI::App& app);
void add_robot_command(CLI::App& app);
void add_robot_library(CLI::App* robot);  // grove robot library (cmd_robot_library.cpp)
void add_walk_command(CLI::App& app);     // grove walk check|eval (cmd_walk.cpp)
// grove pose --library DIR (cmd_pose_library.cpp): images -> a walk-task pose library.
void run_pose_library(const std::string& dir, const std::string& out, const std::string& detector,
                      const std::string& model, const std::string& models_dir, float angle_conf, float select_conf);
void add_track_command(CLI::App& app);
void add_track_library(CLI::App* track);  // grove track library (cmd_track_library.cpp)
void add_sweep_command(CLI::App& app);     // grove sweep: instructions x seeds x settings (cmd_sweep.cpp)

// Benchmarks: subcommands of `grove bench`, each printing JSON (app/bench/bench_<name>.cpp).
void add_bench_physics(CLI::App& bench);
void add_bench_render(CLI::App& bench);
void add_bench_reward(CLI::App& bench);
void add_bench_mpc(CLI::App& bench);
void add_bench_learn(CLI::App& bench);
void add_bench_allreduce(CLI::App& bench);
void add_bench_score(CLI::App& bench);
void add_bench_pose(CLI::App& bench);

}  // namespace grove::cli
