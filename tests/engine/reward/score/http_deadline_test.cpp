// Issue 20: every HTTP request has a total deadline besides the read timeout. A server
// trickling one byte per 300 ms never trips a read timeout; model downloads (GET) and
// chat-scorer requests (POST) are cut anyway.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>

#include "engine/reward/score/http_fetch.h"
#include "engine/reward/score/model_store.h"
#include "tests/engine/reward/score/local_server.h"
#include "tests/engine/reward/score/score_fixtures.h"

using namespace grove::reward::score;
using Clock = std::chrono::steady_clock;

namespace {
struct Trickle {
  grove::test::LocalServer s;
  std::atomic<bool> stopping{false};
  Trickle() {
    auto provider = [this](size_t, httplib::DataSink& sink) {
      if (stopping) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      return sink.write("x", 1);
    };
    s.server.Get("/model.bin", [provider](const httplib::Request&, httplib::Response& res) {
      res.set_chunked_content_provider("application/octet-stream", provider);
    });
    s.server.Post("/v1/chat/completions", [provider](const httplib::Request&, httplib::Response& res) {
      res.set_chunked_content_provider("application/json", provider);
    });
    s.start();
  }
  ~Trickle() { stopping = true; }
};
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

TEST(HttpDeadline, TricklingDownloadIsCutAsStalledAfterTheTimeout) {
  Trickle t;
  int64_t got = 0;
  auto t0 = Clock::now();
  HttpResponse r = http_get_stream(
      t.s.url("/model.bin"), [&](const char*, size_t n) { got += static_cast<int64_t>(n); return true; }, nullptr,
      /*timeout_s=*/1.0);
  const double s = since(t0);
  EXPECT_FALSE(r.error.empty());
  EXPECT_NE(r.error.find("stalled"), std::string::npos) << r.error;
  EXPECT_GT(s, 0.9);
  EXPECT_LT(s, 2.5);
  EXPECT_GT(got, 0);
}

TEST(HttpDeadline, DownloadEndsAtItsTotalDeadline) {
  Trickle t;
  auto t0 = Clock::now();
  // A generous read timeout and no rate rule: only the total deadline ends it.
  HttpResponse r = http_get_stream(
      t.s.url("/model.bin"), [](const char*, size_t) { return true; }, nullptr, /*timeout_s=*/30.0,
      /*deadline_s=*/1.5, /*min_bytes_per_s=*/0.0);
  const double s = since(t0);
  EXPECT_NE(r.error.find("total deadline"), std::string::npos) << r.error;
  EXPECT_EQ(r.status, 0);
  EXPECT_GT(s, 1.4);
  EXPECT_LT(s, 3.0);
}

TEST(HttpDeadline, PostEndsAtItsTimeoutInTotal) {
  Trickle t;
  auto t0 = Clock::now();
  HttpResponse r = http_post(t.s.url("/v1/chat/completions"), "{}", "application/json", {}, 1.5);
  const double s = since(t0);
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.error.find("total deadline"), std::string::npos) << r.error;
  EXPECT_LT(s, 3.0);
}

TEST(HttpDeadline, ModelInstallFromATricklingServerFailsInTimeAndInstallsNothing) {
  Trickle t;
  ModelStore store(grove::test::temp_dir("store_trickle"));
  InstallOptions o;
  o.sha256 = std::string(64, '0');
  o.timeout_s = 1.0;  // `grove models install --timeout 1`
  auto t0 = Clock::now();
  try {
    store.install("trickle-model", t.s.url("/model.bin"), o);
    FAIL() << "installed from a trickle";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("stalled"), std::string::npos) << e.what();
  }
  EXPECT_LT(since(t0), 2.5);
  EXPECT_FALSE(store.installed("trickle-model"));
  o.timeout_s = 30.0;
  o.deadline_s = 1.5;  // `--deadline 1.5`
  t0 = Clock::now();
  EXPECT_THROW(store.install("trickle-model", t.s.url("/model.bin"), o), std::runtime_error);
  EXPECT_LT(since(t0), 3.0);
}
