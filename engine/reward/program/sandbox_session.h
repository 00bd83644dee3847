// SandboxSession: one untrusted reward program living in a persistent
// grove-reward-sandbox child (sandbox/main.cpp, isolated as sandbox/isolation.h says),
// called once per step for training, planning and evaluation alike.
//
//   parent                                  child (seccomp, Landlock, namespaces, rlimits)
//   load(source, info) --JSON line-------->  normalise (source_limits.h) + compile + op check
//                      <--normalisation----
//   evaluate(batch): batch -> memfd (fd 3, shared mapping, seals: no shrinking)
//                    {"op":"eval",n,...} -> evaluate in place, totals/components -> memfd
//                    <--{"ok",names}------   (a few hundred bytes per call on the socket)
//
// Limits: each call has a wall-clock deadline (SandboxLimits::call_timeout_s); past it
// the child is killed and evaluate() throws ProgramError("timeout"). An allocation past
// memory_mb throws ProgramError("memory"); a crash, ProgramError("crash"). After any of
// them the session is dead: every later call throws with the first cause (a hostile
// program is never restarted, and never run in this process). Thread-safe (calls are
// serialised).
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "engine/model/body_state.h"
#include "engine/env/step_batch.h"
#include "engine/reward/program/normalize.h"
#include "engine/reward/program/program_error.h"
#include "engine/reward/program/reward_inputs.h"

namespace grove::reward {

// Wall clock for a new child to load LibTorch and report ready. The sanitizer build
// (-DGROVE_SANITIZE=ON: the child's LibTorch-using code instrumented by ASan + UBSan) starts it
// several times slower, 65 s measured at load 12 on 2 cores, so there the default is 5x; every
// other limit is the same in both builds.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr double kDefaultSandboxStartupS = 300.0;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr double kDefaultSandboxStartupS = 300.0;
#else
inline constexpr double kDefaultSandboxStartupS = 60.0;
#endif
#else
inline constexpr double kDefaultSandboxStartupS = 60.0;
#endif

struct SandboxLimits {
  double call_timeout_s = 10.0;     // wall clock per evaluate()
  double load_timeout_s = 20.0;     // normalise + compile + op check
  double startup_timeout_s = kDefaultSandboxStartupS;  // loading LibTorch in the child
  int64_t memory_mb = 4096;         // RLIMIT_AS of the child
  // The op allow-list. Only tests and diagnostics switch it off, to show that the
  // process isolation holds on its own.
  bool check_ops = true;
};

// Borrowed row-major float32 arrays; null dof/contact/progress arrays read as zeros.
struct BatchView {
  int n = 0, bodies = 0, dofs = 0;
  const float* body_states = nullptr;  // [n, bodies, kBodyStateWidth]
  const float* dof_pos = nullptr;      // [n, dofs]
  const float* dof_vel = nullptr;
  const float* contacts = nullptr;     // [n, bodies]
  const float* progress = nullptr;     // [n]
  static BatchView of(const env::StepBatch& b);
};

// What the child managed to apply (sandbox/isolation.h), from its READY line.
struct IsolationInfo {
  bool rlimits = false, user_namespace = false, network_namespace = false, readonly_mounts = false;
  bool seccomp = false;
  int landlock_abi = 0;
  std::vector<std::string> notes;
  // "seccomp, landlock v3, user+net+mount namespaces (read-only mounts), rlimits"
  // followed by "; missing: ..." for what is not there.
  std::string summary() const;
};

class SandboxSession {
 public:
  explicit SandboxSession(SandboxLimits limits = {});
  ~SandboxSession();
  SandboxSession(const SandboxSession&) = delete;
  SandboxSession& operator=(const SandboxSession&) = delete;

  // Starts the child and loads the program there. Throws ProgramError.
  NormalizeResult load(const std::string& source, const RewardModelInfo& info);
  // Throws ProgramError (run, check, timeout, memory, crash, sandbox).
  env::RewardTerms evaluate(const env::StepBatch& batch);
  const IsolationInfo& isolation() const;
  const SandboxLimits& limits() const { return limits_; }

 private:
  struct Impl;
  SandboxLimits limits_;
  std::unique_ptr<Impl> impl_;
  std::mutex mu_;
};

// Parses the JSON of the child's READY line.
IsolationInfo parse_isolation(const std::string& json);

}  // namespace grove::reward
