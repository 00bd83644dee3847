// Acceptance 1: the LLM author against a local fake OpenAI-compatible server.
#ifndef CPPHTTPLIB_OPENSSL_SUPPORT
#define CPPHTTPLIB_OPENSSL_SUPPORT  // the same httplib layout as grove_reward
#endif
#include <httplib.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "engine/reward/author/llm_author.h"
#include "tests/sanitizer_slowdown.h"

using namespace grove::reward;
namespace fs = std::filesystem;

namespace {
const char* kKey = "sk-test-SECRET-0123456789abcdef";

const char* kGood =
    "Here is the reward:\n```python\n"
    "def compute_reward(body_pos: torch.Tensor, body_vel: torch.Tensor) -> Tuple[torch.Tensor, Dict[str, torch.Tensor]]:\n"
    "    head_pos = body_pos[:, 2, :]\n"
    "    height_temp = 0.5\n"
    "    height = torch.exp(-torch.abs(head_pos[:, 2] - 1.6) / height_temp)\n"
    "    return height, {\"height\": height}\n```\n";
const char* kIdioms =
    "```python\n@torch.jit.script\ndef compute_llm_reward(self):\n"
    "    body_pos = self.infos[\"state_embeds\"][:, :15, :3]\n"
    "    lh = body_pos[:, SMPL_BONE_ORDER_NAMES.index(\"left_hand\"), :]\n"
    "    rh = body_pos[:, SMPL_BONE_ORDER_NAMES.index(\"right_hand\"), :]\n"
    "    d = torch.norm(lh - rh, dim=1)\n"
    "    up = torch.tensor([0.0, 0.0, 1.0], device=self.device)\n"
    "    t = 0.2\n"
    "    r = torch.exp(-d / t) + (lh * up).sum(dim=1)\n"
    "    return r\n```";

struct FakeServer {
  httplib::Server svr;
  int port = 0;
  std::thread th;
  std::atomic<int> calls{0};
  std::map<std::string, int> per_model;
  std::mutex mu;
  std::string last_auth;
  FakeServer() {
    svr.Post("/v1/chat/completions", [this](const httplib::Request& req, httplib::Response& res) {
      ++calls;
      auto j = nlohmann::json::parse(req.body);
      std::string model = j["model"];
      std::string last = j["messages"].back()["content"];
      bool feedback = last.find("could not be used") != std::string::npos;
      int n;
      {
        std::lock_guard<std::mutex> l(mu);
        n = ++per_model[model];
        last_auth = req.get_header_value("Authorization");
      }
      auto reply = [&](const std::string& content) {
        nlohmann::json out = {{"id", "x"}, {"object", "chat.completion"},
                              {"choices", {{{"index", 0}, {"message", {{"role", "assistant"}, {"content", content}}}}}}};
        res.set_content(out.dump(), "application/json");
      };
      auto fix_or = [&](const std::string& bad) { reply(feedback ? kGood : bad); };
      if (model == "good") reply(kGood);
      else if (model == "idioms") reply(kIdioms);
      else if (model == "syntax") fix_or("```python\ndef compute_reward(body_pos: torch.Tensor):\n    x = (body_pos[:, 0, 2]\n    return x, {}\n```");
      else if (model == "signature") fix_or("```python\ndef compute_reward(root_states: torch.Tensor, actions: torch.Tensor):\n    return root_states[:, 0], {}\n```");
      else if (model == "nan") fix_or("```python\ndef compute_reward(body_pos: torch.Tensor):\n    r = torch.log(body_pos[:, 0, 2] - 100.0)\n    return r, {\"r\": r}\n```");
      else if (model == "loop") fix_or("```python\ndef compute_reward(body_pos: torch.Tensor):\n    x = body_pos[:, 0, 2]\n    while True:\n        x = x * 1.0\n    return x, {}\n```");
      else if (model == "alloc") fix_or("```python\ndef compute_reward(body_pos: torch.Tensor):\n    big = torch.ones(1000000, 1000000)\n    return body_pos[:, 0, 2] + big.sum(), {}\n```");
      else if (model == "prose") reply("I would reward the character for raising its arms, using the hand heights.");
      else if (model == "truncated") res.set_content("{\"choices\": [{\"message\": {\"content\": \"def f(", "application/json");
      else if (model == "429") {
        if (n == 1) { res.status = 429; res.set_content("{\"error\": \"rate limited\"}", "application/json"); }
        else reply(kGood);
      } else if (model == "500") { res.status = 500; res.set_content("{\"error\": \"boom\"}", "application/json"); }
      else if (model == "slow") { std::this_thread::sleep_for(std::chrono::milliseconds(1500)); reply(kGood); }
      else { res.status = 404; }
    });
    port = svr.bind_to_any_port("127.0.0.1");
    th = std::thread([this] { svr.listen_after_bind(); });
    while (!svr.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ~FakeServer() {
    svr.stop();
    th.join();
  }
};

std::string read_all(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

class LlmAuthorTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { server_ = new FakeServer(); }
  static void TearDownTestSuite() { delete server_; }
  void SetUp() override {
    setenv("GROVE_TEST_LLM_KEY", kKey, 1);
    run_ = fs::path(GROVE_BINARY_DIR) / "test_runs" / "llm" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(run_);
  }
  LlmConfig config(const std::string& model) {
    LlmConfig c;
    c.base_url = "http://127.0.0.1:" + std::to_string(server_->port) + "/v1";
    c.model = model;
    c.samples = 1;
    c.max_rounds = 2;
    c.timeout_s = 5.0;
    c.max_retries = 2;
    c.backoff_initial_s = 0.05;
    c.backoff_max_s = 0.2;
    c.api_key_env = "GROVE_TEST_LLM_KEY";
    c.run_dir = (run_ / "run").string();
    c.cache_dir = (run_ / "run" / "cache").string();
    // A good program validates in about 1 s here; 3 s was too tight beside a parallel test run
    // (BrokenProgramsGetFeedbackAndRecover's round 2 failed under load). The "loop" case
    // waits the whole timeout once.
    c.validation_timeout_s = 6.0;
    return c;
  }
  // Transcript written, and the key in no file under the run folder.
  void check_run_folder() {
    ASSERT_TRUE(fs::exists(run_ / "run" / "llm_transcript.jsonl"));
    for (const auto& e : fs::recursive_directory_iterator(run_)) {
      if (e.is_regular_file()) {
        EXPECT_EQ(read_all(e.path()).find(kKey), std::string::npos) << e.path();
      }
    }
  }
  AuthorResult run(const LlmConfig& c, double limit_s) {
    LlmAuthor a(c);
    auto t0 = std::chrono::steady_clock::now();
    auto r = a.author("raise both arms", humanoid15_info());
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(s, grove::test::scaled_seconds(limit_s));  // limit_s is the Release bound
    check_run_folder();
    return r;
  }
  static FakeServer* server_;
  fs::path run_;
};
FakeServer* LlmAuthorTest::server_ = nullptr;

bool has_cache(const fs::path& run) {
  fs::path d = run / "run" / "cache";
  return fs::exists(d) && !fs::is_empty(d);
}
}  // namespace

TEST(ExtractCode, FencedPlainAndNone) {
  EXPECT_NE(extract_code("text\n```python\ndef f(x):\n    return x\n```\nmore").find("def f"), std::string::npos);
  EXPECT_NE(extract_code("def g(body_pos):\n    return body_pos\nThat is all.").find("def g"), std::string::npos);
  EXPECT_EQ(extract_code("no code here"), "");
}

TEST_F(LlmAuthorTest, GoodCodeAndCacheAndKeyHeader) {
  auto r = run(config("good"), 15);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(has_cache(run_));
  EXPECT_EQ(server_->last_auth, std::string("Bearer ") + kKey);
  // The second time comes from the cache: no request.
  int before = server_->calls;
  auto again = run(config("good"), 15);
  EXPECT_TRUE(again.ok);
  EXPECT_EQ(server_->calls.load(), before);
}

TEST_F(LlmAuthorTest, IdiomsAreNormalised) {
  auto r = run(config("idioms"), 15);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_FALSE(r.validation.normalization.rewrites.empty());
}

TEST_F(LlmAuthorTest, BrokenProgramsGetFeedbackAndRecover) {
  for (const char* m : {"syntax", "signature", "nan", "loop", "alloc"}) {
    SCOPED_TRACE(m);
    run_ = run_.parent_path() / (std::string("Broken_") + m);
    fs::remove_all(run_);
    auto r = run(config(m), 20);
    EXPECT_TRUE(r.ok) << r.message;  // round 2 after feedback
    std::string t = read_all(run_ / "run" / "llm_transcript.jsonl");
    EXPECT_NE(t.find("\"event\":\"feedback\""), std::string::npos);
    EXPECT_TRUE(has_cache(run_));
  }
}

TEST_F(LlmAuthorTest, ProseAndTruncatedJsonFailClearly) {
  auto p = run(config("prose"), 15);
  EXPECT_FALSE(p.ok);
  EXPECT_NE(p.message.find("no code"), std::string::npos) << p.message;
  run_ = run_.parent_path() / "Truncated";
  fs::remove_all(run_);
  auto t = run(config("truncated"), 15);
  EXPECT_FALSE(t.ok);
  EXPECT_NE(t.message.find("not a valid chat-completions JSON"), std::string::npos) << t.message;
}

TEST_F(LlmAuthorTest, RetriesThenSucceedsOrGivesUp) {
  auto ok = run(config("429"), 15);
  EXPECT_TRUE(ok.ok) << ok.message;
  run_ = run_.parent_path() / "Always500";
  fs::remove_all(run_);
  auto bad = run(config("500"), 10);
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.message.find("unavailable"), std::string::npos) << bad.message;
  EXPECT_NE(bad.message.find("500"), std::string::npos);
  EXPECT_TRUE(bad.unavailable);  // the CLI's exit 4 (issue #21)
  // An endpoint refusing us as a client (unknown model: 404) is unavailable at once too.
  run_ = run_.parent_path() / "NoSuchModel";
  fs::remove_all(run_);
  auto missing = run(config("no-such-model"), 10);
  EXPECT_FALSE(missing.ok);
  EXPECT_TRUE(missing.unavailable) << missing.message;
  EXPECT_NE(missing.message.find("HTTP 404"), std::string::npos) << missing.message;
  run_ = run_.parent_path() / "Slow";
  fs::remove_all(run_);
  auto c = config("slow");
  c.timeout_s = 0.5;
  c.max_retries = 1;
  auto slow = run(c, 10);
  EXPECT_FALSE(slow.ok);
  EXPECT_NE(slow.message.find("timeout"), std::string::npos) << slow.message;
}
