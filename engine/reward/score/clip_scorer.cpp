#include "engine/reward/score/clip_scorer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/reward/score/clip_preprocess.h"
#include "engine/model/body_state.h"

namespace grove::reward::score {

ClipText::ClipText(std::shared_ptr<ClipModel> model, std::shared_ptr<const ClipTokenizer> tokenizer)
    : model_(std::move(model)), tokenizer_(std::move(tokenizer)) {
  if (!model_ || !tokenizer_) throw std::invalid_argument("ClipText needs a model and a tokenizer");
}

const std::vector<float>& ClipText::embedding(const std::string& text) {
  auto it = cache_.find(text);
  if (it != cache_.end()) return it->second;
  std::vector<float> f = model_->encode_text(tokenizer_->tokenize(text), 1);
  normalize_rows(f, static_cast<int>(f.size()));
  return cache_.emplace(text, std::move(f)).first->second;
}

std::vector<float> clip_similarity(const std::vector<float>& x, int n, int d, const std::vector<float>& g,
                                   const std::vector<float>* b, double lambda) {
  if (static_cast<int>(g.size()) != d) throw std::runtime_error("text and image feature sizes differ");
  std::vector<float> out(n, 0.0f);
  std::vector<double> dir;
  if (lambda > 0 && b) {
    dir.resize(d);
    double s = 0;
    for (int k = 0; k < d; ++k) {
      dir[k] = static_cast<double>(g[k]) - (*b)[k];
      s += dir[k] * dir[k];
    }
    s = std::sqrt(s);
    if (s > 0)
      for (double& v : dir) v /= s;
  }
  for (int i = 0; i < n; ++i) {
    const float* xi = x.data() + static_cast<size_t>(i) * d;
    if (dir.empty()) {
      double c = 0;
      for (int k = 0; k < d; ++k) c += static_cast<double>(xi[k]) * g[k];
      out[i] = static_cast<float>(c);
      continue;
    }
    // P (x - g) = lambda (d.(x-g)) d + (1 - lambda)(x - g)
    double proj = 0;
    for (int k = 0; k < d; ++k) proj += dir[k] * (xi[k] - g[k]);
    double norm2 = 0;
    for (int k = 0; k < d; ++k) {
      double r = lambda * proj * dir[k] + (1.0 - lambda) * (xi[k] - g[k]);
      norm2 += r * r;
    }
    out[i] = static_cast<float>(1.0 - 0.5 * norm2);
  }
  return out;
}

ClipScorer::ClipScorer(std::shared_ptr<ClipText> text, FrameSource* frames, ClipScorerOptions options)
    : text_(std::move(text)), frames_(frames), options_(std::move(options)) {
  if (!text_) throw std::invalid_argument("ClipScorer needs a CLIP model");
  if (options_.views < 1) options_.views = 1;
  if (options_.batch_size < 1) options_.batch_size = 1;
}

std::vector<float> ClipScorer::image_features(const std::vector<Image>& images) {
  ClipModel& m = text_->model();
  const int s = m.input_resolution();
  std::vector<float> feats;
  std::vector<float> pixels;
  for (size_t start = 0; start < images.size(); start += options_.batch_size) {
    size_t end = std::min(images.size(), start + options_.batch_size);
    pixels.clear();
    for (size_t i = start; i < end; ++i) clip_preprocess(images[i], s, pixels);
    std::vector<float> f = m.encode_images(pixels, static_cast<int>(end - start));
    feats.insert(feats.end(), f.begin(), f.end());
  }
  if (!images.empty()) normalize_rows(feats, static_cast<int>(feats.size() / images.size()));
  return feats;
}

std::vector<float> ClipScorer::pose_features(const ScoreBatch& batch) {
  if (!frames_) throw std::runtime_error("the clip scorer needs a frame source (renderer) and none was given");
  if (!batch.spec) throw std::runtime_error("ScoreBatch without a model");
  const size_t row = static_cast<size_t>(batch.bodies) * model::kBodyStateWidth;
  if (batch.body_states.size() != row * batch.n) throw std::runtime_error("ScoreBatch body_states size mismatch");
  // Render and encode in chunks of batch_size poses: the frame source draws each chunk's
  // views as one batch, and memory stays bounded for thousands of envs.
  std::vector<float> f;
  size_t image_count = 0;
  const int chunk = options_.batch_size;
  for (int start = 0; start < batch.n; start += chunk) {
    const int end = std::min(batch.n, start + chunk);
    std::vector<std::vector<float>> states;
    states.reserve(end - start);
    for (int i = start; i < end; ++i)
      states.emplace_back(batch.body_states.begin() + i * row, batch.body_states.begin() + (i + 1) * row);
    std::vector<FrameJob> jobs;
    for (const auto& st : states)
      for (int v = 0; v < options_.views; ++v) {
        FrameJob j;
        j.body_states = &st;
        j.request.style = options_.style;
        j.request.camera = options_.camera;
        j.request.view = v;
        j.request.width = j.request.height = options_.image_size;
        jobs.push_back(j);
      }
    const std::vector<Image> images = frames_->render_batch(*batch.spec, jobs);
    const std::vector<float> part = image_features(images);
    f.insert(f.end(), part.begin(), part.end());
    image_count += images.size();
  }
  if (options_.views == 1 || image_count == 0) return f;
  const int d = static_cast<int>(f.size() / image_count);
  std::vector<float> mean(static_cast<size_t>(batch.n) * d, 0.0f);
  for (int i = 0; i < batch.n; ++i)
    for (int v = 0; v < options_.views; ++v)
      for (int k = 0; k < d; ++k) mean[i * d + k] += f[(static_cast<size_t>(i) * options_.views + v) * d + k];
  normalize_rows(mean, d);
  return mean;
}

std::vector<float> ClipScorer::score(const ScoreBatch& batch) {
  if (batch.n == 0) return {};
  std::vector<float> x = pose_features(batch);
  const int d = static_cast<int>(x.size() / batch.n);
  const std::vector<float>& g = text_->embedding(batch.instruction);
  const std::vector<float>* b = nullptr;
  if (options_.baseline_lambda > 0) b = &text_->embedding(options_.baseline_prompt);
  return clip_similarity(x, batch.n, d, g, b, options_.baseline_lambda);
}

std::vector<float> ClipScorer::score_images(const std::vector<Image>& images, const std::string& text) {
  if (images.empty()) return {};
  std::vector<float> x = image_features(images);
  const int d = static_cast<int>(x.size() / images.size());
  const std::vector<float>& g = text_->embedding(text);
  const std::vector<float>* b = nullptr;
  if (options_.baseline_lambda > 0) b = &text_->embedding(options_.baseline_prompt);
  return clip_similarity(x, static_cast<int>(images.size()), d, g, b, options_.baseline_lambda);
}

}  // namespace grove::reward::score
