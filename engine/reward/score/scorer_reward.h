// ScorerReward: a Scorer as an env::BatchReward (one component "semantic"), so a
// semantic score can drive training directly or be combined with a reward program.
#pragma once

#include <memory>
#include <string>

#include "engine/env/step_batch.h"
#include "engine/reward/score/scorer.h"

namespace grove::reward::score {

class ScorerReward : public env::BatchReward {
 public:
  ScorerReward(std::shared_ptr<Scorer> scorer, const model::ModelSpec& spec, std::string instruction,
               float weight = 1.0f);
  env::RewardTerms evaluate(const env::StepBatch& batch) override;
  std::vector<std::string> component_names() const override { return {"semantic"}; }
  // Mean semantic score of the last evaluate() over all envs (the R_V average of C.1).
  float last_mean() const { return last_mean_; }

 private:
  std::shared_ptr<Scorer> scorer_;
  const model::ModelSpec* spec_;
  std::string instruction_;
  float weight_;
  float last_mean_ = 0.0f;
};

}  // namespace grove::reward::score
