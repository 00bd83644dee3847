// The LLM author: the GROVE prompt (prompt_builder.h) to an OpenAI-compatible endpoint,
// code extracted from each reply, normalised, validated in the sandbox; failures are
// sent back verbatim as the next round's message (Eureka's loop) for up to K rounds.
//
// Best sample: among the samples of a round that validate, the one with the highest
// spread score (ValidationResult::spread_score: std / (|mean| + std) of the total over
// the seeded dry batch) — a reward that does not vary with the state teaches nothing;
// ties go to the earlier sample. The first round with a valid sample ends the loop.
//
// Transcript: <run_dir>/llm_transcript.jsonl, one JSON object per event (prompt,
// request, response, retry, error, extraction, validation, choice). The API key is read
// from the environment variable LlmConfig::api_key_env at request time and never
// written anywhere: replies are redacted on receipt (http_chat_client.h), whatever the
// key's length, and every logged string again.
//
// Cache: a reply is stored (cache_store) only after its code validated in the sandbox,
// and a cached reply is validated again before use (and dropped when it fails), so a
// reply that was refused — hostile, crashing, looping — is never replayed.
#pragma once

#include "engine/reward/author/llm_config.h"
#include "engine/reward/author/reward_author.h"

namespace grove::reward {

// Code from a reply: the largest fenced ```python (or unlabelled ```) block containing a
// def, else the largest `def` block of the plain text; empty when there is none.
std::string extract_code(const std::string& reply);

class LlmAuthor : public RewardAuthor {
 public:
  explicit LlmAuthor(LlmConfig config);
  ~LlmAuthor() override;
  std::string name() const override { return "llm"; }
  AuthorResult author(const std::string& instruction, const RewardModelInfo& info) override;
  const LlmConfig& config() const { return cfg_; }

 private:
  LlmConfig cfg_;
  std::unique_ptr<RewardSandbox> sandbox_;
};

}  // namespace grove::reward
