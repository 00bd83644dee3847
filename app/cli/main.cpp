// grove: the headless Grove Studio toolkit. Subcommands live one per file in app/cli/.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "app/cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"grove - teach physics-simulated humanoids open-vocabulary skills (headless toolkit)"};
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 ok, 1 failure, 2 usage error, 3 invalid input file, 4 resource unavailable.\n"
      "Run 'grove SUBCOMMAND --help' for each subcommand's options.");
  using namespace grove::cli;
  add_info_command(app);
  add_sim_command(app);
  add_check_command(app);
  add_run_command(app);
  add_bench_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? 0 : kUsage;
  } catch (const CliError& e) {
    std::cerr << "grove: error: " << e.what() << "\n";
    return e.code;
  } catch (const std::exception& e) {
    std::cerr << "grove: error: " << e.what() << "\n";
    return kFailure;
  }
  return kOk;
}
