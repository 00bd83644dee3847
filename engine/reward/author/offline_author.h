// The offline author: deterministic, no network. Maps an instruction to reward terms
// (instruction_parser.h -> term_templates.h -> code_writer.h) and validates the result
// in the sandbox. Outside its vocabulary it refuses, naming the words it did not
// understand and the nearest supported phrasings (OFFLINE_VOCABULARY.md). For models
// without some body parts it says which ones are unavailable.
#pragma once

#include <memory>

#include "engine/reward/author/reward_author.h"

namespace grove::reward {

class OfflineAuthor : public RewardAuthor {
 public:
  // validate: run the sandbox dry run (set false for pure code generation, e.g. docs).
  explicit OfflineAuthor(ValidationLimits limits = {}, bool validate = true);
  ~OfflineAuthor() override;
  std::string name() const override { return "offline"; }
  AuthorResult author(const std::string& instruction, const RewardModelInfo& info) override;

 private:
  ValidationLimits limits_;
  bool validate_;
  std::unique_ptr<RewardSandbox> sandbox_;
};

}  // namespace grove::reward
