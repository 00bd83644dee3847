// grove: the headless Grove Studio toolkit. Subcommands live one per file in app/cli/.
#include <CLI/CLI.hpp>

#include <exception>
#include <new>
#include <iostream>

#include "app/cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"grove - teach physics-simulated humanoids open-vocabulary skills (headless toolkit)"};
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 ok, 1 failure, 2 usage error, 3 invalid input file, 4 resource unavailable.\n"
      "Run 'grove SUBCOMMAND --help' for each subcommand's options.");
  using namespace grove::cli;
  // One entry per subcommand file, in the order `grove --help` lists them.
  for (auto add : {add_info_command, add_sim_command, add_check_command, add_run_command, add_gallery_command,
                   add_bench_command, add_render_command, add_score_command, add_models_command,
                   add_eval_command, add_pose_command, add_pose_check_command, add_rate_command, add_reward_command, add_list_command,
                   add_play_command, add_robot_command, add_walk_command, add_track_command, add_sweep_command})
    add(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? 0 : kUsage;
  } catch (const CliError& e) {
    std::cerr << "grove: error: " << e.what() << "\n";
    return e.code;
  } catch (const std::bad_alloc&) {
    // A budget grove check did not catch: say so instead of a bare std::bad_alloc.
    std::cerr << "grove: error: out of memory (a setting asks for more memory than this machine has; "
                 "run 'grove check' on the project)\n";
    return kFailure;
  } catch (const std::exception& e) {
    std::cerr << "grove: error: " << e.what() << "\n";
    return kFailure;
  }
  return kOk;
}
