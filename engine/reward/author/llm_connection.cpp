#include "engine/reward/author/llm_connection.h"

#include <httplib.h>
#include <nlohmann/json.hpp>

#include <cstdlib>

namespace grove::reward {

ConnectionReport test_connection(const LlmConfig& c) {
  ConnectionReport out;
  std::string base = c.base_url;
  while (!base.empty() && base.back() == '/') base.pop_back();
  size_t scheme = base.find("://");
  if (scheme == std::string::npos || (base.rfind("http://", 0) != 0 && base.rfind("https://", 0) != 0)) {
    out.bad_url = true;
    out.text = "not an http(s) URL: " + base;
    return out;
  }
  size_t slash = base.find('/', scheme + 3);
  std::string host = slash == std::string::npos ? base : base.substr(0, slash);
  std::string path = (slash == std::string::npos ? "" : base.substr(slash)) + "/models";
  httplib::Client cli(host);
  cli.set_connection_timeout(5, 0);
  cli.set_read_timeout(10, 0);
  httplib::Headers headers;
  const char* key = c.api_key_env.empty() ? nullptr : std::getenv(c.api_key_env.c_str());
  if (key && *key) headers.emplace("Authorization", std::string("Bearer ") + key);
  auto res = cli.Get(path.c_str(), headers);
  if (!res) {
    out.text = "no answer from " + host + " (" + httplib::to_string(res.error()) + ")";
    return out;
  }
  if (res->status != 200) {
    out.text = "HTTP " + std::to_string(res->status) + " from " + path +
               (key ? "" : " (no key: $" + c.api_key_env + " is not set)");
    return out;
  }
  std::string models;
  try {
    auto j = nlohmann::json::parse(res->body);
    for (auto& m : j.at("data")) models += (models.empty() ? "" : ", ") + m.at("id").get<std::string>();
  } catch (const std::exception&) {
  }
  bool has = models.find(c.model) != std::string::npos;
  out.reached = true;
  out.text = "ok: " + host + (models.empty() ? "" : " serves " + models) +
             (has || models.empty() ? "" : " (model '" + c.model + "' not listed)");
  return out;
}

}  // namespace grove::reward
