// grove bench learn --ranks N: distributed PPO throughput of a project, N ranks against
// one process in the same run (JSON).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace grove::cli {

struct RanksBenchArgs {
  std::string project = "projects/bow_ppo.toml";
  int ranks = 2;
  int iterations = 10;  // per run; the first is the warm-up and not timed
  int port = 0;         // 0 = a free port
};

// Runs `grove train PROJECT` once as one process and once as `ranks` ranks on 127.0.0.1
// (child processes of this binary, each with the project's sim.workers env workers),
// and reports env steps/s from rank 0's metrics (wall clock between the end of the first
// and the last iteration), the all-reduce and arrival-wait seconds per iteration, the
// speedup and the load average. Throws std::runtime_error when a run fails.
nlohmann::ordered_json bench_learn_ranks(const RanksBenchArgs& args);

}  // namespace grove::cli
