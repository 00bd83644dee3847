#ifndef CPPHTTPLIB_OPENSSL_SUPPORT
#define CPPHTTPLIB_OPENSSL_SUPPORT  // also set for the whole target in CMakeLists.txt (one httplib layout)
#endif
#include "engine/reward/http_chat_client.h"
#include "engine/reward/http_deadline.h"

#include <httplib.h>
#include <openssl/evp.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

namespace grove::reward {

using nlohmann::json;

std::string redact_key(std::string s, const std::string& key) {
  if (key.empty()) return s;
  static const std::string kMark = "[REDACTED]";
  std::string out;
  size_t from = 0, p;
  while ((p = s.find(key, from)) != std::string::npos) {
    out.append(s, from, p - from);
    out += kMark;
    from = p + key.size();
  }
  if (from == 0) return s;
  out.append(s, from, std::string::npos);
  return out;
}

std::string sha256_hex(const std::string& data) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(data.data(), data.size(), md, &len, EVP_sha256(), nullptr);
  static const char* hx = "0123456789abcdef";
  std::string out;
  for (unsigned i = 0; i < len; ++i) {
    out += hx[md[i] >> 4];
    out += hx[md[i] & 15];
  }
  return out;
}

namespace {
// Bump when validation gets stricter: entries written under older rules are never read.
constexpr const char* kCacheFormat = "grove-llm-cache/2 (validated replies only; op allow-list 1)";
std::string redact(std::string s, const std::string& key) { return redact_key(std::move(s), key); }
// "https://host:port/base" -> ("https://host:port", "/base")
void split_url(const std::string& url, std::string* origin, std::string* path) {
  size_t scheme = url.find("://");
  size_t start = scheme == std::string::npos ? 0 : scheme + 3;
  size_t slash = url.find('/', start);
  *origin = slash == std::string::npos ? url : url.substr(0, slash);
  *path = slash == std::string::npos ? "" : url.substr(slash);
  while (!path->empty() && path->back() == '/') path->pop_back();
}
}  // namespace

ChatReply chat_completion(const LlmConfig& cfg, const std::vector<ChatMessage>& messages, int sample_index,
                          const ChatLog& log) {
  ChatReply r;
  const char* kv = cfg.api_key_env.empty() ? nullptr : std::getenv(cfg.api_key_env.c_str());
  const std::string key = kv ? kv : "";
  json body;
  body["model"] = cfg.model;
  body["temperature"] = cfg.temperature;
  body["max_tokens"] = cfg.max_tokens;
  body["stream"] = false;
  body["messages"] = json::array();
  for (const auto& m : messages) body["messages"].push_back({{"role", m.role}, {"content", m.content}});
  const std::string payload = body.dump();
  // Cache lookup: only entries the author stored after validation, intact.
  std::string cache_file = cache_path(cfg, messages, sample_index);
  if (!cache_file.empty()) {
    std::ifstream f(cache_file);
    if (f) {
      bool good = false;
      try {
        json c = json::parse(f);
        const std::string content = c.at("content").get<std::string>();
        good = c.at("format").get<std::string>() == kCacheFormat &&
               c.at("key").get<std::string>() == std::filesystem::path(cache_file).stem().string() &&
               c.at("sha256").get<std::string>() == sha256_hex(content);
        if (good) {
          r.ok = true;
          r.content = redact(content, key);
          r.from_cache = true;
          if (log) log("cache_hit", cache_file);
          return r;
        }
      } catch (const std::exception&) {
      }
      f.close();
      std::error_code ec;
      std::filesystem::remove(cache_file, ec);
      if (log) log("cache_drop", cache_file + " (not a valid entry of this cache format)");
    }
  }
  std::string origin, path;
  split_url(cfg.base_url, &origin, &path);
  httplib::Client cli(origin);
  auto secs = [](double s) { return std::chrono::microseconds(static_cast<int64_t>(s * 1e6)); };
  const double total_s = cfg.timeout_s > 0 ? cfg.timeout_s : 120.0;
  cli.set_connection_timeout(secs(std::min(total_s, 10.0)));
  cli.set_read_timeout(secs(total_s));
  cli.set_write_timeout(secs(total_s));
  httplib::Headers headers;
  if (!key.empty()) headers.emplace("Authorization", "Bearer " + key);
  double backoff = cfg.backoff_initial_s;
  for (int attempt = 0; attempt <= cfg.max_retries; ++attempt) {
    r.attempts = attempt + 1;
    if (log) log("request", "POST " + origin + path + "/chat/completions (attempt " + std::to_string(attempt + 1) + ")");
    // The whole attempt, not only each read, ends at the deadline.
    RequestDeadline deadline(total_s, [&cli] { cli.stop(); });
    // The body is collected here and cut past kMaxReplyBytes while it arrives (httplib's own
    // Response::body would hold whatever the endpoint sends until the deadline).
    httplib::Request req;
    req.method = "POST";
    req.path = path + "/chat/completions";
    req.headers = headers;
    req.headers.emplace("Content-Type", "application/json");
    req.body = payload;
    std::string body_in;
    size_t body_seen = 0;
    req.content_receiver = [&](const char* data, size_t n, uint64_t, uint64_t) {
      body_seen += n;
      if (body_seen > kMaxReplyBytes) return false;
      body_in.append(data, n);
      return true;
    };
    auto res = cli.send(req);
    deadline.done();
    if (body_seen > kMaxReplyBytes) {
      r.status = res ? res->status : 0;
      r.error = "the reply is more than " + std::to_string(kMaxReplyBytes) + " bytes; at most " +
                std::to_string(kMaxReplyBytes) + " are accepted (cut while it arrived)";
      if (log) log("error", r.error);
      return r;
    }
    if (res) res->body = std::move(body_in);
    bool retry = false;
    double wait = backoff;
    if (deadline.expired()) {
      r.status = 0;
      r.error = "request cut at its total deadline of " + std::to_string(total_s) +
                " s (--llm-timeout): the endpoint did not deliver a whole reply in time";
      retry = false;  // a trickling endpoint would trickle again: give up at once
    } else if (!res) {
      r.status = 0;
      r.error = "request failed: " + httplib::to_string(res.error()) +
                (res.error() == httplib::Error::Read ? " (no reply within the timeout of " +
                                                           std::to_string(cfg.timeout_s) + " s)"
                                                     : std::string());
      retry = true;
    } else if (res->body.size() > kMaxReplyBytes) {
      r.status = res->status;
      r.error = "the reply is " + std::to_string(res->body.size()) + " bytes; at most " +
                std::to_string(kMaxReplyBytes) + " are accepted";
      if (log) log("error", r.error);
      return r;
    } else {
      r.status = res->status;
      if (res->status == 429 || res->status >= 500) {
        r.error = "HTTP " + std::to_string(res->status) + ": " + res->body.substr(0, 500);
        retry = true;
        if (res->has_header("Retry-After")) {
          double ra = std::atof(res->get_header_value("Retry-After").c_str());
          if (ra > 0) wait = std::min(ra, cfg.backoff_max_s);
        }
      } else if (res->status != 200) {
        r.error = "HTTP " + std::to_string(res->status) + ": " + res->body.substr(0, 1000);
        r.error = redact(r.error, key);
        if (log) log("error", r.error);
        return r;
      } else {
        try {
          json j = json::parse(res->body);
          // Redacted before anyone sees it: the caller, the transcript, the cache, --out.
          r.content = redact(j.at("choices").at(0).at("message").at("content").get<std::string>(), key);
          r.ok = true;
          if (log) log("response", r.content);
          return r;
        } catch (const std::exception& e) {
          r.error = std::string("the reply is not a valid chat-completions JSON: ") + e.what() + "; body starts: " +
                    res->body.substr(0, 300);
          r.error = redact(r.error, key);
          if (log) log("error", r.error);
          return r;
        }
      }
    }
    r.error = redact(r.error, key);
    if (!retry || attempt == cfg.max_retries) break;
    if (log) log("retry", r.error + "; retrying in " + std::to_string(wait) + " s");
    std::this_thread::sleep_for(secs(wait));
    backoff = std::min(backoff * 2.0, cfg.backoff_max_s);
  }
  r.retryable_failure = true;
  r.error = "gave up after " + std::to_string(r.attempts) + " attempts: " + r.error;
  if (log) log("error", r.error);
  return r;
}

namespace {
std::string cache_key(const LlmConfig& cfg, const std::vector<ChatMessage>& messages, int sample_index) {
  json m = json::array();
  for (const auto& x : messages) m.push_back({{"role", x.role}, {"content", x.content}});
  return sha256_hex(std::string(kCacheFormat) + "\n" + cfg.base_url + "\n" + cfg.model + "\n" +
                    std::to_string(cfg.temperature) + "\n" + std::to_string(cfg.max_tokens) + "\n" +
                    std::to_string(sample_index) + "\n" + m.dump(-1, ' ', false, json::error_handler_t::replace));
}
}  // namespace

std::string cache_path(const LlmConfig& cfg, const std::vector<ChatMessage>& messages, int sample_index) {
  if (cfg.cache_dir.empty()) return "";
  return cfg.cache_dir + "/" + cache_key(cfg, messages, sample_index) + ".json";
}

bool cache_store(const LlmConfig& cfg, const std::vector<ChatMessage>& messages, int sample_index,
                 const std::string& content) {
  const std::string file = cache_path(cfg, messages, sample_index);
  if (file.empty()) return false;
  std::error_code ec;
  std::filesystem::create_directories(cfg.cache_dir, ec);
  const json entry{{"format", kCacheFormat},
                   {"key", std::filesystem::path(file).stem().string()},
                   {"model", cfg.model},
                   {"sha256", sha256_hex(content)},
                   {"content", content}};
  {
    std::ofstream f(file + ".tmp", std::ios::binary | std::ios::trunc);
    f << entry.dump(-1, ' ', false, json::error_handler_t::replace);
    if (!f) return false;
  }
  std::filesystem::rename(file + ".tmp", file, ec);
  return !ec;
}

void cache_drop(const LlmConfig& cfg, const std::vector<ChatMessage>& messages, int sample_index) {
  const std::string file = cache_path(cfg, messages, sample_index);
  std::error_code ec;
  if (!file.empty()) std::filesystem::remove(file, ec);
}

int cache_clear(const std::string& dir) {
  int n = 0;
  std::error_code ec;
  if (dir.empty() || !std::filesystem::is_directory(dir, ec)) return 0;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    // Entries are <64 hex digits>.json (and .json.tmp while being written).
    const bool entry = name.size() >= 69 && name.find_first_not_of("0123456789abcdef") == 64 &&
                       (name.substr(64) == ".json" || name.substr(64) == ".json.tmp");
    if (entry && std::filesystem::remove(e.path(), ec)) ++n;
  }
  return n;
}

}  // namespace grove::reward
