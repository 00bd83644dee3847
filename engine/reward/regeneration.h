// The reward-regeneration rule of seed 000 C.1: ask the author for a new program when
// the mean vision score (R_V averaged over all envs) has decreased for 8 consecutive
// observations and the latest mean is below 0.1. "Decreased" is strict (equal values
// break the run); "below" is strict (0.1 exactly does not trigger). After a trigger the
// run starts afresh (the new program gets its own history).
#pragma once

#include <cstddef>
#include <vector>

namespace grove::reward {

struct RegenerationRule {
  int consecutive_decreases = 8;
  double threshold = 0.1;
};

class RegenerationMonitor {
 public:
  explicit RegenerationMonitor(RegenerationRule rule = {}) : rule_(rule) {}
  // Adds one mean vision score; true when the author should be asked for a new program.
  bool observe(double mean_vision_score);
  void reset();  // after a swap
  int decreases() const { return decreases_; }
  const RegenerationRule& rule() const { return rule_; }

 private:
  RegenerationRule rule_;
  bool has_last_ = false;
  double last_ = 0.0;
  int decreases_ = 0;
};

// The same rule on a whole series: the indices at which regeneration triggers.
std::vector<size_t> regeneration_points(const std::vector<double>& series, RegenerationRule rule = {});

}  // namespace grove::reward
