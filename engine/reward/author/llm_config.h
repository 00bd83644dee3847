// LlmConfig: how the LLM author reaches an OpenAI-compatible /v1/chat/completions
// endpoint (Ollama http://localhost:11434/v1, llama.cpp server http://localhost:8080/v1,
// vLLM, OpenAI). Defaults live here and only here. The API key is never stored: only
// the *name* of the environment variable that holds it.
#pragma once

#include <string>

namespace grove::reward {

struct LlmConfig {
  std::string base_url = "http://localhost:11434/v1";  // ends before /chat/completions
  std::string model = "llama3.1";
  double temperature = 0.7;
  int samples = 2;            // replies per round
  double timeout_s = 120.0;   // per HTTP request, in total (connect, send, the whole reply)
  int max_rounds = 3;         // Eureka feedback rounds (K)
  int max_tokens = 2048;
  std::string api_key_env = "OPENAI_API_KEY";  // empty: no Authorization header
  int max_retries = 4;        // on 429, 5xx, timeouts and connection errors
  double backoff_initial_s = 1.0;
  double backoff_max_s = 20.0;
  std::string cache_dir;      // responses by SHA-256 of (url, model, params, messages); empty = no cache
  std::string run_dir;        // transcript llm_transcript.jsonl goes here; empty = none
  double validation_timeout_s = 20.0;  // sandbox dry run per sample
};

}  // namespace grove::reward
