// Test fixtures written under the temp directory are removed when the test process exits
// (CTest runs every case in its own process; nothing piles up in /tmp across runs).
#pragma once

#include <filesystem>
#include <mutex>
#include <system_error>
#include <vector>

namespace grove::test {

class TempCleanup {
 public:
  static void remove_at_exit(const std::filesystem::path& p) {
    TempCleanup& t = instance();
    std::lock_guard<std::mutex> lock(t.mu_);
    t.paths_.push_back(p);
  }
  ~TempCleanup() {
    std::error_code ec;
    for (const auto& p : paths_) std::filesystem::remove_all(p, ec);
  }

 private:
  static TempCleanup& instance() {
    static TempCleanup t;
    return t;
  }
  std::mutex mu_;
  std::vector<std::filesystem::path> paths_;
};

}  // namespace grove::test
