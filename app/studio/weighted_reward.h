// WeightedReward: a reward program with the studio's per-component weights applied
// (total + sum (w - 1) * component, plan::weighted_total's rule, so the preview and the
// trainer score the same thing). The weights and the program can change from another
// thread (the trainer's hooks) between evaluate() calls.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "engine/env/step_batch.h"

namespace grove::studio {

class WeightedReward : public env::BatchReward {
 public:
  WeightedReward(std::shared_ptr<env::BatchReward> program, std::map<std::string, double> weights);
  env::RewardTerms evaluate(const env::StepBatch& batch) override;
  std::vector<std::string> component_names() const override;
  void set_weights(const std::map<std::string, double>& w);
  void swap_program(std::shared_ptr<env::BatchReward> program);

 private:
  mutable std::mutex mu_;
  std::shared_ptr<env::BatchReward> program_;
  std::map<std::string, double> weights_;
};

}  // namespace grove::studio
