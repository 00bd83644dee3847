// Pose2ClipScorer (`pose2clip`): joint angles -> predicted unit CLIP image
// feature (one batched MLP call over all envs) -> cosine with the instruction's
// CLIP text embedding (cached per instruction). No rendering.
#pragma once

#include <memory>

#include "engine/reward/score/clip_scorer.h"
#include "engine/reward/score/pose2clip_model.h"
#include "engine/reward/score/scorer.h"

namespace grove::reward::score {

class Pose2ClipScorer : public Scorer {
 public:
  Pose2ClipScorer(std::shared_ptr<const Pose2ClipModel> model, std::shared_ptr<ClipText> text,
                  std::string baseline_prompt = {}, double baseline_lambda = 0.0);
  std::string name() const override { return "pose2clip"; }
  std::vector<float> score(const ScoreBatch& batch) override;
  // Predicted unit features [n, D] of a batch.
  std::vector<float> pose_features(const ScoreBatch& batch) const;
  ClipText& text() { return *text_; }

 private:
  std::shared_ptr<const Pose2ClipModel> model_;
  std::shared_ptr<ClipText> text_;
  std::string baseline_prompt_;
  double baseline_lambda_;
};

}  // namespace grove::reward::score
