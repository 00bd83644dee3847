// RewardAuthor: instruction + model description -> reward program source with provenance.
// Implementations: offline_author.h (built in, deterministic) and llm_author.h.
#pragma once

#include <string>
#include <vector>

#include "engine/reward/program/reward_inputs.h"
#include "engine/reward/program/validate_program.h"

namespace grove::reward {

struct AuthorResult {
  bool ok = false;
  std::string source;                    // the reward program (TorchScript), when ok
  std::string author;                    // "offline" | "llm"
  std::string provenance;                // how it was made (terms chosen / model, round, sample)
  std::string message;                   // on failure: why, in plain words (a refusal says so)
  bool unavailable = false;              // on failure: a resource (the LLM endpoint) could not be reached
  std::vector<std::string> suggestions;  // nearest supported phrasings (offline refusals)
  ValidationResult validation;           // the sandbox dry run of `source`
};

class RewardAuthor {
 public:
  virtual ~RewardAuthor() = default;
  virtual std::string name() const = 0;
  virtual AuthorResult author(const std::string& instruction, const RewardModelInfo& info) = 0;
};

}  // namespace grove::reward
