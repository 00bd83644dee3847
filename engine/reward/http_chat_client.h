// A minimal OpenAI-compatible chat-completions client (cpp-httplib; https via OpenSSL).
// Retries 429, 5xx, timeouts and connection errors with exponential backoff.
//
// Bounds: every attempt has a total deadline of LlmConfig::timeout_s (connect, send and
// the whole reply: a server trickling bytes is cut there), besides the read timeout;
// replies above kMaxReplyBytes are refused. Secrets: the API key (any length) is
// replaced by [REDACTED] in the reply content and every message before anything sees
// them — the caller, the transcript, the cache, the authored program.
//
// Cache (LlmConfig::cache_dir): chat_completion() only reads it; the LLM author stores
// a reply with cache_store() after the code in it validated in the sandbox, so a
// hostile or broken reply is never replayed. Keys are the SHA-256 of (cache format
// version, base URL, model, temperature, max_tokens, sample index, messages); the
// format version changes whenever validation gets stricter, so entries written under
// weaker rules are never read. Each entry carries its key and the SHA-256 of its
// content, checked on read; a mismatching entry is deleted.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/reward/author/llm_config.h"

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

inline constexpr size_t kMaxReplyBytes = 4u << 20;  // a whole HTTP reply body

// Every occurrence of a non-empty key replaced by [REDACTED].
std::string redact_key(std::string s, const std::string& key);

ChatReply chat_completion(const LlmConfig& cfg, const std::vector<ChatMessage>& messages, int sample_index,
                          const ChatLog& log = nullptr);

// The cache file of a request ("" when cfg.cache_dir is empty).
std::string cache_path(const LlmConfig& cfg, const std::vector<ChatMessage>& messages, int sample_index);
// Stores a reply whose code validated (atomic write). false when it could not be written.
bool cache_store(const LlmConfig& cfg, const std::vector<ChatMessage>& messages, int sample_index,
                 const std::string& content);
// Removes an entry (a cached reply that no longer validates).
void cache_drop(const LlmConfig& cfg, const std::vector<ChatMessage>& messages, int sample_index);
// Deletes every cache entry in dir; returns how many. Other files are left alone.
int cache_clear(const std::string& dir);

}  // namespace grove::reward
