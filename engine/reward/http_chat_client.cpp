#ifndef CPPHTTPLIB_OPENSSL_SUPPORT
#define CPPHTTPLIB_OPENSSL_SUPPORT  // also set for the whole target in CMakeLists.txt (one httplib layout)
#endif
#include "engine/reward/http_chat_client.h"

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
std::string redact(std::string s, const std::string& key) {
  if (key.size() < 4) return s;
  size_t p;
  while ((p = s.find(key)) != std::string::npos) s.replace(p, key.size(), "[REDACTED]");
  return s;
}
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
  // Cache lookup.
  std::string cache_file;
  if (!cfg.cache_dir.empty()) {
    std::string k = cfg.base_url + "\n" + cfg.model + "\n" + std::to_string(cfg.temperature) + "\n" +
                    std::to_string(cfg.max_tokens) + "\n" + std::to_string(sample_index) + "\n" + body["messages"].dump();
    cache_file = cfg.cache_dir + "/" + sha256_hex(k) + ".json";
    std::ifstream f(cache_file);
    if (f) {
      try {
        json c = json::parse(f);
        r.ok = true;
        r.content = c.at("content").get<std::string>();
        r.from_cache = true;
        if (log) log("cache_hit", cache_file);
        return r;
      } catch (const std::exception&) {
        // A broken cache entry is ignored and rewritten.
      }
    }
  }
  std::string origin, path;
  split_url(cfg.base_url, &origin, &path);
  httplib::Client cli(origin);
  auto secs = [](double s) { return std::chrono::microseconds(static_cast<int64_t>(s * 1e6)); };
  cli.set_connection_timeout(secs(std::min(cfg.timeout_s, 10.0)));
  cli.set_read_timeout(secs(cfg.timeout_s));
  cli.set_write_timeout(secs(cfg.timeout_s));
  httplib::Headers headers;
  if (!key.empty()) headers.emplace("Authorization", "Bearer " + key);
  double backoff = cfg.backoff_initial_s;
  for (int attempt = 0; attempt <= cfg.max_retries; ++attempt) {
    r.attempts = attempt + 1;
    if (log) log("request", "POST " + origin + path + "/chat/completions (attempt " + std::to_string(attempt + 1) + ")");
    auto res = cli.Post((path + "/chat/completions").c_str(), headers, payload, "application/json");
    bool retry = false;
    double wait = backoff;
    if (!res) {
      r.status = 0;
      r.error = "request failed: " + httplib::to_string(res.error()) +
                (res.error() == httplib::Error::Read ? " (no reply within the timeout of " +
                                                           std::to_string(cfg.timeout_s) + " s)"
                                                     : std::string());
      retry = true;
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
          r.content = j.at("choices").at(0).at("message").at("content").get<std::string>();
          r.ok = true;
          if (log) log("response", redact(r.content, key));
          if (!cache_file.empty()) {
            std::filesystem::create_directories(cfg.cache_dir);
            std::ofstream f(cache_file + ".tmp");
            f << json{{"model", cfg.model}, {"content", r.content}}.dump();
            f.close();
            std::filesystem::rename(cache_file + ".tmp", cache_file);
          }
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

}  // namespace grove::reward
