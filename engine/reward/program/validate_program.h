// Validation before use: a dry run of a reward program on a batch of states, in a child
// process (grove-reward-sandbox, isolated as sandbox/isolation.h says) under a
// wall-clock timeout and an address-space limit, so an infinite loop, a 1e12-element
// allocation or a crash cannot hang or kill the caller. The source is size-checked here
// (source_limits.h) and normalised in the child.
//
// Checks: it is within the source limits; it normalises and compiles; every op of the
// compiled graph is on the allow-list (op_allowlist.h; stage "ops"); it runs; total is
// floating point with shape [N]; every component is [N]; all values finite; component
// names non-empty, at most 64 printable characters, at most 32 of them; the same names
// for 1- and 5-env slices of the batch (no hard-coded N, no branch on the dry-run size). Errors are kept verbatim, line numbers mapped back to the
// original source (normalize.h).
//
// The sandbox executable: $GROVE_REWARD_SANDBOX when set, else the path baked in at
// build time, else `grove-reward-sandbox` beside the running executable.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/env/step_batch.h"
#include "engine/reward/program/normalize.h"
#include "engine/reward/program/reward_inputs.h"
#include "engine/reward/program/sandbox_session.h"

namespace grove::reward {

struct ValidationLimits {
  double timeout_s = 20.0;      // wall clock per program (compile + runs), after start-up
  double startup_timeout_s = kDefaultSandboxStartupS;  // for the sandbox to load LibTorch and warm up
  int64_t memory_mb = 4096;     // RLIMIT_AS of the child
  int batch_n = 64;             // size of the generated dry batch when none is given
  uint64_t seed = 1;            // of the generated dry batch
  int repeats = 3;              // timed evaluations
  bool check_ops = true;        // the op allow-list (only tests switch it off)
};

struct ValidationResult {
  bool ok = false;
  // "ok" | "normalize" | "compile" | "ops" | "run" | "check" | "timeout" | "memory" | "crash" | "sandbox"
  std::string stage;
  std::string error;                   // verbatim, lines mapped to the original source
  int line = 0;                        // original line of the error, 0 when unknown
  std::vector<std::string> components;
  double mean_total = 0.0;
  double std_total = 0.0;
  double seconds_per_call = 0.0;
  // Spread score in [0, 1): std / (|mean| + std). A reward that does not change with the
  // state cannot teach anything; the LLM author ranks samples by this.
  double spread_score = 0.0;
  NormalizeResult normalization;

  // Human/LLM-readable summary: the stage, the error verbatim, the rewrites applied.
  std::string report() const;
};

// A running sandbox that validates many programs: start-up (loading LibTorch, ~1-2 s) is
// paid once. A program that times out, crashes or exhausts memory gets the child killed;
// the next validate() starts a fresh one. Not thread-safe: one validate() at a time.
class RewardSandbox {
 public:
  explicit RewardSandbox(ValidationLimits limits = {});
  ~RewardSandbox();
  RewardSandbox(const RewardSandbox&) = delete;
  RewardSandbox& operator=(const RewardSandbox&) = delete;
  ValidationResult validate(const std::string& source, const RewardModelInfo& info,
                            const env::StepBatch* batch = nullptr);
  const ValidationLimits& limits() const { return limits_; }
  // What the child applied (empty before the first validate()).
  const IsolationInfo& isolation() const;

 private:
  struct Impl;
  ValidationLimits limits_;
  std::unique_ptr<Impl> impl_;
};

// One-shot: RewardSandbox(limits).validate(...). `batch` may be null: a dry_batch(info, limits.batch_n, limits.seed) is used.
ValidationResult validate_program(const std::string& source, const RewardModelInfo& info,
                                  const env::StepBatch* batch = nullptr, const ValidationLimits& limits = {});

// The in-process part the sandbox runs (compile + checks). Never call it on untrusted
// code outside the sandbox.
ValidationResult dry_run_in_process(const std::string& original, const NormalizeResult& norm,
                                    const env::StepBatch& batch, int repeats, bool check_ops = true);

std::string sandbox_path();

}  // namespace grove::reward
