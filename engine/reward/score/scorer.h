// Scorer: a semantic score of how well the current pose(s) match an instruction.
//
// Torch-free seam between environments/pipelines and the vision-language models.
// Implementations (registered by name in make_scorer):
//   clip       CLIP image + text encoders over frames rendered through a FrameSource
//   pose2clip  an MLP from joint Euler angles to CLIP image features (no rendering)
//   chat       an OpenAI-compatible vision chat model rating rendered frames
// Every scorer returns one finite float per env; higher means a better match.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/model/body_state.h"
#include "engine/reward/frame_source.h"

namespace grove::model { struct ModelSpec; }

namespace grove::reward::score {

// The states to score, batched over n envs (layout: engine/model/body_state.h).
struct ScoreBatch {
  const model::ModelSpec* spec = nullptr;  // the character; must outlive the call
  std::string instruction;                 // the task prompt, e.g. "a person raising both arms"
  int n = 0;
  int bodies = 0;
  int dofs = 0;
  std::vector<float> body_states;  // [n, bodies, kBodyStateWidth]: pos xyz, quat xyzw, linvel, angvel
  std::vector<float> dof_pos;      // [n, dofs] (optional: may be empty)
};

// A scorer's external resource (the chat endpoint) gave no usable answer: no connection, a
// timeout or an HTTP error. The CLI exits 4 (resource unavailable). A scorer never turns such a
// failure into a score of 0; an answer that is there but holds no rating is a std::runtime_error.
struct ScorerUnavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Scorer {
 public:
  virtual ~Scorer() = default;
  virtual std::string name() const = 0;
  // One score per env (size batch.n). Throws std::runtime_error on unusable input or an answer
  // without a score, ScorerUnavailable when a remote scorer cannot be reached.
  virtual std::vector<float> score(const ScoreBatch& batch) = 0;
};

// Every scorer option with its default, in one place. Round-trips through the
// project file via visit() (engine/project/config_fields.h conventions).
struct ScorerConfig {
  std::string kind = "clip";                   // clip | pose2clip | chat
  // Models are names in the model store (model_store.h) or explicit paths.
  std::string clip_model = "clip-vit-b32";     // TorchScript archive with encode_image/encode_text
  std::string clip_vocab = "clip-bpe-vocab";   // bpe_simple_vocab_16e6.txt.gz
  std::string pose2clip_model = "pose2clip";   // file written by Pose2ClipTrainer
  // Rendering for clip/chat.
  std::string style = "studio";                // studio | sim
  std::string camera = "ring:5";               // FrameRequest::camera
  int views = 1;                               // ring views averaged per env (1..N)
  int image_size = 224;                        // rendered frame side (clip preprocess crops to 224)
  int batch_size = 32;                         // frames per encode_image call
  // VLM-RM baseline regularisation (Rocamonde et al.): 0 disables.
  std::string baseline_prompt = "a humanoid robot";
  double baseline_lambda = 0.0;
  // chat scorer
  std::string chat_endpoint = "http://127.0.0.1:11434/v1";  // OpenAI-compatible base URL
  std::string chat_model = "llava";
  std::string chat_api_key_env = "OPENAI_API_KEY";  // name of the env var; the key is never stored
  double chat_timeout_s = 60.0;
  double chat_min_interval_s = 0.0;            // rate limit: min seconds between requests
  int chat_max_image_side = 512;               // frames larger than this are downscaled
  std::string chat_cache_dir;                  // empty: <data dir>/cache/chat
  std::string chat_criterion = "task";         // task | naturalness | physics | mean (score())

  template <class V>
  void visit(V& v) {
    v.field("kind", kind, "scorer: clip | pose2clip | chat");
    v.field("clip_model", clip_model, "CLIP TorchScript model (store name or path)");
    v.field("clip_vocab", clip_vocab, "CLIP BPE vocabulary (store name or path)");
    v.field("pose2clip_model", pose2clip_model, "Pose2CLIP model (store name or path)");
    v.field("style", style, "render style for clip/chat: studio | sim");
    v.field("camera", camera, "camera for clip/chat frames");
    v.field("views", views, "ring views averaged per env");
    v.field("image_size", image_size, "rendered frame size in pixels");
    v.field("batch_size", batch_size, "frames per CLIP image batch");
    v.field("baseline_prompt", baseline_prompt, "VLM-RM baseline prompt");
    v.field("baseline_lambda", baseline_lambda, "VLM-RM regularisation strength (0 = off)");
    v.field("chat_endpoint", chat_endpoint, "OpenAI-compatible endpoint for the chat scorer");
    v.field("chat_model", chat_model, "vision chat model name");
    v.field("chat_api_key_env", chat_api_key_env, "environment variable holding the API key");
    v.field("chat_timeout_s", chat_timeout_s, "request timeout in seconds");
    v.field("chat_min_interval_s", chat_min_interval_s, "minimum seconds between chat requests");
    v.field("chat_max_image_side", chat_max_image_side, "downscale frames above this side");
    v.field("chat_cache_dir", chat_cache_dir, "cache folder for chat ratings");
    v.field("chat_criterion", chat_criterion, "rating used as score: task | naturalness | physics | mean");
  }
};

// What scorers may need from outside: a frame source (clip, chat). Not owned.
struct ScorerDeps {
  FrameSource* frames = nullptr;
};

// The registered scorer names, in a fixed order: {"clip", "pose2clip", "chat"}.
const std::vector<std::string>& scorer_names();
// One-line description per registered name (for --help and the studio).
std::string scorer_description(const std::string& name);
// Builds config.kind. Throws std::runtime_error naming the missing piece (model
// not installed: the message names `grove models install ...`; no frame source).
std::unique_ptr<Scorer> make_scorer(const ScorerConfig& config, const ScorerDeps& deps);

}  // namespace grove::reward::score
