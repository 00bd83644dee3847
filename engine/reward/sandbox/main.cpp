// grove-reward-sandbox: compiles and dry-runs reward programs for validate_program().
// One JSON request per stdin line; one result line per request on stdout, prefixed
// with @@GROVE-RESULT@@ (so anything the program prints cannot be mistaken for it).
//   grove-reward-sandbox --memory-mb N --cpu-seconds S    (S: CPU limit per request)
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include "engine/reward/sandbox_protocol.h"

namespace {
double cpu_used() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
}  // namespace

int main(int argc, char** argv) {
  long mem_mb = 4096, cpu_s = 30;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--memory-mb") == 0) mem_mb = std::atol(argv[++i]);
    else if (std::strcmp(argv[i], "--cpu-seconds") == 0) cpu_s = std::atol(argv[++i]);
  }
  rlimit as{static_cast<rlim_t>(mem_mb) << 20, static_cast<rlim_t>(mem_mb) << 20};
  setrlimit(RLIMIT_AS, &as);
  rlimit core{0, 0};
  setrlimit(RLIMIT_CORE, &core);
  // Warm up (the first TorchScript compile initialises the JIT), then say we are ready.
  {
    grove::reward::NormalizeResult warm;
    warm.ok = true;
    warm.entry = "warm";
    warm.source = "def warm(body_pos: Tensor) -> Tensor:\n    return body_pos * 2.0\n";
    warm.line_map = {1, 2};
    grove::env::StepBatch none;
    try {
      grove::reward::dry_run_in_process("", warm, none, 0);
    } catch (...) {
    }
  }
  std::fputs("@@GROVE-READY@@\n", stdout);
  std::fflush(stdout);
  std::string input;
  while (std::getline(std::cin, input)) {
    if (input.empty()) continue;
    // CPU limit for this request on top of what was used so far (soft limit; SIGXCPU kills).
    rlimit cpu{static_cast<rlim_t>(cpu_used() + cpu_s + 1), RLIM_INFINITY};
    setrlimit(RLIMIT_CPU, &cpu);
    grove::reward::ValidationResult r;
    std::string original, err;
    grove::reward::NormalizeResult norm;
    grove::env::StepBatch batch;
    int repeats = 1;
    if (!grove::reward::decode_request(input, &original, &norm, &batch, &repeats, &err)) {
      r.stage = "sandbox";
      r.error = "bad request: " + err;
    } else {
      try {
        r = grove::reward::dry_run_in_process(original, norm, batch, repeats);
      } catch (const std::bad_alloc&) {
        r.stage = "memory";
        r.error = "out of memory (std::bad_alloc) under the sandbox memory limit";
      } catch (const std::exception& e) {
        r.stage = "run";
        r.error = e.what();
      }
    }
    std::string out = "\n@@GROVE-RESULT@@" + grove::reward::encode_result(r) + "\n";
    std::fwrite(out.data(), 1, out.size(), stdout);
    std::fflush(stdout);
  }
  return 0;
}
