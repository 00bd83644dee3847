// What this process runs on, for benchmark JSON: which BLAS LibTorch loaded (the reference
// BLAS instead of OpenBLAS makes every matrix product ~15x slower).
#pragma once

#include <string>

namespace grove::cli {

// The resolved path of the library that provides sgemm_ ("" when none is loaded), and whether it
// is Debian's unoptimised reference implementation.
struct BlasInfo {
  std::string path;
  bool reference = false;
};
BlasInfo loaded_blas();

// /proc/loadavg as text ("" where there is none): benchmarks print it beside their numbers.
std::string loadavg_text();

}  // namespace grove::cli
