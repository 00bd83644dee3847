// Chat scorer against a local fake OpenAI-compatible server: good JSON, JSON in
// prose and fences, malformed JSON, refusals, timeouts, oversized images,
// rate-limit answers, the disk cache and the API key's handling.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>

#include "engine/reward/score/chat_scorer.h"
#include "tests/engine/reward/score/local_server.h"
#include "tests/engine/reward/score/score_fixtures.h"

namespace fs = std::filesystem;
using namespace grove;
using namespace grove::reward::score;

namespace {

std::vector<unsigned char> b64decode(const std::string& s, size_t max_out) {
  auto val = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::vector<unsigned char> out;
  uint32_t buf = 0;
  int bits = 0;
  for (char c : s) {
    int v = val(c);
    if (v < 0) break;
    buf = (buf << 6) | v;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((buf >> bits) & 0xFF));
      if (out.size() >= max_out) break;
    }
  }
  return out;
}

struct FakeChat {
  std::mutex mu;
  std::string reply = "{\"task_completion\": 8, \"motion_naturalness\": 6.5, \"physics\": \"9/10\", \"reason\": \"ok\"}";
  std::string mode = "content";   // content | refusal_field | sleep | status
  int status = 200;
  int fail_first = 0;             // answer 429 this many times first
  std::atomic<int> hits{0};
  int max_png_side = 0;
  std::string last_auth;
  // Declared last, so destroyed first: its destructor stops the server and waits for handlers
  // still running (a sleeping one read `reply` after it was freed: ASan, TimeoutIsReportedNotHung).
  test::LocalServer srv;
  FakeChat() {
    srv.server.Post("/v1/chat/completions", [this](const httplib::Request& req, httplib::Response& res) {
      std::lock_guard<std::mutex> lock(mu);
      ++hits;
      last_auth = req.get_header_value("Authorization");
      nlohmann::json body = nlohmann::json::parse(req.body);
      for (const auto& part : body["messages"][0]["content"]) {
        if (part["type"] != "image_url") continue;
        std::string url = part["image_url"]["url"];
        const std::string prefix = "data:image/png;base64,";
        EXPECT_EQ(url.rfind(prefix, 0), 0u);
        auto png = b64decode(url.substr(prefix.size()), 24);
        if (png.size() >= 24) {
          int w = (png[16] << 24) | (png[17] << 16) | (png[18] << 8) | png[19];
          int h = (png[20] << 24) | (png[21] << 16) | (png[22] << 8) | png[23];
          max_png_side = std::max(max_png_side, std::max(w, h));
        }
      }
      if (fail_first > 0) {
        --fail_first;
        res.status = 429;
        return;
      }
      if (mode == "sleep") {
        std::this_thread::sleep_for(std::chrono::milliseconds(1500));
      }
      if (mode == "status") {
        res.status = status;
        res.set_content("{\"error\": \"boom\"}", "application/json");
        return;
      }
      nlohmann::json msg = {{"role", "assistant"}};
      if (mode == "refusal_field") {
        msg["content"] = nullptr;
        msg["refusal"] = "I can't help with that.";
      } else {
        msg["content"] = reply;
      }
      nlohmann::json out = {{"choices", nlohmann::json::array({{{"index", 0}, {"message", msg}}})}};
      res.set_content(out.dump(), "application/json");
    });
    srv.start();
  }
  ChatScorerOptions options(const std::string& cache) {
    ChatScorerOptions o;
    o.endpoint = srv.url("/v1");
    o.model = "fake-vlm";
    o.api_key_env = "GROVE_TEST_CHAT_KEY";
    o.timeout_s = 5;
    o.cache_dir = cache;
    o.max_retries = 0;
    return o;
  }
};

reward::Image solid(int w, int h) {
  reward::Image img;
  img.width = w;
  img.height = h;
  img.rgb.assign(static_cast<size_t>(w) * h * 3, 100);
  return img;
}

}  // namespace

TEST(ChatParsing, GoodProseFencedMalformedRefusal) {
  ChatRating a = parse_chat_rating("{\"task_completion\": 7, \"motion_naturalness\": 5, \"physics\": 9}");
  EXPECT_TRUE(a.valid);
  EXPECT_DOUBLE_EQ(a.task, 7);
  EXPECT_DOUBLE_EQ(a.naturalness, 5);
  EXPECT_DOUBLE_EQ(a.physics, 9);
  EXPECT_NEAR(a.criterion("mean"), 7.0, 1e-9);

  ChatRating b = parse_chat_rating("Sure! Here is my rating:\n```json\n{\"Task_Completion\": \"6/10\", "
                                   "\"naturalness\": 4, \"physics\": 12, \"reason\": \"x {y}\"}\n```\nThanks.");
  EXPECT_TRUE(b.valid);
  EXPECT_DOUBLE_EQ(b.task, 6);
  EXPECT_DOUBLE_EQ(b.physics, 10);  // clamped
  EXPECT_TRUE(b.clamped);
  EXPECT_EQ(b.reason, "x {y}");

  ChatRating c = parse_chat_rating("{\"task_completion\": 3}");  // missing fields stay NaN
  EXPECT_TRUE(c.valid);
  EXPECT_TRUE(std::isnan(c.naturalness));
  EXPECT_NEAR(c.criterion("mean"), 3.0, 1e-9);

  ChatRating d = parse_chat_rating("{task_completion: 7, physics: }");  // malformed JSON, labelled fallback
  EXPECT_TRUE(d.valid);
  EXPECT_DOUBLE_EQ(d.task, 7);

  ChatRating e = parse_chat_rating("{\"oops\": [1, 2");
  EXPECT_FALSE(e.valid);
  EXPECT_FALSE(e.refused);

  ChatRating f = parse_chat_rating("I'm sorry, but I can't rate images of people.");
  EXPECT_FALSE(f.valid);
  EXPECT_TRUE(f.refused);
  EXPECT_EQ(base64_encode({'M', 'a', 'n'}), "TWFu");
  EXPECT_EQ(base64_encode({'M', 'a'}), "TWE=");
}

TEST(ChatScorer, GoodAnswerCacheAndKeyHandling) {
  FakeChat fake;
  const std::string cache = test::temp_dir("chat_cache");
  setenv("GROVE_TEST_CHAT_KEY", "sk-test-secret-123", 1);
  ChatScorer scorer(nullptr, fake.options(cache));
  ChatRating r = scorer.rate({solid(64, 64)}, "raise both arms");
  unsetenv("GROVE_TEST_CHAT_KEY");
  ASSERT_TRUE(r.valid) << r.error;
  EXPECT_DOUBLE_EQ(r.task, 8);
  EXPECT_DOUBLE_EQ(r.naturalness, 6.5);
  EXPECT_DOUBLE_EQ(r.physics, 9);
  EXPECT_EQ(fake.last_auth, "Bearer sk-test-secret-123");
  // Second identical request comes from the disk cache.
  ChatRating again = scorer.rate({solid(64, 64)}, "raise both arms");
  EXPECT_TRUE(again.cached);
  EXPECT_EQ(fake.hits.load(), 1);
  EXPECT_EQ(scorer.cache_hits(), 1);
  // The key never reaches the disk.
  for (const auto& e : fs::directory_iterator(cache)) {
    std::ifstream in(e.path());
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_EQ(ss.str().find("sk-test-secret"), std::string::npos);
  }
}

TEST(ChatScorer, EchoedKeyIsRedactedBeforeTheCache) {
  FakeChat fake;
  const std::string cache = test::temp_dir("chat_echo");
  setenv("GROVE_TEST_CHAT_KEY", "k9", 1);  // short keys too
  fake.reply = "{\"task_completion\": 8, \"motion_naturalness\": 6.5, \"physics\": 9, \"reason\": \"key k9 seen\"}";
  ChatScorer scorer(nullptr, fake.options(cache));
  ChatRating r = scorer.rate({solid(64, 64)}, "raise both arms");
  unsetenv("GROVE_TEST_CHAT_KEY");
  ASSERT_TRUE(r.valid) << r.error;
  int files = 0;
  for (const auto& e : fs::directory_iterator(cache)) {
    std::ifstream in(e.path());
    std::stringstream ss;
    ss << in.rdbuf();
    ++files;
    EXPECT_EQ(ss.str().find("k9"), std::string::npos) << ss.str();
    EXPECT_NE(ss.str().find("[REDACTED]"), std::string::npos) << ss.str();
  }
  EXPECT_EQ(files, 1);
}

TEST(ChatScorer, MalformedRefusalErrorsGiveInvalidRatings) {
  FakeChat fake;
  ChatScorer scorer(nullptr, fake.options(""));
  fake.reply = "this is not json at all";
  ChatRating a = scorer.rate({solid(32, 32)}, "wave");
  EXPECT_FALSE(a.valid);
  EXPECT_FALSE(a.error.empty());
  fake.reply = "I cannot help with rating this.";
  ChatRating b = scorer.rate({solid(32, 32)}, "wave");
  EXPECT_TRUE(b.refused);
  fake.mode = "refusal_field";
  ChatRating c = scorer.rate({solid(32, 32)}, "wave");
  EXPECT_TRUE(c.refused);
  fake.mode = "status";
  fake.status = 500;
  ChatRating d = scorer.rate({solid(32, 32)}, "wave");
  EXPECT_FALSE(d.valid);
  EXPECT_NE(d.error.find("HTTP 500"), std::string::npos);
  EXPECT_EQ(scorer.failures(), 4);
}

TEST(ChatScorer, TimeoutIsReportedNotHung) {
  FakeChat fake;
  fake.mode = "sleep";
  ChatScorerOptions o = fake.options("");
  o.timeout_s = 0.3;
  ChatScorer scorer(nullptr, o);
  auto t0 = std::chrono::steady_clock::now();
  ChatRating r = scorer.rate({solid(32, 32)}, "jump");
  double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.error.find("no answer"), std::string::npos) << r.error;
  EXPECT_LT(sec, 1.4);
}

TEST(ChatScorer, OversizedImagesAreDownscaledAndRateLimitRetried) {
  FakeChat fake;
  ChatScorerOptions o = fake.options("");
  o.max_image_side = 256;
  o.max_retries = 1;
  o.min_interval_s = 0.05;
  fake.fail_first = 1;  // one 429, then the answer
  ChatScorer scorer(nullptr, o);
  ChatRating r = scorer.rate({solid(2000, 1000), solid(300, 200)}, "bow");
  ASSERT_TRUE(r.valid) << r.error;
  EXPECT_EQ(fake.max_png_side, 256);
  EXPECT_EQ(fake.hits.load(), 2);
}

TEST(ChatScorer, ScoresABatchThroughTheFrameSource) {
  FakeChat fake;
  test::BlobFrames frames;
  ChatScorerOptions o = fake.options("");
  o.views = 2;
  ChatScorer scorer(&frames, o);
  model::ModelSpec spec = test::toy_spec();
  ScoreBatch b;
  b.spec = &spec;
  b.instruction = "bow";
  b.n = 2;
  b.bodies = 3;
  for (int i = 0; i < 2; ++i) {
    auto s = test::toy_forward({0.3 * i, 0.1});
    b.body_states.insert(b.body_states.end(), s.begin(), s.end());
  }
  std::vector<float> s = scorer.score(b);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_FLOAT_EQ(s[0], 0.8f);
  EXPECT_EQ(frames.calls, 4);
}

// Issue #21: score() never turns a failed rating into 0. No answer or an HTTP error is
// ScorerUnavailable (the CLI's exit 4); an answer without the criterion's rating is a plain
// runtime_error (exit 1); both name the model, the endpoint and the pose.
TEST(ChatScorer, ScoreFailsLoudlyInsteadOfReturningZero) {
  FakeChat fake;
  test::BlobFrames frames;
  model::ModelSpec spec = test::toy_spec();
  ScoreBatch b;
  b.spec = &spec;
  b.instruction = "bow";
  b.n = 1;
  b.bodies = 3;
  b.body_states = test::toy_forward({0.3, 0.1});
  auto failure = [&](ChatScorerOptions o, bool* unavailable) {
    ChatScorer scorer(&frames, o);
    try {
      std::vector<float> s = scorer.score(b);
      ADD_FAILURE() << "scored " << (s.empty() ? -1.0f : s[0]) << " instead of failing";
      return std::string();
    } catch (const ScorerUnavailable& e) {
      *unavailable = true;
      return std::string(e.what());
    } catch (const std::runtime_error& e) {
      *unavailable = false;
      return std::string(e.what());
    }
  };
  bool unavailable = false;
  fake.mode = "status";
  fake.status = 500;
  std::string e = failure(fake.options(""), &unavailable);
  EXPECT_TRUE(unavailable) << e;
  EXPECT_NE(e.find("HTTP 500"), std::string::npos) << e;
  EXPECT_NE(e.find("fake-vlm"), std::string::npos) << e;
  EXPECT_NE(e.find("pose 1 of 1"), std::string::npos) << e;
  fake.mode = "content";
  for (const char* garbage : {"this is not json at all", "{\"task_completion\": \"high\"}", "", "\x01\x02\x7f"}) {
    fake.reply = garbage;
    e = failure(fake.options(""), &unavailable);
    EXPECT_FALSE(unavailable) << garbage << ": " << e;
    EXPECT_NE(e.find("no ratings found"), std::string::npos) << garbage << ": " << e;
  }
  fake.reply = "{\"motion_naturalness\": 7}";  // valid, but not for the criterion asked
  e = failure(fake.options(""), &unavailable);
  EXPECT_FALSE(unavailable) << e;
  EXPECT_NE(e.find("no 'task' rating"), std::string::npos) << e;
  ChatScorerOptions closed = fake.options("");
  closed.endpoint = "http://127.0.0.1:1/v1";  // nothing listens on port 1
  e = failure(closed, &unavailable);
  EXPECT_TRUE(unavailable) << e;
  EXPECT_NE(e.find("no answer from"), std::string::npos) << e;
}

// A reply of any size is cut at 4 MB while it arrives (http_post's bound), reported, not held.
TEST(ChatScorer, OversizedReplyIsCutWhileItArrives) {
  FakeChat fake;
  fake.reply = std::string(5u << 20, 'x');
  ChatScorer scorer(nullptr, fake.options(""));
  ChatRating r = scorer.rate({solid(16, 16)}, "wave");
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(r.unavailable);
  EXPECT_NE(r.error.find("larger than"), std::string::npos) << r.error;
}
