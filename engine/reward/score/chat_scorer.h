// ChatScorer (`chat`): an OpenAI-compatible vision chat model (POST
// {endpoint}/chat/completions) rates rendered frames against the instruction on
// the rubric of seed 000 A.1 -- task completion, motion naturalness, physics,
// each 0-10 -- answering in JSON. Usable per step (score(): the chosen criterion
// / 10, in [0, 1]) as the regeneration trigger, and as an automatic judge (rate()).
//
// Robustness: the JSON may sit inside prose or ``` fences; numbers may be strings
// ("7/10"); missing fields stay NaN; values are clamped to [0, 10] (flagged);
// refusals and unparsable answers give a rating with valid = false and score 0.
// Requests are spaced by min_interval_s (and back off on HTTP 429), time out after
// timeout_s, and answers are cached on disk keyed by SHA-256 of model, prompt and
// image bytes. The API key is read from the environment variable named in the
// options at request time; it is never written to disk, the cache or a message.
#pragma once

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "engine/reward/score/scorer.h"

namespace grove::reward::score {

struct ChatRating {
  double task = NAN;         // task completion 0-10
  double naturalness = NAN;  // motion naturalness 0-10
  double physics = NAN;      // physics 0-10
  bool valid = false;        // at least one criterion parsed
  bool refused = false;      // the model declined
  bool unavailable = false;  // no answer at all: transport error, timeout or HTTP error status
  bool clamped = false;      // a value was out of [0, 10]
  bool cached = false;
  std::string reason;        // the model's explanation, when given
  std::string error;         // transport or parse error (never contains the key)
  double criterion(const std::string& name) const;  // task | naturalness | physics | mean
};

struct ChatScorerOptions {
  std::string endpoint = "http://127.0.0.1:11434/v1";
  std::string model = "llava";
  std::string api_key_env = "OPENAI_API_KEY";
  double timeout_s = 60.0;
  double min_interval_s = 0.0;
  int max_image_side = 512;
  std::string cache_dir;      // empty: no disk cache
  std::string criterion = "task";
  std::string style = "studio";
  std::string camera = "ring:5";
  int views = 1;
  int image_size = 224;
  int max_retries = 1;        // extra attempts after HTTP 429/5xx or a timeout
};

// Parses the assistant's text (not the HTTP envelope).
ChatRating parse_chat_rating(const std::string& content);
// The system + user prompt text for an instruction (rubric of A.1).
std::string chat_rating_prompt(const std::string& instruction);
std::string base64_encode(const std::vector<unsigned char>& bytes);

class ChatScorer : public Scorer {
 public:
  ChatScorer(FrameSource* frames, ChatScorerOptions options);
  std::string name() const override { return "chat"; }
  // Throws ScorerUnavailable when the endpoint gives no answer (unreachable, timeout, HTTP
  // error) and std::runtime_error when an answer holds no rating for the criterion: never a 0.
  std::vector<float> score(const ScoreBatch& batch) override;
  // One rating for a set of frames (e.g. a clip's key frames).
  ChatRating rate(const std::vector<Image>& frames, const std::string& instruction);

  int requests() const { return requests_; }
  int cache_hits() const { return cache_hits_; }
  int failures() const { return failures_; }
  const std::string& last_error() const { return last_error_; }

 private:
  FrameSource* frames_;
  ChatScorerOptions options_;
  std::chrono::steady_clock::time_point last_request_{};
  bool any_request_ = false;
  int requests_ = 0, cache_hits_ = 0, failures_ = 0;
  std::string last_error_;
};

}  // namespace grove::reward::score
