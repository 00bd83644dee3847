// Bounded mutation fuzzing of the shipped models through the whole path the CLI takes:
// importer -> validation -> World -> 50 steps (issue #21). Numeric mutations put hostile
// values (1e308, subnormals, huge masses, zero) where numbers are, the way the probe that
// found the aborts did. Every input ends in a ModelError, or a World that steps and reports
// Diverged instead of leaking NaN; no other exception, no abort. The fuzz/regressions files
// of the libFuzzer targets replay here too. Runs in a few seconds.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "engine/model/model_loader.h"
#include "engine/sim/ode_runtime.h"
#include "engine/sim/world.h"

namespace grove::sim {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Number tokens (offset, length) in the text.
std::vector<std::pair<size_t, size_t>> numbers(const std::string& s) {
  std::vector<std::pair<size_t, size_t>> out;
  for (size_t i = 0; i < s.size();) {
    bool start = (std::isdigit((unsigned char)s[i]) || s[i] == '-' || s[i] == '.') &&
                 (i == 0 || s[i - 1] == ' ' || s[i - 1] == '"' || s[i - 1] == '\'');
    if (!start) {
      ++i;
      continue;
    }
    size_t j = i + 1;
    while (j < s.size() && (std::isdigit((unsigned char)s[j]) || s[j] == '.' || s[j] == 'e' || s[j] == '-' || s[j] == '+'))
      ++j;
    out.emplace_back(i, j - i);
    i = j;
  }
  return out;
}

struct Outcome {
  int errors = 0, simulated = 0, diverged = 0, faults = 0;
};

// Loads and, when valid, simulates one model text. Fails the test on anything unexpected.
void run_one(const std::string& text, const std::string& name, Outcome* o) {
  std::shared_ptr<const model::ModelSpec> spec;
  try {
    spec = std::make_shared<const model::ModelSpec>(model::load_model_from_string(text, name));
  } catch (const model::ModelError& e) {
    ++o->errors;
    ASSERT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    ASSERT_LT(std::string(e.what()).size(), 2000u);
    return;
  } catch (const std::exception& e) {
    FAIL() << "unexpected exception from the importer: " << e.what() << "\n" << text.substr(0, 2000);
  }
  try {
    World w(spec);
    std::vector<double> ctrl(w.actuator_count(), 0.7);
    w.set_controls(ctrl, ControlMode::Position);
    for (int i = 0; i < 50; ++i)
      if (w.step() == Status::Diverged) {
        ++o->diverged;
        w.reset();
      }
    for (float v : w.body_states()) ASSERT_TRUE(std::isfinite(v));
    o->faults += w.ode_faults();
    ++o->simulated;
  } catch (const std::invalid_argument&) {
    ++o->errors;  // World's documented refusal
  } catch (const std::exception& e) {
    FAIL() << "unexpected exception from the World: " << e.what() << "\n" << text.substr(0, 2000);
  }
}

TEST(HostileModelFuzz, NumericMutationsOfShippedModels) {
  set_ode_message_sink({});  // ODE warnings are expected here
  const char* hostile[] = {"1e308", "-1e308", "4.9e-324", "1e-300", "0", "-0", "1e9", "-1e9", "1e-9",
                           "3.4e38", "2.2250738585072014e-308", "1e5", "-1"};
  std::mt19937 rng(2112);
  Outcome o;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(6);
  int tried = 0;
  for (const char* file : {"cartpole.xml", "ant.xml", "humanoid15.xml", "quadruped.xml"}) {
    const std::string base = slurp(fs::path(GROVE_SOURCE_DIR) / "models" / file);
    const auto nums = numbers(base);
    ASSERT_GT(nums.size(), 10u) << file;
    for (int it = 0; it < 150 && std::chrono::steady_clock::now() < deadline; ++it, ++tried) {
      std::string s = base;
      // 1-3 replacements, from the back so earlier offsets stay valid
      std::vector<size_t> picks;
      for (int k = 1 + (int)(rng() % 3); k > 0; --k) picks.push_back(rng() % nums.size());
      std::sort(picks.rbegin(), picks.rend());
      for (size_t p : picks) s.replace(nums[p].first, nums[p].second, hostile[rng() % std::size(hostile)]);
      run_one(s, std::string("mut_") + file, &o);
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
  EXPECT_GT(tried, 100);
  EXPECT_GT(o.errors, 0);     // the bounds reject some
  EXPECT_GT(o.simulated, 0);  // and many mutants are still valid models that must simulate
  RecordProperty("tried", tried);
  RecordProperty("faults", o.faults);
}

// Crashes the libFuzzer targets found once (fuzz/regressions/) and the hand-made hostile models.
TEST(HostileModelFuzz, RegressionFixturesReplay) {
  set_ode_message_sink({});
  Outcome o;
  int n = 0;
  for (const char* dir : {"fuzz/regressions/fuzz_mjcf", "fuzz/regressions/fuzz_urdf", "tests/testdata/models/bad"}) {
    fs::path d = fs::path(GROVE_SOURCE_DIR) / dir;
    if (!fs::exists(d)) continue;
    for (const auto& e : fs::directory_iterator(d)) {
      if (!e.is_regular_file() || e.path().filename() == "EXPECTED.txt") continue;
      run_one(slurp(e.path()), e.path().filename().string(), &o);
      if (::testing::Test::HasFatalFailure()) return;
      ++n;
    }
  }
  EXPECT_GT(n, 40);
}

}  // namespace
}  // namespace grove::sim
