// Per-component reward weights: the one rule shared by the planner, the studio and headless
// runs. A reward is treated as additive over its components, so a weight w on component c
// changes the total by (w - 1) * c; components not named keep weight 1, unknown names are
// ignored. WeightedReward applies the rule to a reward program: the project's
// [reward.component_weights] in `grove run`, the studio's sliders in a session.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "engine/env/step_batch.h"

namespace grove::env {

// name -> multiplier.
using ComponentWeights = std::vector<std::pair<std::string, double>>;

// total[i] + sum over weighted components of (w - 1) * value[i], for every row.
std::vector<float> weighted_total(const RewardTerms& terms, const ComponentWeights& weights);

// A reward program with per-component weights applied to its total (its components are
// reported unweighted). The weights and the program can change from another thread (the
// trainer's hooks) between evaluate() calls.
class WeightedReward : public BatchReward {
 public:
  WeightedReward(std::shared_ptr<BatchReward> program, std::map<std::string, double> weights);
  RewardTerms evaluate(const StepBatch& batch) override;
  std::vector<std::string> component_names() const override;
  void set_weights(const std::map<std::string, double>& w);
  void swap_program(std::shared_ptr<BatchReward> program);

 private:
  mutable std::mutex mu_;
  std::shared_ptr<BatchReward> program_;
  std::map<std::string, double> weights_;
};

}  // namespace grove::env
