// The combined reward: r = up * (w_L * R_L + w_V * R_V) + w_P * R_P + w_task * R_task
//                          - w_assist * assist.
//
// R_L is the language reward (a RewardProgram), R_V the latest vision scores per env
// (a scorer runs at its own rate and hands them in), R_task an optional task term
// (e.g. an expert reward), assist the magnitude of the upright assist per env (a
// penalty so results stay honest). R_P is the posture layer (reward/posture_reward.h:
// balance and head height for every skill that keeps its feet) and `up` its gate (1 while
// the character is up, ~0 once it has fallen), so a skill done while falling earns
// nothing; without a posture layer up = 1. Every term and every R_L / R_P component is
// returned as a component: "language", "vision", "task", "assist", "posture",
// "language/<name>", "posture/<name>".
//
// Thread safety: set_weights(), set_vision_scores(), set_assist() and swap_language()
// may be called from any thread while evaluate() runs on the training thread; a swap
// takes effect at the next evaluate() (the trainer calls it between iterations).
#pragma once

#include <memory>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "engine/env/step_batch.h"

namespace grove::reward {

struct RewardWeights {
  double language = 1.0;  // w_L
  double vision = 1.0;    // w_V
  double task = 0.0;
  double assist = 0.0;
  double posture = 1.0;   // w_P
};

class CombinedReward : public env::BatchReward {
 public:
  CombinedReward(std::shared_ptr<env::BatchReward> language, RewardWeights weights = {},
                 std::shared_ptr<env::BatchReward> task = nullptr);
  env::RewardTerms evaluate(const env::StepBatch& batch) override;
  std::vector<std::string> component_names() const override;

  void set_weights(const RewardWeights& w);
  RewardWeights weights() const;
  void set_vision_scores(std::vector<float> per_env);  // size n, or empty for 0
  // A scorer as R_V, evaluated on every batch (wins over set_vision_scores); null = none.
  void set_vision(std::shared_ptr<env::BatchReward> vision);
  // Mean R_V over every env and call since the previous take (the "average R_V across
  // all parallel environments" of the regeneration rule); NaN when none was computed.
  double take_vision_mean();
  void set_assist(std::vector<float> per_env);
  // The expert term (R_task) and the posture layer (R_P and its gate); null = none.
  void set_task(std::shared_ptr<env::BatchReward> task);
  void set_posture(std::shared_ptr<env::BatchReward> posture);
  bool has_posture() const;
  void swap_language(std::shared_ptr<env::BatchReward> language);
  int language_version() const;  // increments on every swap
  int version() const override;  // increments on every swap and every set_task / set_posture

 private:
  mutable std::mutex mu_;
  std::shared_ptr<env::BatchReward> language_, task_, vision_reward_, posture_;
  double vision_sum_ = 0.0;
  int64_t vision_count_ = 0;
  RewardWeights weights_;
  std::vector<float> vision_, assist_;
  std::vector<std::string> last_names_;
  int version_ = 0;
  int structure_version_ = 0;
};

}  // namespace grove::reward
