// Issue #21's exit-code contract for remote resources, through the built CLI: an LLM or chat
// endpoint that does not answer is exit 4 (resource unavailable) for `reward author`, `run`
// and `score`, never 3 (the project file is fine) and never a score of 0; an answer without
// a rating is exit 1 with the reason. Endpoints are a closed port and a local server on 127.0.0.1.
#ifndef CPPHTTPLIB_OPENSSL_SUPPORT
#define CPPHTTPLIB_OPENSSL_SUPPORT  // the same httplib layout as grove_reward
#endif
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "tests/app/cli_test_util.h"
#include "tests/temp_cleanup.h"

namespace grove::clitest {
namespace {

// A port on 127.0.0.1 that nothing listens on: bound by the kernel's choice, then closed.
int closed_port() {
  int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof a;
  if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    if (fd >= 0) ::close(fd);
    return 1;
  }
  ::close(fd);
  return ntohs(a.sin_port);
}

// A chat-completions endpoint answering every request with HTTP `status` and `content`.
struct FakeEndpoint {
  httplib::Server svr;
  std::thread th;
  int port = 0;
  std::atomic<int> status{200};
  std::string content;
  explicit FakeEndpoint(std::string reply) : content(std::move(reply)) {
    svr.Post("/v1/chat/completions", [this](const httplib::Request&, httplib::Response& res) {
      res.status = status;
      nlohmann::json out = {{"choices", {{{"index", 0}, {"message", {{"role", "assistant"}, {"content", content}}}}}}};
      res.set_content(status == 200 ? out.dump() : std::string("{\"error\": \"boom\"}"), "application/json");
    });
    port = svr.bind_to_any_port("127.0.0.1");
    th = std::thread([this] { svr.listen_after_bind(); });
    while (!svr.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ~FakeEndpoint() {
    svr.stop();
    th.join();
  }
  std::string url() const { return "http://127.0.0.1:" + std::to_string(port) + "/v1"; }
};

TEST(CliHostileEndpoint, UnreachableLlmIsExit4ForRewardAuthor) {
  fs::path d = temp_dir("endpoint");
  grove::test::TempCleanup::remove_at_exit(d);
  const std::string url = "http://127.0.0.1:" + std::to_string(closed_port()) + "/v1";
  // Four retries with backoff (1 + 2 + 4 + 8 s): the default a user gets.
  CliResult r = run_grove("reward author 'wave' --author llm --llm-base-url " + url +
                          " --llm-api-key-env '' --llm-timeout 2 --no-cache --run-dir '" + d.string() + "'");
  EXPECT_EQ(r.code, 4) << r.output;
  EXPECT_NE(r.output.find("is unavailable"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(url), std::string::npos) << r.output;
}

TEST(CliHostileEndpoint, UnreachableLlmIsExit4ForRunNotExit3) {
  fs::path d = temp_dir("endpoint");
  grove::test::TempCleanup::remove_at_exit(d);
  fs::path p = project_copy("quickstart", d);
  const std::string url = "http://127.0.0.1:" + std::to_string(closed_port()) + "/v1";
  write_text(p, read_text(p) + "\n[reward]\nauthor = \"llm\"\n\n[llm]\nbase_url = \"" + url +
                    "\"\napi_key_env = \"\"\nmax_retries = 0\ntimeout_s = 2.0\n");
  CliResult c = run_grove("check '" + p.string() + "'");  // the file is valid: check does not call out
  EXPECT_EQ(c.code, 0) << c.output;
  CliResult r = run_grove("run '" + p.string() + "' -q --no-video --seconds 1 --out '" + (d / "runs").string() + "'");
  EXPECT_EQ(r.code, 4) << r.output;
  EXPECT_NE(r.output.find("is unavailable"), std::string::npos) << r.output;
}

// grove score --scorer chat renders the pose (OSMesa) and asks the endpoint. The pose: the
// model's defined one (an empty pose file keeps every default).
std::string chat_score(const std::string& url, const fs::path& pose) {
  return "score 'a person raising both arms' --scorer chat --endpoint " + url + " --chat-model fake --pose '" +
         pose.string() + "' --views 1";
}

TEST(CliHostileEndpoint, ChatScorerFailsLoudly) {
  fs::path d = temp_dir("endpoint");
  grove::test::TempCleanup::remove_at_exit(d);
  const fs::path pose = d / "rest.json";
  write_text(pose, "{}\n");
  // No answer at all: exit 4, no score printed.
  CliResult none = run_grove(chat_score("http://127.0.0.1:" + std::to_string(closed_port()) + "/v1", pose));
  EXPECT_EQ(none.code, 4) << none.output;
  EXPECT_NE(none.output.find("no answer from"), std::string::npos) << none.output;
  EXPECT_EQ(none.output.find("0.00000"), std::string::npos) << none.output;
  // HTTP 500: the endpoint is there but failing: exit 4.
  FakeEndpoint fake("not a rating");
  fake.status = 500;
  CliResult err = run_grove(chat_score(fake.url(), pose));
  EXPECT_EQ(err.code, 4) << err.output;
  EXPECT_NE(err.output.find("HTTP 500"), std::string::npos) << err.output;
  // An answer that holds no rating: exit 1 naming why.
  fake.status = 200;
  CliResult garbage = run_grove(chat_score(fake.url(), pose));
  EXPECT_EQ(garbage.code, 1) << garbage.output;
  EXPECT_NE(garbage.output.find("no ratings found"), std::string::npos) << garbage.output;
  EXPECT_EQ(garbage.output.find("0.00000"), std::string::npos) << garbage.output;
}

}  // namespace
}  // namespace grove::clitest
