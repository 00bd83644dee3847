#include "app/studio/weighted_reward.h"

#include "engine/plan/predictive_sampler.h"

namespace grove::studio {

WeightedReward::WeightedReward(std::shared_ptr<env::BatchReward> program, std::map<std::string, double> weights)
    : program_(std::move(program)), weights_(std::move(weights)) {}

env::RewardTerms WeightedReward::evaluate(const env::StepBatch& batch) {
  std::shared_ptr<env::BatchReward> p;
  plan::ComponentWeights w;
  {
    std::lock_guard<std::mutex> lock(mu_);
    p = program_;
    w.assign(weights_.begin(), weights_.end());
  }
  env::RewardTerms t = p->evaluate(batch);
  t.total = plan::weighted_total(t, w);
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

void WeightedReward::swap_program(std::shared_ptr<env::BatchReward> program) {
  std::lock_guard<std::mutex> lock(mu_);
  program_ = std::move(program);
}

}  // namespace grove::studio
