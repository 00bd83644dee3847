// grove-reward-sandbox: the child process untrusted reward programs live in.
//   grove-reward-sandbox --memory-mb N [--cpu-seconds S] [--serve]
//   grove-reward-sandbox --probe FILE [--probe-port P] [--skip namespaces|landlock|seccomp]...
//                                         (probe.h: what the isolation refuses, layer by layer)
// Isolation first (isolation.h: rlimits, namespaces, Landlock, seccomp), before LibTorch
// starts a thread; then a warm-up compile; then "@@GROVE-READY@@{isolation report}".
// One JSON request per stdin line (sandbox_protocol.h), one result line per request on
// stdout prefixed with @@GROVE-RESULT@@. In --serve mode fd 3 is the parent's memfd
// holding eval batches. The program's source is normalised here, not in the parent.
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>
#include <string>

#include "engine/reward/program/reward_program.h"
#include "engine/reward/program/sandbox/isolation.h"
#include "engine/reward/program/sandbox/probe.h"
#include "engine/reward/program/sandbox_protocol.h"

// In a sanitizer build (scripts/test.sh --sanitize) RLIMIT_AS cannot hold (isolation.cpp), so
// ASan itself refuses a single allocation above the default 4096 MB limit as out of memory (the
// "memory" stage, as RLIMIT_AS gives), and leak checking is off: it needs ptrace, which the
// seccomp filter refuses, and LibTorch keeps allocations until exit.
#if defined(__SANITIZE_ADDRESS__)
#define GROVE_SANDBOX_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GROVE_SANDBOX_ASAN 1
#endif
#endif
#ifdef GROVE_SANDBOX_ASAN
extern "C" const char* __asan_default_options() {
  return "allocator_may_return_null=1:max_allocation_size_mb=4096:detect_leaks=0";
}
#endif

namespace {

using namespace grove::reward;

double cpu_used() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

void reply(const std::string& json) {
  std::string out = "\n" + std::string(kResultMarker) + json + "\n";
  std::fwrite(out.data(), 1, out.size(), stdout);
  std::fflush(stdout);
}

bool is_memory(const std::string& e) {
  return e.find("can't allocate memory") != std::string::npos || e.find("bad_alloc") != std::string::npos ||
         e.find("DefaultCPUAllocator") != std::string::npos;
}

// The memfd of --serve mode, mapped at the size the parent says it has.
struct SharedBatch {
  float* map = nullptr;
  size_t bytes = 0;
  bool remap(size_t want, std::string* err) {
    if (want == bytes && map) return true;
    struct stat st{};
    if (fstat(3, &st) != 0 || static_cast<size_t>(st.st_size) < want) {
      *err = "the batch memory (fd 3) is smaller than announced";
      return false;
    }
    if (map) munmap(map, bytes);
    void* p = mmap(nullptr, want, PROT_READ | PROT_WRITE, MAP_SHARED, 3, 0);
    if (p == MAP_FAILED) {
      map = nullptr;
      bytes = 0;
      *err = std::string("mapping the batch memory: ") + std::strerror(errno);
      return false;
    }
    map = static_cast<float*>(p);
    bytes = want;
    return true;
  }
};

ValidationResult do_validate(const SandboxRequest& q) {
  ValidationResult r;
  r.normalization = normalize_reward_source(q.original, q.info);
  if (!r.normalization.ok) {
    r.stage = "normalize";
    r.error = r.normalization.error;
    r.line = r.normalization.error_line;
    return r;
  }
  r = dry_run_in_process(q.original, r.normalization, q.batch, q.repeats, q.check_ops);
  return r;
}

LoadResult do_load(const SandboxRequest& q, std::unique_ptr<RewardProgram>* prog) {
  LoadResult r;
  r.normalization = normalize_reward_source(q.original, q.info);
  if (!r.normalization.ok) {
    r.stage = "normalize";
    r.error = r.normalization.error;
    r.line = r.normalization.error_line;
    return r;
  }
  try {
    *prog = RewardProgram::from_normalized(q.original, r.normalization, q.check_ops);
    r.ok = true;
    r.stage = "ok";
  } catch (const ProgramError& e) {
    r.stage = e.stage;
    r.error = e.what();
    r.line = e.line;
  }
  return r;
}

EvalResult do_eval(const SandboxRequest& q, RewardProgram* prog, SharedBatch& shm) {
  EvalResult r;
  if (!prog) {
    r.stage = "sandbox";
    r.error = "no program loaded";
    return r;
  }
  const ShmLayout L = ShmLayout::of(q.n, q.bodies, q.dofs);
  if (q.n < 0 || q.bodies < 0 || q.dofs < 0 || L.floats * sizeof(float) > q.bytes) {
    r.stage = "sandbox";
    r.error = "the batch does not fit the announced memory";
    return r;
  }
  if (!shm.remap(q.bytes, &r.error)) {
    r.stage = "sandbox";
    return r;
  }
  BatchView v;
  v.n = q.n;
  v.bodies = q.bodies;
  v.dofs = q.dofs;
  v.body_states = shm.map + L.body_states;
  v.dof_pos = shm.map + L.dof_pos;
  v.dof_vel = shm.map + L.dof_vel;
  v.contacts = shm.map + L.contacts;
  v.progress = shm.map + L.progress;
  try {
    grove::env::RewardTerms t = prog->evaluate(v);
    if (t.names.size() > static_cast<size_t>(kMaxComponents)) {
      r.stage = "check";
      r.error = std::to_string(t.names.size()) + " components; at most " + std::to_string(kMaxComponents) +
                " are supported";
      return r;
    }
    const size_t N = static_cast<size_t>(q.n);
    std::memcpy(shm.map + L.total, t.total.data(), N * sizeof(float));
    for (size_t c = 0; c < t.values.size(); ++c)
      std::memcpy(shm.map + L.components + c * N, t.values[c].data(), N * sizeof(float));
    r.names = t.names;
    r.ok = true;
    r.stage = "ok";
  } catch (const ProgramError& e) {
    r.stage = is_memory(e.what()) ? "memory" : e.stage;
    r.error = e.what();
    r.line = e.line;
  } catch (const std::bad_alloc&) {
    r.stage = "memory";
    r.error = "out of memory (std::bad_alloc) under the sandbox memory limit";
  } catch (const std::exception& e) {
    r.stage = is_memory(e.what()) ? "memory" : "run";
    r.error = e.what();
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  long mem_mb = 4096, cpu_s = 30;
  bool serve = false;
  std::string probe;
  int probe_port = 0;
  grove::reward::sandbox::IsolationSkip skip;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--memory-mb") == 0 && i + 1 < argc) mem_mb = std::atol(argv[++i]);
    else if (std::strcmp(argv[i], "--cpu-seconds") == 0 && i + 1 < argc) cpu_s = std::atol(argv[++i]);
    else if (std::strcmp(argv[i], "--serve") == 0) serve = true;
    else if (std::strcmp(argv[i], "--probe") == 0 && i + 1 < argc) probe = argv[++i];
    else if (std::strcmp(argv[i], "--probe-port") == 0 && i + 1 < argc) probe_port = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--skip") == 0 && i + 1 < argc) {
      const std::string layer = argv[++i];
      skip.namespaces |= layer == "namespaces";
      skip.landlock |= layer == "landlock";
      skip.seccomp |= layer == "seccomp";
    }
  }
  if (probe.empty()) skip = {};  // layers are left out only to probe the others
  grove::reward::sandbox::IsolationReport iso = grove::reward::sandbox::isolate(mem_mb, skip);
  if (!probe.empty()) return grove::reward::sandbox::run_probe(probe, probe_port, iso);
  if (!iso.seccomp) {
    const char* weak = std::getenv("GROVE_SANDBOX_ALLOW_WEAK");
    if (!weak || std::strcmp(weak, "1") != 0) {
      std::fprintf(stderr,
                   "grove-reward-sandbox: refusing to run untrusted reward code: the seccomp filter could not be "
                   "installed (%s). Set GROVE_SANDBOX_ALLOW_WEAK=1 to run with the remaining layers: %s\n",
                   iso.notes.empty() ? "unknown reason" : iso.notes.back().c_str(), iso.json().c_str());
      return 3;
    }
  }
  // Warm up (the first TorchScript compile initialises the JIT), then say we are ready.
  {
    NormalizeResult warm;
    warm.ok = true;
    warm.entry = "warm";
    warm.source = "def warm(body_pos: Tensor) -> Tensor:\n    return body_pos * 2.0\n";
    warm.line_map = {1, 2};
    grove::env::StepBatch none;
    try {
      dry_run_in_process("", warm, none, 0, false);
    } catch (...) {
    }
  }
  std::string ready = std::string(kReadyMarker) + iso.json() + "\n";
  std::fputs(ready.c_str(), stdout);
  std::fflush(stdout);
  std::unique_ptr<RewardProgram> prog;
  SharedBatch shm;
  std::string input;
  while (std::getline(std::cin, input)) {
    if (input.empty()) continue;
    SandboxRequest q;
    std::string err;
    if (!decode_request(input, &q, &err)) {
      ValidationResult r;
      r.stage = "sandbox";
      r.error = "bad request: " + err;
      reply(encode_result(r));
      continue;
    }
    if (q.op == "eval") {
      reply(encode_eval_result(do_eval(q, prog.get(), shm)));
      continue;
    }
    if (q.op == "load" && !serve) {
      LoadResult r;
      r.stage = "sandbox";
      r.error = "load needs --serve";
      reply(encode_load_result(r));
      continue;
    }
    // CPU limit for this request on top of what was used so far (soft limit; SIGXCPU kills).
    rlimit cpu{static_cast<rlim_t>(cpu_used() + cpu_s + 1), RLIM_INFINITY};
    setrlimit(RLIMIT_CPU, &cpu);
    if (q.op == "load") {
      reply(encode_load_result(do_load(q, &prog)));
      // Calls are bounded by the parent's per-call deadline from here on.
      rlimit none{RLIM_INFINITY, RLIM_INFINITY};
      setrlimit(RLIMIT_CPU, &none);
      continue;
    }
    ValidationResult r;
    try {
      r = do_validate(q);
    } catch (const std::bad_alloc&) {
      r.stage = "memory";
      r.error = "out of memory (std::bad_alloc) under the sandbox memory limit";
    } catch (const std::exception& e) {
      r.stage = "run";
      r.error = e.what();
    }
    reply(encode_result(r));
  }
  return 0;
}
