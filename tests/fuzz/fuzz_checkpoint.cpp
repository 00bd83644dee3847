// libFuzzer: the resume checkpoint decoder (manifest JSON, checksums, sections).
#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/learn/checkpoint.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    grove::learn::decode_checkpoint(std::string(reinterpret_cast<const char*>(data), size), "fuzz.ckpt");
  } catch (const grove::learn::CheckpointError&) {
  }
  return 0;
}
