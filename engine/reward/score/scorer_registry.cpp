// The scorer registry: names -> factories, models resolved through the store.
#include <stdexcept>

#include "engine/reward/score/chat_scorer.h"
#include "engine/reward/score/clip_scorer.h"
#include "engine/reward/score/model_store.h"
#include "engine/reward/score/pose2clip_scorer.h"
#include "engine/reward/score/scorer.h"

namespace grove::reward::score {

const std::vector<std::string>& scorer_names() {
  static const std::vector<std::string> names = {"clip", "pose2clip", "chat"};
  return names;
}

std::string scorer_description(const std::string& name) {
  if (name == "clip") return "CLIP image/text similarity of rendered frames (needs a renderer and CLIP weights)";
  if (name == "pose2clip") return "Pose2CLIP: joint angles -> CLIP image features, no rendering (needs a trained model)";
  if (name == "chat") return "a vision chat model (OpenAI-compatible endpoint) rating rendered frames 0-10";
  return "";
}

namespace {

std::shared_ptr<ClipText> load_clip_text(const ScorerConfig& c) {
  ModelStore store;
  const std::string model_path = store.resolve(c.clip_model);
  const std::string vocab_path = store.resolve(c.clip_vocab);
  auto model = std::shared_ptr<ClipModel>(ClipModel::load(model_path));
  auto tok = std::make_shared<const ClipTokenizer>(vocab_path);
  return std::make_shared<ClipText>(model, tok);
}

}  // namespace

std::unique_ptr<Scorer> make_scorer(const ScorerConfig& c, const ScorerDeps& deps) {
  if (c.kind == "clip") {
    if (!deps.frames) throw std::runtime_error("scorer 'clip' needs a frame source (renderer); none is available");
    ClipScorerOptions o;
    o.style = c.style;
    o.camera = c.camera;
    o.views = c.views;
    o.image_size = c.image_size;
    o.batch_size = c.batch_size;
    o.baseline_prompt = c.baseline_prompt;
    o.baseline_lambda = c.baseline_lambda;
    return std::make_unique<ClipScorer>(load_clip_text(c), deps.frames, o);
  }
  if (c.kind == "pose2clip") {
    ModelStore store;
    auto p2c = std::shared_ptr<const Pose2ClipModel>(Pose2ClipModel::load(store.resolve(c.pose2clip_model)));
    return std::make_unique<Pose2ClipScorer>(p2c, load_clip_text(c), c.baseline_prompt, c.baseline_lambda);
  }
  if (c.kind == "chat") {
    if (!deps.frames) throw std::runtime_error("scorer 'chat' needs a frame source (renderer); none is available");
    ChatScorerOptions o;
    o.endpoint = c.chat_endpoint;
    o.model = c.chat_model;
    o.api_key_env = c.chat_api_key_env;
    o.timeout_s = c.chat_timeout_s;
    o.min_interval_s = c.chat_min_interval_s;
    o.max_image_side = c.chat_max_image_side;
    o.cache_dir = c.chat_cache_dir.empty() ? default_data_dir() + "/cache/chat" : c.chat_cache_dir;
    o.criterion = c.chat_criterion;
    o.style = c.style;
    o.camera = c.camera;
    o.views = c.views;
    o.image_size = c.image_size;
    return std::make_unique<ChatScorer>(deps.frames, o);
  }
  std::string known;
  for (const std::string& n : scorer_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::runtime_error("unknown scorer '" + c.kind + "' (known: " + known + ")");
}

}  // namespace grove::reward::score
