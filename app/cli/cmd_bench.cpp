// grove bench <name>: benchmarks. Each prints one JSON document on stdout and
// compares against a peer measured in the same run where one exists. They are
// measurements, never pass/fail tests.
#include <CLI/CLI.hpp>

#include "app/cli/commands.h"

namespace grove::cli {

void add_bench_command(CLI::App& app) {
  CLI::App* bench = app.add_subcommand(
      "bench", "Benchmarks (JSON on stdout): physics, render, reward, mpc, learn, allreduce, score, pose");
  bench->require_subcommand(1);
  for (auto add : {add_bench_physics, add_bench_render, add_bench_reward, add_bench_mpc,
                   add_bench_learn, add_bench_allreduce, add_bench_score, add_bench_pose})
    add(*bench);
}

}  // namespace grove::cli
