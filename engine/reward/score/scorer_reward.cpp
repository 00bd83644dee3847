#include "engine/reward/score/scorer_reward.h"

#include <cmath>
#include <stdexcept>

namespace grove::reward::score {

ScorerReward::ScorerReward(std::shared_ptr<Scorer> scorer, const model::ModelSpec& spec, std::string instruction,
                           float weight)
    : scorer_(std::move(scorer)), spec_(&spec), instruction_(std::move(instruction)), weight_(weight) {
  if (!scorer_) throw std::invalid_argument("ScorerReward without a scorer");
}

env::RewardTerms ScorerReward::evaluate(const env::StepBatch& batch) {
  ScoreBatch sb;
  sb.spec = spec_;
  sb.instruction = instruction_;
  sb.n = batch.n;
  sb.bodies = batch.bodies;
  sb.dofs = batch.dofs;
  sb.body_states = batch.body_states;
  sb.dof_pos = batch.dof_pos;
  std::vector<float> s = scorer_->score(sb);
  if (static_cast<int>(s.size()) != batch.n) throw std::runtime_error("scorer returned the wrong number of scores");
  env::RewardTerms t;
  t.names = {"semantic"};
  t.values = {s};
  t.total.resize(batch.n);
  double sum = 0;
  for (int i = 0; i < batch.n; ++i) {
    float v = std::isfinite(s[i]) ? s[i] : 0.0f;
    t.values[0][i] = v;
    t.total[i] = weight_ * v;
    sum += v;
  }
  last_mean_ = batch.n ? static_cast<float>(sum / batch.n) : 0.0f;
  return t;
}

}  // namespace grove::reward::score
