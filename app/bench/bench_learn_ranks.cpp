#include "app/bench/bench_learn_ranks.h"

#include <netinet/in.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>
#include <vector>

extern char** environ;

namespace grove::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

std::string loadavg() {
  std::ifstream in("/proc/loadavg");
  std::string s;
  std::getline(in, s);
  return s;
}

int free_port() {
  int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  int port = 29500;
  if (::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) == 0)
    port = ntohs(a.sin_port);
  ::close(s);
  return port;
}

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

int wait_for(pid_t pid) {
  int st = 0;
  ::waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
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
  double allreduce = 0, wait = 0;
  int n = 0;
  for (size_t i = 1; i < rows.size(); ++i) {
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
  const int port = a.port > 0 ? a.port : free_port();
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
  for (int r = 0; r < ranks; ++r) {
    const int code = wait_for(pids[r]);
    // 1 = a skill check of the short run failed: training itself finished.
    if (code != 0 && code != 1)
      throw std::runtime_error("bench learn --ranks: rank " + std::to_string(r) + " of " + std::to_string(ranks) +
                               " exited " + std::to_string(code) + ":\n" +
                               read_all(dir / ("ranks" + std::to_string(ranks) + "-rank" + std::to_string(r) + ".log")));
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return measure(out, ranks, wall);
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
  out["loadavg_before"] = loadavg();
  out["one_rank"] = run_job(a, 1, dir);
  out["loadavg_between"] = loadavg();
  out["ranks"] = run_job(a, a.ranks, dir);
  out["loadavg_after"] = loadavg();
  const double one = out["one_rank"]["steps_per_s"].get<double>(), many = out["ranks"]["steps_per_s"].get<double>();
  out["speedup"] = one > 0 ? many / one : 0.0;
  out["speedup_target"] = 1.7;
  out["meets_target"] = one > 0 && many / one >= 1.7;
  out["note"] = "the ranks share this machine's cores with whatever else runs: compare loadavg with cpus";
  fs::remove_all(dir);
  return out;
}

}  // namespace grove::cli
