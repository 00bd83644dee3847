// Bounded mutation fuzzing of the shipped project files through parse_project() and
// check_project() (issue #21): every mutant ends in a ProjectError or a Project whose check
// returns messages; nothing else escapes, nothing crashes, messages stay short.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "engine/project/project_error.h"
#include "engine/project/project_file.h"
#include "tests/temp_cleanup.h"

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string mutate(std::string s, std::mt19937& rng) {
  static const char* chunks[] = {"[", "]", "{", "}", ".", "=", "\"", "'''", "\n", "#", ",", "a.b.c",
                                 "1e308", "-1", "0", "nan", "inf", "2e9", "[[x]]", "= {a = {b = 1}}"};
  for (int e = 1 + (int)(rng() % 4); e > 0 && !s.empty(); --e) {
    size_t pos = rng() % s.size();
    switch (rng() % 5) {
      case 0: s.erase(pos, 1 + rng() % 10); break;
      case 1: s.insert(pos, chunks[rng() % std::size(chunks)]); break;
      case 2: s[pos] = "[]{}.=\"',\n#0123456789"[rng() % 22]; break;
      case 3: s.insert(pos, std::string(1 + rng() % 200, "[{."[rng() % 3])); break;
      case 4: s.insert(rng() % s.size(), s.substr(pos, 1 + rng() % 60)); break;
    }
  }
  return s;
}

}  // namespace

TEST(ProjectFuzz, MutatedProjectsNeverCrash) {
  std::mt19937 rng(7);
  int tried = 0, parsed = 0, errors = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(4);
  for (const auto& entry : fs::directory_iterator(std::string(GROVE_SOURCE_DIR) + "/projects")) {
    if (entry.path().extension() != ".toml") continue;
    const std::string base = slurp(entry.path());
    const std::string virt = (fs::path(GROVE_SOURCE_DIR) / "projects" / ("mut_" + entry.path().filename().string())).string();
    for (int it = 0; it < 400 && std::chrono::steady_clock::now() < deadline; ++it, ++tried) {
      std::string s = mutate(base, rng);
      try {
        grove::project::Project p = grove::project::parse_project(s, virt);
        for (const std::string& m : grove::project::check_project(p)) ASSERT_LT(m.size(), 1000u) << m;
        ++parsed;
      } catch (const grove::project::ProjectError& e) {
        ++errors;
        ASSERT_LT(std::string(e.what()).size(), 2000u) << std::string(e.what()).substr(0, 500);
      } catch (const std::exception& e) {
        FAIL() << "unexpected exception: " << e.what() << "\n" << s.substr(0, 1000);
      }
    }
  }
  EXPECT_GT(tried, 200);
  EXPECT_GT(errors, 0);
  EXPECT_GT(parsed, 0);
}

// The settings the probe found accepted although a run could not finish with them: each is
// refused by check_project() naming the file, the key's line and the key.
TEST(ProjectFuzz, MeaninglessSettingsAreRefusedWithTheirLine) {
  fs::path dir = fs::temp_directory_path() / ("grove_settings_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  grove::test::TempCleanup::remove_at_exit(dir);
  struct Case {
    const char* toml;
    const char* key;
  } cases[] = {
      {"[solver.ppo]\ngamma = 2.0\n", "solver.ppo.gamma"},
      {"[solver]\ncheckpoint_every = 0\n", "solver.checkpoint_every"},
      {"[solver]\ncheckpoint_every = -1\n", "solver.checkpoint_every"},
      {"[solver]\neval_episodes = 2000000000\n", "solver.eval_episodes"},
      {"[sim]\ncontrol_hz = 1e-300\n", "sim.control_hz"},
      {"[solver.ppo]\nlearning_rate = -0.001\n", "solver.ppo.learning_rate"},
      {"[solver.ppo.net]\nhidden = [100000000]\n", "solver.ppo.net.hidden"},
      {"[solver.sac]\nreplay_capacity = 2000000000\n", "solver.sac.replay_capacity"},
      {"[solver.mpc]\nrollouts = 4096\nhorizon = 60.0\n", "solver.mpc.rollouts"},  // 7.6 GB before
  };
  int i = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.toml);
    const fs::path file = dir / ("p" + std::to_string(i++) + ".toml");
    std::ofstream(file) << "schema = 1\n" << c.toml;
    const std::string want = file.string() + ":3: " + c.key;
    grove::project::Project p;
    try {
      p = grove::project::load_project(file.string());
    } catch (const grove::project::ProjectError& e) {
      // Refused while reading (an integer out of its type's range): must name file, line and key.
      EXPECT_NE(std::string(e.what()).find(file.string() + ":3"), std::string::npos) << e.what();
      continue;
    }
    bool found = false;
    std::string all;
    for (const std::string& m : grove::project::check_project(p)) {
      all += m + "\n";
      if (m.find(want) != std::string::npos) found = true;
    }
    EXPECT_TRUE(found) << "want '" << want << "' in:\n" << all;
  }
}
