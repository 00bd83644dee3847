// RewardProgram: a TorchScript reward compiled at run time (torch::jit::compile) and
// called once per step on the whole batch. Torch-free header (pimpl).
//
// Promises:
//   - create() normalises the source (normalize.h) and compiles it in this process.
//     Compiling cannot hang, but running unknown code can: validate it first in the
//     sandbox (validate_program.h) — the authors do — and only then use it here.
//   - evaluate() returns total [N] and every component [N] (float32), in the order the
//     program's dict lists them. Shape or dtype mismatches and runtime failures throw
//     ProgramError with the TorchScript message verbatim, line numbers mapped back to
//     the original source.
//   - Thread-compatible: one evaluate() at a time per program.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/env/step_batch.h"
#include "engine/reward/normalize.h"
#include "engine/reward/reward_inputs.h"

namespace grove::reward {

struct ProgramError : std::runtime_error {
  ProgramError(const std::string& stage, const std::string& what, int line = 0)
      : std::runtime_error(what), stage(stage), line(line) {}
  std::string stage;  // "normalize" | "compile" | "run" | "check"
  int line;           // original source line, 0 when unknown
};

class RewardProgram : public env::BatchReward {
 public:
  ~RewardProgram() override;
  // Normalises and compiles. Throws ProgramError (stage normalize or compile).
  static std::unique_ptr<RewardProgram> create(const std::string& source, const RewardModelInfo& info);
  // Compiles an already normalised source (the sandbox uses this).
  static std::unique_ptr<RewardProgram> from_normalized(const std::string& original, NormalizeResult n);

  env::RewardTerms evaluate(const env::StepBatch& batch) override;
  // Component names of the last evaluate() (empty before the first call).
  std::vector<std::string> component_names() const override;

  const std::string& original_source() const;
  const NormalizeResult& normalization() const;
  const std::string& entry() const;

 private:
  RewardProgram();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace grove::reward
