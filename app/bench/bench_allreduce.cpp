// grove bench allreduce: the Gloo all-reduce of distributed PPO's gradient buffer between N
// processes on this machine (JSON on stdout), the same Communicator `grove train
// --world-size` uses. Three patterns per call, timed on every rank:
//   back_to_back  both ranks already waiting: the call's own latency (Gloo's ring over
//                 loopback TCP, its threads' wake-ups);
//   with_work     each rank computes --work-ms between calls (a minibatch's forward and
//                 backward), both equally long: what a balanced training loop sees;
//   skewed        rank 0 computes --skew-ms longer: the other rank's call time grows by
//                 the skew (waiting inside the collective), i.e. imbalance, not latency.
// Per call: wall median / p90 and the process's CPU (all its threads) per call.
// The parent spawns the ranks as children of this binary (--rank, hidden).
#include <CLI/CLI.hpp>

#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/process_info.h"
#include "engine/learn/distributed/communicator.h"

extern char** environ;

namespace grove::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

struct AllreduceArgs {
  int ranks = 2;
  int floats = 311000;  // bow's PPO gradient buffer ([400, 200, 100] policy and value nets)
  int calls = 200;
  double work_ms = 2.0;
  double skew_ms = 1.0;
  int rank = -1;  // >= 0: this process is a rank (spawned by the parent)
  int port = 0;
};

double process_cpu_seconds() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Busy work on this thread for `ms` (a stand-in for a minibatch's compute).
void spin_for(double ms) {
  const auto end = Clock::now() + std::chrono::duration<double, std::milli>(ms);
  volatile double x = 1;
  while (Clock::now() < end)
    for (int i = 0; i < 100; ++i) x = x * 1.0000001 + 1e-9;
}

ordered_json pattern(learn::Communicator& c, std::vector<float>& buf, int calls, double work_ms, double extra_ms) {
  std::vector<double> wall;
  double cpu = 0;
  for (int i = 0; i < calls; ++i) {
    if (work_ms > 0 || extra_ms > 0) spin_for(work_ms + extra_ms);
    const double c0 = process_cpu_seconds();
    const auto t0 = Clock::now();
    c.allreduce_sum(buf.data(), buf.size(), "bench");
    wall.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    cpu += process_cpu_seconds() - c0;
  }
  std::vector<double> s = wall;
  std::sort(s.begin(), s.end());
  double sum = 0;
  for (double w : wall) sum += w;
  ordered_json j;
  j["median_ms"] = s[s.size() / 2];
  j["p90_ms"] = s[s.size() * 9 / 10];
  j["mean_ms"] = sum / wall.size();
  j["cpu_ms_per_call"] = 1e3 * cpu / calls;  // getrusage resolution: meaningful over many calls
  return j;
}

void run_rank(const AllreduceArgs& a) {
  learn::DistOptions o;
  o.rank = a.rank;
  o.world_size = a.ranks;
  o.master_port = a.port;
  auto comm = learn::connect_gloo(o);
  std::vector<float> buf(static_cast<size_t>(a.floats), 1.0f);
  pattern(*comm, buf, 20, 0, 0);  // warm-up: connections, socket buffers
  ordered_json j;
  j["rank"] = a.rank;
  j["back_to_back"] = pattern(*comm, buf, a.calls, 0, 0);
  j["with_work"] = pattern(*comm, buf, a.calls, a.work_ms, 0);
  j["skewed"] = pattern(*comm, buf, a.calls, a.work_ms, a.rank == 0 ? a.skew_ms : 0);
  comm->allreduce_sum(buf.data(), 1, "bench end");  // nobody leaves while another still measures
  std::cout << j.dump() << std::endl;
}

void run_parent(const AllreduceArgs& a) {
  const fs::path dir = fs::temp_directory_path() / ("grove-bench-allreduce-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const int port = learn::free_loopback_port();
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  ordered_json out;
  out["benchmark"] = "allreduce";
  out["ranks"] = a.ranks;
  out["floats"] = a.floats;
  out["bytes"] = 4.0 * a.floats;
  out["calls_per_pattern"] = a.calls;
  out["work_ms"] = a.work_ms;
  out["skew_ms"] = a.skew_ms;
  out["cpus"] = std::thread::hardware_concurrency();
  out["loadavg_before"] = loadavg_text();
  std::vector<pid_t> pids;
  for (int r = 0; r < a.ranks; ++r) {
    const std::string cmd = "exec '" + self + "' bench allreduce --rank " + std::to_string(r) + " --ranks " +
                            std::to_string(a.ranks) + " --port " + std::to_string(port) + " --floats " +
                            std::to_string(a.floats) + " --calls " + std::to_string(a.calls) + " --work-ms " +
                            std::to_string(a.work_ms) + " --skew-ms " + std::to_string(a.skew_ms) + " > '" +
                            (dir / ("rank" + std::to_string(r))).string() + "' 2>&1";
    const char* argv[] = {"/bin/sh", "-c", cmd.c_str(), nullptr};
    pid_t pid = -1;
    if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ) != 0)
      throw std::runtime_error("bench allreduce: cannot start " + cmd);
    pids.push_back(pid);
  }
  ordered_json ranks = ordered_json::array();
  for (int r = 0; r < a.ranks; ++r) {
    int st = 0;
    ::waitpid(pids[r], &st, 0);
    std::ifstream in(dir / ("rank" + std::to_string(r)));
    std::string text((std::istreambuf_iterator<char>(in)), {});
    if (!WIFEXITED(st) || WEXITSTATUS(st) != 0)
      throw std::runtime_error("bench allreduce: rank " + std::to_string(r) + " failed:\n" + text);
    const size_t brace = text.rfind("\n{");
    ranks.push_back(ordered_json::parse(brace == std::string::npos ? text : text.substr(brace + 1)));
  }
  out["per_rank"] = ranks;
  out["loadavg_after"] = loadavg_text();
  fs::remove_all(dir);
  std::cout << out.dump(2) << std::endl;
}

}  // namespace

void add_bench_allreduce(CLI::App& bench) {
  auto a = std::make_shared<AllreduceArgs>();
  CLI::App* cmd = bench.add_subcommand(
      "allreduce", "Gloo all-reduce of PPO's gradient buffer between N local processes: latency, balanced, skewed");
  cmd->add_option("--ranks", a->ranks, "processes (default 2)")->check(CLI::Range(2, 64));
  cmd->add_option("--floats", a->floats, "floats per call (default 311000, bow's gradient buffer)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--calls", a->calls, "timed calls per pattern (default 200)")->check(CLI::PositiveNumber);
  cmd->add_option("--work-ms", a->work_ms, "compute between calls in the with_work pattern (default 2)");
  cmd->add_option("--skew-ms", a->skew_ms, "rank 0's extra compute per call in the skewed pattern (default 1)");
  cmd->add_option("--rank", a->rank)->group("");  // set by the parent for its children
  cmd->add_option("--port", a->port)->group("");
  cmd->callback([a] {
    if (a->rank >= 0) run_rank(*a);
    else run_parent(*a);
  });
}

}  // namespace grove::cli
