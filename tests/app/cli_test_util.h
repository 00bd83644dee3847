// Helpers of the grove CLI tests: run the binary (GROVE_CLI) in the source tree
// with popen, per-test temp folders, small file utilities.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace grove::clitest {

namespace fs = std::filesystem;

// The repository root (tests/testdata/../..).
inline fs::path source_root() { return fs::path(GROVE_TESTDATA_DIR).parent_path().parent_path(); }

struct CliResult {
  int code = -1;
  std::string output;  // stdout and stderr together
};

// Runs `grove ARGS` from the repository root; stdout+stderr captured.
inline CliResult run_grove(const std::string& args) {
  std::string cmd = "cd '" + source_root().string() + "' && '" + GROVE_CLI + "' " + args + " 2>&1";
  CliResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  int st = pclose(p);
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

// A fresh folder per test and process (CTest runs cases in parallel).
inline fs::path temp_dir(const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path d = fs::temp_directory_path() /
               ("grove-cli-" + tag + "-" + (info ? std::string(info->name()) : "x") + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

// The only run folder under `root` (grove run/train --out ROOT makes one).
inline fs::path only_run(const fs::path& root) {
  std::vector<fs::path> dirs;
  for (const auto& e : fs::directory_iterator(root))
    if (e.is_directory()) dirs.push_back(e.path());
  EXPECT_EQ(dirs.size(), 1u) << "run folders under " << root;
  return dirs.empty() ? fs::path() : dirs.front();
}

// A copy of projects/NAME.toml in `dir` with its model path made absolute and
// `edits` (pairs "old line" -> "new line") applied; returns its path.
inline fs::path project_copy(const std::string& name, const fs::path& dir,
                             const std::vector<std::pair<std::string, std::string>>& edits = {}) {
  std::string text = read_text(source_root() / "projects" / (name + ".toml"));
  auto replace = [&](const std::string& a, const std::string& b) {
    size_t at = text.find(a);
    EXPECT_NE(at, std::string::npos) << a;
    if (at != std::string::npos) text.replace(at, a.size(), b);
  };
  size_t at = text.find("path = \"../models/");
  if (at != std::string::npos) text.replace(at, 18, "path = \"" + (source_root() / "models").string() + "/");
  for (const auto& [a, b] : edits) replace(a, b);
  fs::path out = dir / (name + ".toml");
  write_text(out, text);
  return out;
}

// metrics.csv as one {column: value} map per iteration, without the columns that
// measure time (a resumed log may order its columns differently; values compare by name).
inline std::vector<std::map<std::string, std::string>> deterministic_metrics(const fs::path& csv) {
  std::vector<std::map<std::string, std::string>> rows;
  std::ifstream in(csv);
  std::string line;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
    if (header.empty()) {
      header = cells;
      continue;
    }
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < cells.size() && i < header.size(); ++i) {
      const std::string& c = header[i];
      bool timing = c == "wall_time" || c == "steps_per_second" || c.find("seconds") != std::string::npos ||
                    c.find("_time") != std::string::npos;
      if (!timing) row[c] = cells[i];
    }
    rows.push_back(row);
  }
  return rows;
}

// A small cartpole PPO project in `dir`: short episodes (1.5 s = 75 steps, so many finish per
// iteration), 4 envs, a [32, 32] net, a checkpoint every 2 iterations.
inline fs::path cartpole_ppo_project(const fs::path& dir, int iterations) {
  const std::string text = "schema = 1\nname = \"cartpole_ppo\"\n[model]\npath = \"" +
                           (source_root() / "models/cartpole.xml").string() +
                           "\"\n[task]\nname = \"cartpole\"\ninstruction = \"balance the pole\"\nepisode_seconds = 1.5\n"
                           "[sim]\nseed = 3\ncontrol_hz = 50.0\nphysics_hz = 100.0\ndeterministic = true\nnum_envs = 4\n"
                           "[assist]\nupright = false\n[solver]\nname = \"ppo\"\niterations = " +
                           std::to_string(iterations) +
                           "\ncheckpoint_every = 2\neval_episodes = 1\n[solver.ppo]\nrollout_steps = 64\nepochs = 4\n"
                           "minibatches = 2\nlearning_rate = 1e-3\n[solver.ppo.net]\nhidden = [32, 32]\n"
                           "[output]\nvideo = false\n";
  fs::path p = dir / "cartpole_ppo.toml";
  write_text(p, text);
  return p;
}

}  // namespace grove::clitest
