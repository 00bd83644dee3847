// libFuzzer: reward program sources (LLM replies' code, [reward] program files, studio edits)
// through the source limits and the normaliser (normalize_reward_source), then the mapping of
// compiler errors back to original lines with the source itself as the "error" text (it quotes
// untrusted text, "line N" with any N included). No LibTorch: the normaliser is plain text code.
#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/reward/program/normalize.h"
#include "engine/reward/program/reward_inputs.h"
#include "engine/reward/program/source_limits.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace grove::reward;
  static const RewardModelInfo info = humanoid15_info();
  const std::string source(reinterpret_cast<const char*>(data), size);
  (void)check_source_limits(source);
  NormalizeResult r = normalize_reward_source(source, info);
  if (r.ok && r.source.empty()) __builtin_trap();  // ok promises a program
  if (!r.ok && r.error.empty()) __builtin_trap();  // an error says what went wrong
  (void)r.map_error(source.substr(0, 4096));
  (void)r.first_error_line(source.substr(0, 4096));
  (void)r.rewrites_text();
  return 0;
}
