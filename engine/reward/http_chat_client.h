// A minimal OpenAI-compatible chat-completions client (cpp-httplib; https via OpenSSL).
// Retries 429, 5xx, timeouts and connection errors with exponential backoff. Replies
// are cached on disk by the SHA-256 of (base URL, model, temperature, max_tokens,
// sample index, messages) when LlmConfig::cache_dir is set.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/reward/llm_config.h"

namespace grove::reward {

struct ChatMessage {
  std::string role;  // "system" | "user" | "assistant"
  std::string content;
};

struct ChatReply {
  bool ok = false;
  std::string content;   // the assistant message
  std::string error;     // when !ok: what happened (status, timeout, bad JSON), key redacted
  int status = 0;        // last HTTP status, 0 when none
  int attempts = 0;
  bool from_cache = false;
  bool retryable_failure = false;  // gave up after retries (endpoint unavailable)
};

// Called for every attempt (for the transcript): kind "request" | "response" | "retry" | "error".
using ChatLog = std::function<void(const std::string& kind, const std::string& detail)>;

std::string sha256_hex(const std::string& data);

ChatReply chat_completion(const LlmConfig& cfg, const std::vector<ChatMessage>& messages, int sample_index,
                          const ChatLog& log = nullptr);

}  // namespace grove::reward
