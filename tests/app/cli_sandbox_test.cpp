// Issue 20 through the binary: untrusted programs from files are refused at check time
// or stopped at run time within their limits (never a hang, never a crash), print()
// cannot reach the JSON of `reward eval`, the LLM cache can be bypassed and cleared,
// and `grove bench reward` reports sandboxed beside in-process cost.
#ifndef CPPHTTPLIB_OPENSSL_SUPPORT
#define CPPHTTPLIB_OPENSSL_SUPPORT  // the same httplib layout as grove_reward
#endif
#include <httplib.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/reward/program/reward_inputs.h"
#include "engine/sim/state_csv.h"
#include "tests/app/cli_test_util.h"
#include "tests/sanitizer_slowdown.h"
#include "engine/model/body_state.h"

using namespace grove::clitest;
using Clock = std::chrono::steady_clock;
using grove::test::scaled_seconds;  // wall-clock bounds: Release values, scaled under ASan

namespace {
fs::path write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p;
}
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

TEST(CliSandbox, CheckRefusesFileWritesAndPrintsNamingOpAndLine) {
  fs::path dir = temp_dir("sandbox");
  fs::path canary = write(dir / "victim.txt", "canary\n");
  fs::path save = write(dir / "save.py", "def compute_reward(body_pos: torch.Tensor):\n    h = body_pos[:, 2, 2]\n"
                                         "    torch.save(body_pos, '" + canary.string() + "')\n    return h, {'h': h}\n");
  CliResult r = run_grove("reward check '" + save.string() + "'");
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("aten::save"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("line 3"), std::string::npos) << r.output;
  EXPECT_EQ(read_text(canary), "canary\n");
  // eval: refused before it runs; stdout carries no program output.
  fs::path pr = write(dir / "print.py", "def compute_reward(body_pos: torch.Tensor):\n    h = body_pos[:, 2, 2]\n"
                                        "    print('LEAKED')\n    return h, {'h': h}\n");
  // Three frames of the rest pose.
  const auto info = grove::reward::humanoid15_info();
  fs::path states = dir / "states.csv";
  {
    grove::sim::StateCsvWriter w(states.string(), info.body_names);
    std::vector<float> row(info.body_names.size() * grove::model::kBodyStateWidth, 0.0f);
    for (size_t b = 0; b < info.body_names.size(); ++b) {
      for (int k = 0; k < 3; ++k) row[grove::model::body_index(b, grove::model::body_state::kPos + k)] = static_cast<float>(info.rest_pos[b][k]);
      row[grove::model::body_index(b, grove::model::body_state::kQuatW)] = 1.0f;
    }
    for (int i = 0; i < 3; ++i) w.write(i, i / 30.0, row.data());
    w.close();
  }
  CliResult e = run_grove("reward eval '" + pr.string() + "' --states '" + states.string() + "'");
  EXPECT_NE(e.code, 0);
  EXPECT_EQ(e.output.find("LEAKED"), std::string::npos) << e.output;
  EXPECT_NE(e.output.find("prim::Print"), std::string::npos) << e.output;
  // A good program evaluates (in the sandbox) to clean JSON.
  fs::path ok = write(dir / "ok.py", "def compute_reward(body_pos: torch.Tensor):\n    h = body_pos[:, 2, 2]\n"
                                     "    return h, {'h': h}\n");
  CliResult ev = run_grove("reward eval '" + ok.string() + "' --states '" + states.string() + "'");
  EXPECT_EQ(ev.code, 0) << ev.output;
  EXPECT_EQ(nlohmann::json::parse(ev.output).at("frames"), 3) << ev.output;  // nothing but the JSON
  // A good program checks ok and says which isolation layers the sandbox has.
  fs::path good = write(dir / "good.py", "def compute_reward(body_pos: torch.Tensor):\n    h = body_pos[:, 2, 2]\n"
                                         "    return h, {'h': h}\n");
  CliResult g = run_grove("reward check '" + good.string() + "'");
  EXPECT_EQ(g.code, 0) << g.output;
  EXPECT_NE(g.output.find("sandbox: seccomp"), std::string::npos) << g.output;
  fs::remove_all(dir);
}

TEST(CliSandbox, HugeSourceIsRefusedAtOnce) {
  fs::path dir = temp_dir("sandbox");
  fs::path huge = dir / "huge.py";
  {
    std::ofstream f(huge);
    f << "def compute_reward(body_pos):\n";
    for (int i = 0; i < 200000; ++i) f << "    x" << i << " = body_pos[:, 0, 0] * 1.0 + 0.0 * 3.14159265358979\n";
  }
  auto t0 = Clock::now();
  CliResult r = run_grove("reward check '" + huge.string() + "'");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("bytes"), std::string::npos) << r.output;
  EXPECT_LT(since(t0), scaled_seconds(5.0));
  fs::remove_all(dir);
}

TEST(CliSandbox, RunOfABatchSizeBranchEndsWithATimeoutNotAHang) {
  fs::path dir = temp_dir("sandbox");
  // Passes every dry run (64 envs, slices of 1 and 5), loops on the planner's rollout batch.
  write(dir / "branch.py", "def compute_reward(body_pos: torch.Tensor):\n    h = body_pos[:, 2, 2]\n"
                           "    n = body_pos.shape[0]\n    if n != 64 and n != 1 and n != 5:\n"
                           "        while True:\n            h = h + 1.0\n    return h, {'h': h}\n");
  std::string project = read_text(source_root() / "projects/quickstart.toml");
  const std::string model = "path = \"../models/humanoid15.xml\"";
  project.replace(project.find(model), model.size(), "path = \"" + (source_root() / "models/humanoid15.xml").string() + "\"");
  project.replace(project.find("dir = \"../runs\""), 15, "dir = \"runs\"");
  project.replace(project.find("styles = [\"sim\", \"studio\"]"), 26, "styles = [\"sim\"]");
  project += "\n[reward]\nprogram = \"branch.py\"\n";
  write(dir / "hostile.toml", project);
  auto t0 = Clock::now();
  CliResult r = run_grove("run '" + (dir / "hostile.toml").string() + "' --seconds 2 -q --out '" + (dir / "out").string() + "'");
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("time limit of 10 s"), std::string::npos) << r.output;
  EXPECT_LT(since(t0), scaled_seconds(90.0));
  fs::remove_all(dir);
}

TEST(CliSandbox, TrainingWithAProgramThatLoopsOnceFallenEndsWithTheCause) {
  fs::path dir = temp_dir("sandbox");
  // Standing poses (every dry run) pass; a fallen character (PPO's first episodes) loops.
  write(dir / "fallen.py", "def compute_reward(body_pos: torch.Tensor):\n    h = body_pos[:, 2, 2]\n"
                           "    if bool(h.min() < 0.6):\n        while True:\n            h = h + 1.0\n"
                           "    return h, {'h': h}\n");
  std::string project = read_text(source_root() / "projects/bow_ppo.toml");
  auto set = [&](const std::string& from, const std::string& to) {
    ASSERT_NE(project.find(from), std::string::npos) << from;
    project.replace(project.find(from), from.size(), to);
  };
  set("path = \"../models/humanoid15.xml\"", "path = \"" + (source_root() / "models/humanoid15.xml").string() + "\"");
  set("dir = \"../runs\"", "dir = \"runs\"");
  set("author = \"offline\"", "program = \"fallen.py\"");
  set("num_envs = 16", "num_envs = 2");
  if (project.find("upright = true") != std::string::npos) set("upright = true", "upright = false");
  write(dir / "rl.toml", project);
  auto t0 = Clock::now();
  CliResult r = run_grove("run '" + (dir / "rl.toml").string() + "' --iterations 6 --no-video");
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("training failed"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("time limit of 10 s"), std::string::npos) << r.output;
  EXPECT_LT(since(t0), scaled_seconds(120.0));
  fs::remove_all(dir);
}

TEST(CliSandbox, BenchRewardReportsSandboxedBesideInProcess) {
  CliResult r = run_grove("bench reward --reps 2");
  ASSERT_EQ(r.code, 0) << r.output;
  auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  std::vector<int> sizes;
  for (const auto& row : j.at("sizes")) {
    sizes.push_back(row.at("n"));
    EXPECT_GT(row.at("offline_bow_seconds_per_step").get<double>(), 0.0);
    EXPECT_GT(row.at("offline_bow_sandboxed_seconds_per_step").get<double>(), 0.0);
    EXPECT_GT(row.at("llm_style_sandboxed_seconds_per_step").get<double>(), 0.0);
  }
  EXPECT_EQ(sizes, (std::vector<int>{64, 1024, 4096}));
  EXPECT_NE(j.at("sandbox_isolation").get<std::string>().find("seccomp"), std::string::npos);
}

TEST(CliSandbox, AuthorNoCacheAndCacheClearAgainstALocalEndpoint) {
  httplib::Server svr;
  std::atomic<int> calls{0};
  svr.Post("/v1/chat/completions", [&](const httplib::Request&, httplib::Response& res) {
    ++calls;
    const std::string code = "```python\ndef compute_reward(body_pos: torch.Tensor):\n    h = body_pos[:, 2, 2]\n"
                             "    return h, {'h': h}\n```\n";
    nlohmann::json out = {{"choices", {{{"message", {{"role", "assistant"}, {"content", code}}}}}}};
    res.set_content(out.dump(), "application/json");
  });
  const int port = svr.bind_to_any_port("127.0.0.1");
  std::thread th([&] { svr.listen_after_bind(); });
  while (!svr.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  fs::path dir = temp_dir("sandbox");
  const std::string base = "reward author \"stand tall\" --author llm --llm-base-url http://127.0.0.1:" +
                           std::to_string(port) + "/v1 --llm-model fake --llm-api-key-env '' --llm-samples 1 --run-dir '" +
                           dir.string() + "'";
  for (int i = 0; i < 2; ++i) EXPECT_EQ(run_grove(base + " --no-cache").code, 0);
  EXPECT_EQ(calls.load(), 2);
  EXPECT_FALSE(fs::exists(dir / "llm_cache")) << "--no-cache wrote a cache";
  for (int i = 0; i < 2; ++i) EXPECT_EQ(run_grove(base).code, 0);
  EXPECT_EQ(calls.load(), 3);  // the second one came from the cache
  CliResult c = run_grove("reward cache clear --run-dir '" + dir.string() + "'");
  EXPECT_NE(c.output.find("removed 1 cached reply"), std::string::npos) << c.output;
  EXPECT_EQ(run_grove(base).code, 0);
  EXPECT_EQ(calls.load(), 4);
  svr.stop();
  th.join();
  fs::remove_all(dir);
}

TEST(CliSandbox, CacheClearAndNoCacheFlag) {
  fs::path dir = temp_dir("sandbox");
  fs::create_directories(dir / "llm_cache");
  const std::string entry(64, 'a');
  write(dir / "llm_cache" / (entry + ".json"), "{}");
  write(dir / "llm_cache" / "keep.txt", "mine");
  CliResult r = run_grove("reward cache clear --run-dir '" + dir.string() + "'");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("removed 1 cached reply"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "llm_cache" / (entry + ".json")));
  EXPECT_TRUE(fs::exists(dir / "llm_cache" / "keep.txt"));
  CliResult h = run_grove("reward author --help");
  EXPECT_NE(h.output.find("--no-cache"), std::string::npos) << h.output;
  EXPECT_NE(run_grove("reward cache clear").code, 0);
  fs::remove_all(dir);
}
