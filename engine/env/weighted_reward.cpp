#include "engine/env/weighted_reward.h"

namespace grove::env {

std::vector<float> weighted_total(const RewardTerms& terms, const ComponentWeights& weights) {
  std::vector<float> out = terms.total;
  for (const auto& [name, w] : weights) {
    if (w == 1.0) continue;
    for (size_t c = 0; c < terms.names.size() && c < terms.values.size(); ++c) {
      if (terms.names[c] != name) continue;
      const auto& v = terms.values[c];
      for (size_t i = 0; i < out.size() && i < v.size(); ++i) out[i] += static_cast<float>((w - 1.0) * v[i]);
    }
  }
  return out;
}

WeightedReward::WeightedReward(std::shared_ptr<BatchReward> program, std::map<std::string, double> weights)
    : program_(std::move(program)), weights_(std::move(weights)) {}

RewardTerms WeightedReward::evaluate(const StepBatch& batch) {
  std::shared_ptr<BatchReward> p;
  ComponentWeights w;
  {
    std::lock_guard<std::mutex> lock(mu_);
    p = program_;
    w.assign(weights_.begin(), weights_.end());
  }
  RewardTerms t = p->evaluate(batch);
  t.total = weighted_total(t, w);
  return t;
}

std::vector<std::string> WeightedReward::component_names() const {
  std::lock_guard<std::mutex> lock(mu_);
  return program_->component_names();
}

void WeightedReward::set_weights(const std::map<std::string, double>& w) {
  std::lock_guard<std::mutex> lock(mu_);
  weights_ = w;
}

void WeightedReward::swap_program(std::shared_ptr<BatchReward> program) {
  std::lock_guard<std::mutex> lock(mu_);
  program_ = std::move(program);
}

}  // namespace grove::env
