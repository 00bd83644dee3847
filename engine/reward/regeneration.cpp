#include "engine/reward/regeneration.h"

namespace grove::reward {

bool RegenerationMonitor::observe(double v) {
  if (has_last_ && v < last_) ++decreases_;
  else decreases_ = 0;
  has_last_ = true;
  last_ = v;
  if (decreases_ >= rule_.consecutive_decreases && v < rule_.threshold) {
    reset();
    return true;
  }
  return false;
}

void RegenerationMonitor::reset() {
  has_last_ = false;
  decreases_ = 0;
}

std::vector<size_t> regeneration_points(const std::vector<double>& series, RegenerationRule rule) {
  RegenerationMonitor m(rule);
  std::vector<size_t> out;
  for (size_t i = 0; i < series.size(); ++i)
    if (m.observe(series[i])) out.push_back(i);
  return out;
}

}  // namespace grove::reward
