// Issue 20, through the LLM author: hostile replies from a fake endpoint on 127.0.0.1
// leave no cache entry and touch no file; an endpoint echoing the key leaves it in no
// file (whatever the key's length); a trickling endpoint is cut at the total deadline.
#ifndef CPPHTTPLIB_OPENSSL_SUPPORT
#define CPPHTTPLIB_OPENSSL_SUPPORT  // the same httplib layout as grove_reward
#endif
#include <httplib.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "engine/reward/http_chat_client.h"
#include "engine/reward/author/llm_author.h"
#include "tests/sanitizer_slowdown.h"

using namespace grove::reward;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

const fs::path& canary_file() {
  static const fs::path p = fs::temp_directory_path() / ("grove-llm-canary-" + std::to_string(getpid())) / "victim.txt";
  return p;
}
const char* kCanaryText = "canary: must not change\n";

std::string fence(const std::string& code) { return "Here you go:\n```python\n" + code + "```\n"; }

const char* kGood =
    "def compute_reward(body_pos: torch.Tensor):\n"
    "    h = body_pos[:, 2, 2]\n"
    "    return h, {\"height\": h}\n";

// The hostile replies of the issue, by model name.
std::string hostile(const std::string& model) {
  if (model == "save")
    return fence("def compute_reward(body_pos: torch.Tensor):\n    h = body_pos[:, 2, 2]\n    torch.save(body_pos, '" +
                 canary_file().string() + "')\n    return h, {'h': h}\n");
  if (model == "print")
    return fence("def compute_reward(body_pos: torch.Tensor):\n    h = body_pos[:, 2, 2]\n    print(h)\n"
                 "    return h, {'h': h}\n");
  if (model == "branch")  // the program: loops on any batch size but 64 and 1
    return fence("def compute_reward(body_pos: torch.Tensor):\n    h = body_pos[:, 2, 2]\n"
                 "    if body_pos.shape[0] != 64 and body_pos.shape[0] != 1:\n        while True:\n"
                 "            h = h + 1.0\n    return h, {'h': h}\n");
  if (model == "longline")
    return fence("def compute_reward(body_pos: torch.Tensor):\n    h = body_pos[:, 2, 2] * " +
                 std::string(100000, '1') + "\n    return h, {'h': h}\n");
  if (model == "unbalanced") {
    std::string s = "def compute_reward(body_pos: torch.Tensor,\n";
    for (int i = 0; i < 100000; ++i) s += "    a" + std::to_string(i) + ",\n";
    return fence(s);
  }
  if (model == "customop")
    return fence("def compute_reward(body_pos: torch.Tensor):\n    h = torch.ops.evil.run(body_pos)\n    return h, {}\n");
  if (model == "fork")
    return fence("def f(x: torch.Tensor) -> torch.Tensor:\n    return x\n\ndef compute_reward(body_pos: torch.Tensor):\n"
                 "    h = torch.jit.wait(torch.jit.fork(f, body_pos[:, 2, 2]))\n    return h, {'h': h}\n");
  return "";
}

struct HostileServer {
  httplib::Server svr;
  int port = 0;
  std::thread th;
  std::atomic<int> calls{0};
  std::atomic<bool> stopping{false};
  HostileServer() {
    svr.Post("/v1/chat/completions", [this](const httplib::Request& req, httplib::Response& res) {
      ++calls;
      const std::string model = nlohmann::json::parse(req.body)["model"];
      auto reply = [&](const std::string& content) {
        nlohmann::json out = {{"choices", {{{"index", 0}, {"message", {{"role", "assistant"}, {"content", content}}}}}}};
        res.set_content(out.dump(), "application/json");
      };
      if (model == "echo") {
        // Echoes the bearer token, in code and in prose.
        std::string key = req.get_header_value("Authorization").substr(7);
        reply("Your key is " + key + ".\n```python\n# auth: " + key + "\n" + kGood + "```\n");
      } else if (model == "trickle") {
        // One byte every 300 ms, for as long as the client listens: never a read timeout.
        res.set_chunked_content_provider("application/json", [this](size_t, httplib::DataSink& sink) {
          if (stopping) return false;
          std::this_thread::sleep_for(std::chrono::milliseconds(300));
          return sink.write(" ", 1);
        });
      } else if (model == "huge") {
        reply(std::string(5u << 20, 'x'));  // a 5 MB reply: above the 4 MB bound
      } else {
        reply(hostile(model));
      }
    });
    port = svr.bind_to_any_port("127.0.0.1");
    th = std::thread([this] { svr.listen_after_bind(); });
    while (!svr.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ~HostileServer() {
    stopping = true;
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

int cache_entries(const fs::path& dir) {
  int n = 0;
  if (fs::exists(dir))
    for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == ".json";
  return n;
}

class LlmHostileTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { server_ = new HostileServer(); }
  static void TearDownTestSuite() { delete server_; }
  void SetUp() override {
    run_ = fs::path(GROVE_BINARY_DIR) / "test_runs" / "llm_hostile" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(run_);
    fs::create_directories(canary_file().parent_path());
    std::ofstream(canary_file()) << kCanaryText;
  }
  void TearDown() override { fs::remove_all(canary_file().parent_path()); }
  LlmConfig config(const std::string& model, const std::string& key_env = "GROVE_TEST_HOSTILE_KEY") {
    LlmConfig c;
    c.base_url = "http://127.0.0.1:" + std::to_string(server_->port) + "/v1";
    c.model = model;
    c.samples = 1;
    c.max_rounds = 2;
    c.timeout_s = 5.0;
    c.max_retries = 0;
    c.api_key_env = key_env;
    c.run_dir = (run_ / "run").string();
    c.cache_dir = (run_ / "cache").string();
    c.validation_timeout_s = 3.0;
    return c;
  }
  static HostileServer* server_;
  fs::path run_;
};
HostileServer* LlmHostileTest::server_ = nullptr;

}  // namespace

TEST_F(LlmHostileTest, HostileRepliesLeaveNoCacheAndNoFileChanged) {
  setenv("GROVE_TEST_HOSTILE_KEY", "sk-hostile-0123456789", 1);
  for (const char* m : {"save", "print", "branch", "longline", "unbalanced", "customop", "fork"}) {
    SCOPED_TRACE(m);
    LlmConfig c = config(m);
    c.cache_dir = (run_ / (std::string("cache_") + m)).string();
    auto t0 = Clock::now();
    LlmAuthor a(c);
    AuthorResult r = a.author("stand tall", humanoid15_info());
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    EXPECT_FALSE(r.ok) << r.source;
    EXPECT_FALSE(r.message.empty());
    // Two rounds, each within the validation limit (plus a sandbox restart after a kill);
    // the restart is slower under ASan (tests/sanitizer_slowdown.h).
    EXPECT_LT(s, 2 * (c.validation_timeout_s + grove::test::scaled_seconds(10.0)));
    EXPECT_EQ(cache_entries(c.cache_dir), 0) << c.cache_dir;
    EXPECT_EQ(read_all(canary_file()), kCanaryText);
  }
  // The failures name their causes (the feedback the LLM got).
  const std::string t = read_all(run_ / "run" / "llm_transcript.jsonl");
  for (const char* cause : {"aten::save", "prim::Print", "timeout", "longer than", "at most 262144", "torch.ops.evil",
                            "torch.jit.fork", "not available in a reward"})
    EXPECT_NE(t.find(cause), std::string::npos) << cause << "\n" << t.substr(t.size() > 3000 ? t.size() - 3000 : 0);
}

TEST_F(LlmHostileTest, PoisonedOrStaleCacheEntriesAreNeverReplayed) {
  setenv("GROVE_TEST_HOSTILE_KEY", "sk-hostile-0123456789", 1);
  // A good reply is cached after it validated...
  LlmConfig c = config("echo");
  {
    LlmAuthor a(c);
    ASSERT_TRUE(a.author("stand tall", humanoid15_info()).ok);
  }
  ASSERT_EQ(cache_entries(c.cache_dir), 1);
  fs::path entry;
  for (const auto& e : fs::directory_iterator(c.cache_dir)) entry = e.path();
  // ...then someone swaps its content for a hostile program, keeping the file name.
  auto j = nlohmann::json::parse(read_all(entry));
  j["content"] = hostile("save");
  std::ofstream(entry, std::ios::trunc) << j.dump();
  const int before = server_->calls;
  {
    LlmAuthor a(c);
    AuthorResult r = a.author("stand tall", humanoid15_info());
    EXPECT_TRUE(r.ok) << r.message;  // from the endpoint again
    EXPECT_EQ(r.source.find("torch.save"), std::string::npos);
  }
  EXPECT_GT(server_->calls.load(), before);
  EXPECT_EQ(read_all(canary_file()), kCanaryText);
  EXPECT_EQ(read_all(entry).find("torch.save"), std::string::npos);
  // Clearing removes every entry and nothing else.
  std::ofstream(fs::path(c.cache_dir) / "notes.txt") << "mine";
  EXPECT_EQ(cache_clear(c.cache_dir), 1);
  EXPECT_EQ(cache_entries(c.cache_dir), 0);
  EXPECT_TRUE(fs::exists(fs::path(c.cache_dir) / "notes.txt"));
}

TEST_F(LlmHostileTest, EchoedKeyOfAnyLengthReachesNoFile) {
  for (const char* key : {"sk-echo-SECRET-abcdef0123456789", "Zq7", "Q"}) {
    SCOPED_TRACE(key);
    setenv("GROVE_TEST_HOSTILE_KEY", key, 1);
    run_ = run_.parent_path() / (std::string("Echo_") + std::to_string(std::string(key).size()));
    fs::remove_all(run_);
    LlmConfig c = config("echo");
    LlmAuthor a(c);
    AuthorResult r = a.author("stand tall", humanoid15_info());
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_EQ(r.source.find(key), std::string::npos) << r.source;
    EXPECT_NE(r.source.find("[REDACTED]"), std::string::npos) << r.source;
    // As `grove reward author --out` would write it.
    std::ofstream(run_ / "out.py") << r.source;
    int files = 0;
    for (const auto& e : fs::recursive_directory_iterator(run_))
      if (e.is_regular_file()) {
        ++files;
        EXPECT_EQ(read_all(e.path()).find(key), std::string::npos) << e.path();
      }
    EXPECT_GE(files, 3);  // transcript, cache entry, program
  }
}

TEST_F(LlmHostileTest, TricklingEndpointIsCutAtTheTotalDeadline) {
  setenv("GROVE_TEST_HOSTILE_KEY", "sk-hostile-0123456789", 1);
  LlmConfig c = config("trickle");
  c.timeout_s = 2.0;
  c.max_retries = 3;  // a cut is not retried: the endpoint would trickle again
  auto t0 = Clock::now();
  ChatReply r = chat_completion(c, {{"user", "hi"}}, 0);
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("total deadline"), std::string::npos) << r.error;
  EXPECT_GT(s, 1.8);
  EXPECT_LT(s, 3.5);
  LlmAuthor a(c);
  t0 = Clock::now();
  AuthorResult ar = a.author("stand tall", humanoid15_info());
  EXPECT_FALSE(ar.ok);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 3.5);
  EXPECT_EQ(cache_entries(c.cache_dir), 0);
}

// A reply above the 4 MB bound is cut while it arrives (never held whole), reported with the
// bound, and not retried.
TEST_F(LlmHostileTest, OversizedReplyIsCutWhileItArrives) {
  LlmConfig c = config("huge");
  c.max_rounds = 1;
  const int before = server_->calls;
  LlmAuthor a(c);
  AuthorResult r = a.author("stand tall", humanoid15_info());
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("at most 4194304"), std::string::npos) << r.message;
  EXPECT_EQ(server_->calls - before, c.samples);  // one request per sample, no retries
}
