#include "engine/reward/score/pose2clip_scorer.h"

#include <stdexcept>

#include "engine/reward/score/pose_angles.h"
#include "engine/model/body_state.h"

namespace grove::reward::score {

Pose2ClipScorer::Pose2ClipScorer(std::shared_ptr<const Pose2ClipModel> model, std::shared_ptr<ClipText> text,
                                 std::string baseline_prompt, double baseline_lambda)
    : model_(std::move(model)), text_(std::move(text)), baseline_prompt_(std::move(baseline_prompt)),
      baseline_lambda_(baseline_lambda) {
  if (!model_ || !text_) throw std::invalid_argument("Pose2ClipScorer needs a Pose2CLIP model and a CLIP text encoder");
  if (model_->feature_dim() != text_->model().feature_dim())
    throw std::runtime_error("Pose2CLIP predicts " + std::to_string(model_->feature_dim()) +
                             "-d features but the CLIP model's are " + std::to_string(text_->model().feature_dim()) +
                             "-d: train Pose2CLIP with the same CLIP model");
}

std::vector<float> Pose2ClipScorer::pose_features(const ScoreBatch& batch) const {
  if (!batch.spec) throw std::runtime_error("ScoreBatch without a model");
  const size_t row = static_cast<size_t>(batch.bodies) * model::kBodyStateWidth;
  if (batch.body_states.size() != row * batch.n) throw std::runtime_error("ScoreBatch body_states size mismatch");
  const int in_dim = pose2clip_input_dim(model_->variant(), *batch.spec);
  if (in_dim != model_->input_dim())
    throw std::runtime_error("Pose2CLIP model expects " + std::to_string(model_->input_dim()) + " inputs, model '" +
                             batch.spec->name + "' gives " + std::to_string(in_dim));
  std::vector<float> inputs;
  inputs.reserve(static_cast<size_t>(batch.n) * in_dim);
  for (int i = 0; i < batch.n; ++i) {
    std::vector<float> in = pose2clip_input(model_->variant(), *batch.spec, batch.body_states.data() + i * row);
    inputs.insert(inputs.end(), in.begin(), in.end());
  }
  return model_->predict(inputs, batch.n);
}

std::vector<float> Pose2ClipScorer::score(const ScoreBatch& batch) {
  if (batch.n == 0) return {};
  std::vector<float> x = pose_features(batch);
  const std::vector<float>& g = text_->embedding(batch.instruction);
  const std::vector<float>* b = baseline_lambda_ > 0 ? &text_->embedding(baseline_prompt_) : nullptr;
  return clip_similarity(x, batch.n, model_->feature_dim(), g, b, baseline_lambda_);
}

}  // namespace grove::reward::score
