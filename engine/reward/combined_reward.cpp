#include "engine/reward/combined_reward.h"

#include <cmath>

namespace grove::reward {

CombinedReward::CombinedReward(std::shared_ptr<env::BatchReward> language, RewardWeights weights,
                               std::shared_ptr<env::BatchReward> task)
    : language_(std::move(language)), task_(std::move(task)), weights_(weights) {}

void CombinedReward::set_weights(const RewardWeights& w) {
  std::lock_guard<std::mutex> l(mu_);
  weights_ = w;
}
RewardWeights CombinedReward::weights() const {
  std::lock_guard<std::mutex> l(mu_);
  return weights_;
}
void CombinedReward::set_vision_scores(std::vector<float> v) {
  std::lock_guard<std::mutex> l(mu_);
  vision_ = std::move(v);
}
void CombinedReward::set_vision(std::shared_ptr<env::BatchReward> vision) {
  std::lock_guard<std::mutex> l(mu_);
  vision_reward_ = std::move(vision);
}

double CombinedReward::take_vision_mean() {
  std::lock_guard<std::mutex> l(mu_);
  double m = vision_count_ > 0 ? vision_sum_ / static_cast<double>(vision_count_) : std::nan("");
  vision_sum_ = 0.0;
  vision_count_ = 0;
  return m;
}

void CombinedReward::set_assist(std::vector<float> v) {
  std::lock_guard<std::mutex> l(mu_);
  assist_ = std::move(v);
}
void CombinedReward::set_task(std::shared_ptr<env::BatchReward> task) {
  std::lock_guard<std::mutex> l(mu_);
  task_ = std::move(task);
  ++structure_version_;
}
void CombinedReward::set_posture(std::shared_ptr<env::BatchReward> posture) {
  std::lock_guard<std::mutex> l(mu_);
  posture_ = std::move(posture);
  ++structure_version_;
}
bool CombinedReward::has_posture() const {
  std::lock_guard<std::mutex> l(mu_);
  return posture_ != nullptr;
}
void CombinedReward::swap_language(std::shared_ptr<env::BatchReward> language) {
  std::lock_guard<std::mutex> l(mu_);
  language_ = std::move(language);
  ++version_;
  ++structure_version_;
}
int CombinedReward::version() const {
  std::lock_guard<std::mutex> l(mu_);
  return structure_version_;
}
int CombinedReward::language_version() const {
  std::lock_guard<std::mutex> l(mu_);
  return version_;
}

std::vector<std::string> CombinedReward::component_names() const {
  std::lock_guard<std::mutex> l(mu_);
  return last_names_;
}

env::RewardTerms CombinedReward::evaluate(const env::StepBatch& b) {
  std::shared_ptr<env::BatchReward> lang, task, vision_reward, posture;
  RewardWeights w;
  std::vector<float> vision, assist;
  {
    std::lock_guard<std::mutex> l(mu_);
    lang = language_;
    task = task_;
    vision_reward = vision_reward_;
    posture = posture_;
    w = weights_;
    vision = vision_;
    assist = assist_;
  }
  const size_t n = static_cast<size_t>(b.n);
  auto fit = [n](std::vector<float> v) {
    v.resize(n, 0.0f);
    return v;
  };
  env::RewardTerms out;
  out.total.assign(n, 0.0f);
  env::RewardTerms lt;
  if (lang) lt = lang->evaluate(b);
  std::vector<float> rl = fit(lt.total), rv = fit(vision), rt(n, 0.0f), ra = fit(assist);
  if (task) rt = fit(task->evaluate(b).total);
  if (vision_reward) rv = fit(vision_reward->evaluate(b).total);
  // The posture layer: its total is R_P, its last component ("up") the gate.
  env::RewardTerms pt;
  std::vector<float> rp(n, 0.0f), up(n, 1.0f);
  if (posture) {
    pt = posture->evaluate(b);
    rp = fit(pt.total);
    if (!pt.values.empty() && !pt.names.empty() && pt.names.back() == "up") up = fit(pt.values.back());
  }
  for (size_t i = 0; i < n; ++i)
    out.total[i] = static_cast<float>(up[i] * (w.language * rl[i] + w.vision * rv[i]) + w.posture * rp[i] +
                                      w.task * rt[i] - w.assist * ra[i]);
  out.names = {"language", "vision", "task", "assist"};
  out.values = {rl, rv, rt, ra};
  if (posture) {
    out.names.push_back("posture");
    out.values.push_back(rp);
  }
  for (size_t c = 0; c < lt.names.size(); ++c) {
    out.names.push_back("language/" + lt.names[c]);
    out.values.push_back(fit(lt.values[c]));
  }
  for (size_t c = 0; c < pt.names.size(); ++c) {
    out.names.push_back("posture/" + pt.names[c]);
    out.values.push_back(fit(pt.values[c]));
  }
  std::lock_guard<std::mutex> l(mu_);
  last_names_ = out.names;
  if (vision_reward || !vision.empty()) {
    for (float v : rv) vision_sum_ += v;
    vision_count_ += static_cast<int64_t>(n);
  }
  return out;
}

}  // namespace grove::reward
