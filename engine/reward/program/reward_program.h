// RewardProgram: a TorchScript reward compiled at run time (torch::jit::compile) and
// called once per step on the whole batch. Torch-free header (pimpl).
//
// Two homes, one interface:
//   - create(): normalised and compiled in this process, called in this process. Only
//     for the built-in offline author's programs (trusted: generated from templates).
//   - create_sandboxed(): every other program (LLM, file, user edit) — untrusted. It is
//     normalised, compiled and op-checked (op_allowlist.h) inside a persistent
//     grove-reward-sandbox child (sandbox_session.h), and every evaluate() runs there:
//     batches through shared memory, a per-call time limit, a memory limit, no network,
//     no writable file system. A call that breaks a limit throws ProgramError (stage
//     "timeout", "memory" or "crash") and the child is gone for good: the run ends with
//     that error instead of hanging, it never runs the program in this process.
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
#include "engine/reward/program/normalize.h"
#include "engine/reward/program/program_error.h"
#include "engine/reward/program/reward_inputs.h"
#include "engine/reward/program/sandbox_session.h"

namespace grove::reward {

class RewardProgram : public env::BatchReward {
 public:
  ~RewardProgram() override;
  // Normalises and compiles. Throws ProgramError (stage normalize or compile).
  static std::unique_ptr<RewardProgram> create(const std::string& source, const RewardModelInfo& info);
  // Compiles an already normalised source (the sandbox uses this). check_ops: walk the
  // compiled graph against the op allow-list (ProgramError stage "ops" with the line).
  static std::unique_ptr<RewardProgram> from_normalized(const std::string& original, NormalizeResult n,
                                                        bool check_ops = false);
  // Untrusted code: everything happens in a sandbox child (see above). Throws
  // ProgramError (normalize, compile, ops, sandbox, timeout).
  static std::unique_ptr<RewardProgram> create_sandboxed(const std::string& source, const RewardModelInfo& info,
                                                         const SandboxLimits& limits = {});
  // create() for the built-in author ("offline"), create_sandboxed() for any other origin.
  static std::unique_ptr<RewardProgram> create_for(const std::string& author, const std::string& source,
                                                   const RewardModelInfo& info);

  env::RewardTerms evaluate(const env::StepBatch& batch) override;
  // The same on borrowed arrays (the sandbox child evaluates shared memory in place).
  env::RewardTerms evaluate(const BatchView& batch);
  bool sandboxed() const;
  // The sandbox's isolation layers (IsolationInfo::summary()); empty in process.
  std::string isolation_summary() const;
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
