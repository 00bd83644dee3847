// Metrics a training run logs that measure wall-clock time (throughput, the time/ phase
// durations, the distributed train/*_seconds diagnostics): they differ between two otherwise identical deterministic runs, so tests that
// compare runs value by value skip them.
#pragma once

#include <string>

namespace grove::test {

inline bool is_wall_clock_metric(const std::string& name) {
  return name == "steps_per_second" || name.rfind("time/", 0) == 0 ||
         (name.rfind("train/", 0) == 0 && name.size() > 8 && name.compare(name.size() - 8, 8, "_seconds") == 0);
}

}  // namespace grove::test
