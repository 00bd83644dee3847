#include "app/cli/process_info.h"

#include <dlfcn.h>

#include <filesystem>
#include <fstream>

namespace grove::cli {

std::string loadavg_text() {
  std::ifstream in("/proc/loadavg");
  std::string s;
  std::getline(in, s);
  return s;
}

BlasInfo loaded_blas() {
  // The library that provides sgemm_ to this process is the one LibTorch's matrix products use.
  BlasInfo info;
  void* sym = dlsym(RTLD_DEFAULT, "sgemm_");
  Dl_info dl{};
  if (!sym || !dladdr(sym, &dl) || !dl.dli_fname) return info;
  std::error_code ec;
  const auto real = std::filesystem::canonical(dl.dli_fname, ec);
  info.path = ec ? std::string(dl.dli_fname) : real.string();
  // Debian's reference BLAS lives in .../blas/libblas.so.3 (OpenBLAS under .../openblas-*/).
  info.reference = info.path.find("/blas/libblas.so") != std::string::npos;
  return info;
}

}  // namespace grove::cli
