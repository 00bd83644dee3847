// The LLM endpoint's connection test (the studio's "Test connection" button): GET
// {base_url}/models with the key read from the environment variable the config names (never
// shown or logged). Lives beside the LLM author so the front ends make no HTTP calls.
#pragma once

#include <string>

#include "engine/reward/author/llm_config.h"

namespace grove::reward {

struct ConnectionReport {
  bool reached = false;  // an HTTP 200 with a model list (or an empty one)
  bool bad_url = false;  // base_url is not http(s)://...
  std::string text;      // "ok: host serves a, b" | "HTTP 401 from /v1/models (no key: ...)" | ...
};

ConnectionReport test_connection(const LlmConfig& config);

}  // namespace grove::reward
