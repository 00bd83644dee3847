// ClipScorer (`clip`): frames of the current states rendered through a FrameSource,
// encoded by CLIP's image encoder in batches, compared with the instruction's
// text embedding.
//
// Score per env (x: unit image feature, averaged over `views` ring views and
// re-normalised; g: unit text feature of the instruction):
//   lambda = 0:  cos(x, g)
//   lambda > 0:  VLM-RM (Rocamonde et al. 2023): b = unit baseline-prompt feature,
//                d = unit(g - b), P = lambda d d^T + (1 - lambda) I,
//                score = 1 - 0.5 * |P (x - g)|^2   (equals cos(x, g) at lambda 0)
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/reward/score/clip_model.h"
#include "engine/reward/score/clip_tokenizer.h"
#include "engine/reward/score/scorer.h"

namespace grove::reward::score {

struct ClipScorerOptions {
  std::string style = "studio";
  std::string camera = "ring:5";
  int views = 1;
  int image_size = 224;
  int batch_size = 32;
  std::string baseline_prompt = "a humanoid robot";
  double baseline_lambda = 0.0;
};

// Text side shared by the clip and pose2clip scorers: unit text features, cached.
class ClipText {
 public:
  ClipText(std::shared_ptr<ClipModel> model, std::shared_ptr<const ClipTokenizer> tokenizer);
  const std::vector<float>& embedding(const std::string& text);  // unit length, cached
  ClipModel& model() { return *model_; }
  std::shared_ptr<ClipModel> model_ptr() const { return model_; }

 private:
  std::shared_ptr<ClipModel> model_;
  std::shared_ptr<const ClipTokenizer> tokenizer_;
  std::map<std::string, std::vector<float>> cache_;
};

// Scores unit image features against an instruction (the formula above).
std::vector<float> clip_similarity(const std::vector<float>& unit_features, int n, int d,
                                   const std::vector<float>& goal, const std::vector<float>* baseline,
                                   double lambda);

class ClipScorer : public Scorer {
 public:
  ClipScorer(std::shared_ptr<ClipText> text, FrameSource* frames, ClipScorerOptions options);
  std::string name() const override { return "clip"; }
  std::vector<float> score(const ScoreBatch& batch) override;

  // Unit image features [n, D] of already rendered images (preprocess + encode in batches).
  std::vector<float> image_features(const std::vector<Image>& images);
  // Renders env i's views and returns its unit feature (mean over views).
  std::vector<float> pose_features(const ScoreBatch& batch);  // [n, D]
  std::vector<float> score_images(const std::vector<Image>& images, const std::string& text);
  ClipText& text() { return *text_; }
  const ClipScorerOptions& options() const { return options_; }

 private:
  std::shared_ptr<ClipText> text_;
  FrameSource* frames_;
  ClipScorerOptions options_;
};

}  // namespace grove::reward::score
