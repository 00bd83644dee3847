#include "app/bench/bench_learn_ranks.h"

#include "app/cli/process_info.h"
#include "engine/learn/distributed/dist_options.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

extern char** environ;

namespace grove::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

// This binary with `args`, output to `log`.
pid_t spawn_self(const std::vector<std::string>& args, const fs::path& log) {
  std::string cmd = "exec '" + fs::read_symlink("/proc/self/exe").string() + "'";
  for (const auto& a : args) cmd += " '" + a + "'";
  cmd += " > '" + log.string() + "' 2>&1";
  const char* argv[] = {"/bin/sh", "-c", cmd.c_str(), nullptr};
  pid_t pid = -1;
  if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ) != 0)
    throw std::runtime_error("bench learn --ranks: cannot start " + cmd);
  return pid;
}

// CPU seconds (user + system) a running process has used so far, from /proc/PID/stat.
double cpu_seconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), {});
  const size_t close = stat.rfind(')');
  if (close == std::string::npos) return 0;
  std::istringstream rest(stat.substr(close + 2));
  std::string field;
  double utime = 0, stime = 0;
  for (int i = 3; i <= 15 && rest >> field; ++i) {  // fields 14 and 15: utime, stime (clock ticks)
    if (i == 14) utime = std::atof(field.c_str());
    if (i == 15) stime = std::atof(field.c_str());
  }
  return (utime + stime) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

size_t metrics_rows(const fs::path& out) {
  if (!fs::is_directory(out)) return 0;
  for (const auto& e : fs::directory_iterator(out)) {
    std::ifstream in(e.path() / "metrics.jsonl");
    size_t n = 0;
    for (std::string l; std::getline(in, l);) n += !l.empty();
    if (n) return n;
  }
  return 0;
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Throughput of the run under `out` from its metrics.jsonl.
ordered_json measure(const fs::path& out, int ranks, double wall) {
  fs::path run;
  for (const auto& e : fs::directory_iterator(out))
    if (e.is_directory()) run = e.path();
  std::ifstream in(run / "metrics.jsonl");
  std::vector<nlohmann::json> rows;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) rows.push_back(nlohmann::json::parse(line));
  if (rows.size() < 2) throw std::runtime_error("bench learn --ranks: " + (run / "metrics.jsonl").string() + " has fewer than 2 iterations");
  const auto& a = rows.front();
  const auto& b = rows.back();
  const double steps = b["env_steps"].get<double>() - a["env_steps"].get<double>();
  const double secs = b["wall_time"].get<double>() - a["wall_time"].get<double>();
  double allreduce = 0, wait = 0, collect = 0, update = 0;
  int n = 0;
  for (size_t i = 1; i < rows.size(); ++i) {
    collect += rows[i].value("time/collect_seconds", 0.0);
    update += rows[i].value("time/update_seconds", 0.0);
    if (rows[i].contains("train/allreduce_seconds") && rows[i]["train/allreduce_seconds"].is_number()) {
      allreduce += rows[i]["train/allreduce_seconds"].get<double>();
      wait += rows[i]["train/arrive_wait_seconds"].get<double>();
      ++n;
    }
  }
  ordered_json j;
  j["ranks"] = ranks;
  j["timed_iterations"] = rows.size() - 1;
  j["env_steps_timed"] = steps;
  j["seconds_timed"] = secs;
  j["steps_per_s"] = secs > 0 ? steps / secs : 0.0;
  j["steps_per_iteration"] = steps / double(rows.size() - 1);
  j["collect_seconds_per_iteration"] = collect / double(rows.size() - 1);
  j["update_seconds_per_iteration"] = update / double(rows.size() - 1);
  if (n > 0) {
    j["allreduce_seconds_per_iteration"] = allreduce / n;
    j["arrive_wait_seconds_per_iteration"] = wait / n;
  }
  j["process_wall_seconds"] = wall;  // including start-up, reward authoring and evaluation
  return j;
}

ordered_json run_job(const RanksBenchArgs& a, int ranks, const fs::path& dir) {
  const fs::path out = dir / ("ranks" + std::to_string(ranks));
  fs::create_directories(out);
  const int port = a.port > 0 ? a.port : learn::free_loopback_port();
  std::vector<std::string> base = {"train", a.project, "-q", "--no-video", "--iterations", std::to_string(a.iterations),
                                   "--out", out.string()};
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<pid_t> pids;
  for (int r = 0; r < ranks; ++r) {
    std::vector<std::string> args = base;
    if (ranks > 1)
      args.insert(args.end(), {"--rank", std::to_string(r), "--world-size", std::to_string(ranks), "--master",
                               "127.0.0.1:" + std::to_string(port)});
    pids.push_back(spawn_self(args, dir / ("ranks" + std::to_string(ranks) + "-rank" + std::to_string(r) + ".log")));
  }
  // The CPU all ranks spend between the end of the first and of the last iteration (what the
  // machine gave them, whatever else runs): steps per CPU-second are load-independent.
  double cpu_first = -1, cpu_last = -1;
  std::vector<int> codes(ranks, -1);
  int alive = ranks;
  while (alive > 0) {
    const size_t rows = metrics_rows(out);
    auto cpu_now = [&] {
      double c = 0;
      for (int r = 0; r < ranks; ++r) c += codes[r] < 0 ? cpu_seconds(pids[r]) : 0;
      return c;
    };
    if (cpu_first < 0 && rows >= 1) cpu_first = cpu_now();
    if (cpu_last < 0 && rows >= static_cast<size_t>(a.iterations)) cpu_last = cpu_now();
    for (int r = 0; r < ranks; ++r) {
      int st = 0;
      if (codes[r] < 0 && ::waitpid(pids[r], &st, WNOHANG) == pids[r]) {
        codes[r] = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
        --alive;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (int r = 0; r < ranks; ++r) {
    const int code = codes[r];
    // 1 = a skill check of the short run failed: training itself finished.
    if (code != 0 && code != 1)
      throw std::runtime_error("bench learn --ranks: rank " + std::to_string(r) + " of " + std::to_string(ranks) +
                               " exited " + std::to_string(code) + ":\n" +
                               read_all(dir / ("ranks" + std::to_string(ranks) + "-rank" + std::to_string(r) + ".log")));
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ordered_json j = measure(out, ranks, wall);
  if (cpu_first >= 0 && cpu_last > cpu_first) {
    j["cpu_seconds_timed"] = cpu_last - cpu_first;
    j["steps_per_cpu_s"] = j["env_steps_timed"].get<double>() / (cpu_last - cpu_first);
  }
  return j;
}

}  // namespace

ordered_json bench_learn_ranks(const RanksBenchArgs& a) {
  if (a.ranks < 2) throw std::invalid_argument("--ranks must be >= 2 (the 1-rank run is the peer)");
  if (a.iterations < 2) throw std::invalid_argument("--iterations must be >= 2 (the first is not timed)");
  const fs::path dir = fs::temp_directory_path() / ("grove-bench-ranks-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  ordered_json out;
  out["benchmark"] = "learn_ranks";
  out["project"] = a.project;
  out["iterations"] = a.iterations;
  out["cpus"] = std::thread::hardware_concurrency();
  out["loadavg_before"] = loadavg_text();
  out["one_rank"] = run_job(a, 1, dir);
  out["loadavg_between"] = loadavg_text();
  out["ranks"] = run_job(a, a.ranks, dir);
  out["loadavg_after"] = loadavg_text();
  const double one = out["one_rank"]["steps_per_s"].get<double>(), many = out["ranks"]["steps_per_s"].get<double>();
  out["speedup"] = one > 0 ? many / one : 0.0;
  // Load-independent: the work per env step with N ranks against one, and what that gives on
  // N otherwise idle cores (each rank busy all the time).
  if (out["one_rank"].contains("steps_per_cpu_s") && out["ranks"].contains("steps_per_cpu_s")) {
    const double eff = out["ranks"]["steps_per_cpu_s"].get<double>() / out["one_rank"]["steps_per_cpu_s"].get<double>();
    out["cpu_efficiency"] = eff;
    out["speedup_on_idle_cores_from_cpu"] = eff * a.ranks;
  }
  out["speedup_target"] = 1.7;
  out["meets_target"] = one > 0 && many / one >= 1.7;
  out["note"] = "the ranks share this machine's cores with whatever else runs: compare loadavg with cpus";
  fs::remove_all(dir);
  return out;
}

}  // namespace grove::cli
