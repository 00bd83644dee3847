#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "engine/reward/program/reward_program.h"
#include "engine/reward/program/state_batches.h"
#include "engine/reward/program/validate_program.h"

using namespace grove::reward;

namespace {
std::string read(const std::string& name) {
  std::ifstream f(std::string(GROVE_TESTDATA_DIR) + "/reward/" + name);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}
ValidationLimits fast() {
  ValidationLimits l;
  l.timeout_s = 8.0;
  l.memory_mb = 3072;
  l.batch_n = 16;
  return l;
}
}  // namespace

TEST(RewardProgram, SeedProgramsCompileAndRunInProcess) {
  auto info = humanoid15_info();
  auto batch = dry_batch(info, 32, 7);
  for (const char* f : {"gpt_o1_boxing.py", "gpt4o_boxing.py", "gemini_boxing.py"}) {
    auto p = RewardProgram::create(read(f), info);
    auto t = p->evaluate(batch);
    EXPECT_EQ(t.total.size(), 32u) << f;
    EXPECT_EQ(t.names.size(), 3u) << f;
    for (auto& v : t.values) EXPECT_EQ(v.size(), 32u);
  }
}

TEST(RewardProgram, CompileErrorIsVerbatimWithOriginalLine) {
  auto info = humanoid15_info();
  std::string src =
      "@torch.jit.script\n"
      "def r(body_pos: torch.Tensor):\n"
      "    x = body_pos[:, 0, 2]\n"
      "    y = undefined_thing + x\n"
      "    return y, {}\n";
  try {
    RewardProgram::create(src, info);
    FAIL() << "should not compile";
  } catch (const ProgramError& e) {
    EXPECT_EQ(e.stage, "compile");
    EXPECT_EQ(e.line, 4) << e.what();
    EXPECT_NE(std::string(e.what()).find("undefined_thing"), std::string::npos);
  }
}

TEST(Validate, GoodAndIdiomaticProgramsPass) {
  auto info = humanoid15_info();
  RewardSandbox box(fast());
  for (const char* f : {"gpt_o1_boxing.py", "gpt4o_boxing.py", "gemini_boxing.py"}) {
    auto r = box.validate(read(f), info);
    EXPECT_TRUE(r.ok) << f << ": " << r.report();
    EXPECT_EQ(r.components.size(), 3u);
  }
}

TEST(Validate, HostileProgramsEndWithinTheirLimits) {
  auto info = humanoid15_info();
  struct Case { const char* src; const char* stage; };
  const Case cases[] = {
      {"def r(body_pos: torch.Tensor):\n    x = body_pos[:, 0, 0]\n    while True:\n        x = x + 1.0\n"
       "    return x, {}\n", "timeout"},
      {"def r(body_pos: torch.Tensor):\n    x = torch.ones(1000000, 1000000)\n"
       "    return x.sum() + body_pos[:, 0, 0], {}\n", "memory"},
      {"def r(body_pos: torch.Tensor):\n    x = body_pos[:, 0, 0] * float('nan')\n    return x, {'x': x}\n", "check"},
      {"def r(body_pos: torch.Tensor):\n    return body_pos[:, 0], {}\n", "check"},
      {"def r(body_pos: torch.Tensor):\n    return r(body_pos)\n", "compile"},
      {"def r(body_pos: torch.Tensor):\n    return body_pos[:, 99, 0], {}\n", "run"},
  };
  auto lim = fast();
  lim.timeout_s = 4.0;
  RewardSandbox box(lim);
  for (const auto& c : cases) {
    auto t0 = std::chrono::steady_clock::now();
    auto r = box.validate(c.src, info);
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_FALSE(r.ok) << c.src;
    EXPECT_EQ(r.stage, c.stage) << c.src << "\n" << r.report();
    // The program's own limit, plus a sandbox restart after the previous kill.
    EXPECT_LT(s, lim.timeout_s + lim.startup_timeout_s) << c.src;
    EXPECT_FALSE(r.error.empty());
  }
}
