// EpisodeStats: the per-iteration bookkeeping every algorithm shares — running
// episode returns per env, means of every reward component (Info.terms), the
// expert reward and assist usage. Torch-free; its state goes into checkpoints.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "engine/env/env.h"
#include "engine/learn/algorithm.h"

namespace grove::learn {

class EpisodeStats {
 public:
  void reset(int num_envs);          // new episodes everywhere (after VecEnv::reset)
  void begin_iteration();
  void record(const env::VecStep& step);
  // Fills the episode / component / expert / assist fields of `out`.
  void fill(IterationStats& out) const;

  std::string save() const;
  void load(const std::string& bytes);

 private:
  std::vector<double> running_return_;
  std::vector<int64_t> running_length_;
  // This iteration.
  int64_t steps_ = 0;
  int episodes_ = 0;
  double return_sum_ = 0, length_sum_ = 0, reward_sum_ = 0;
  int64_t expert_steps_ = 0;
  double expert_sum_ = 0, assist_sum_ = 0;
  int64_t diverged_ = 0;
  std::vector<std::pair<std::string, double>> components_;  // sums
};

}  // namespace grove::learn
