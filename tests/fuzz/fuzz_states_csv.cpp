// libFuzzer: the states CSV reader (grove play / eval --states).
#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/sim/state_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    grove::sim::parse_state_csv(std::string(reinterpret_cast<const char*>(data), size), "fuzz.csv");
  } catch (const grove::sim::StateCsvError&) {
  }
  return 0;
}
