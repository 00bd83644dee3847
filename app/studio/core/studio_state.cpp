#include "app/studio/core/studio_state.h"

#include <algorithm>
#include <limits>

namespace grove::studio {

void Ring::push(float v) {
  if (data_.empty()) return;
  data_[head_] = v;
  head_ = (head_ + 1) % data_.size();
  size_ = std::min(size_ + 1, data_.size());
}

float Ring::last() const {
  if (size_ == 0) return 0.0f;
  return data_[(head_ + data_.size() - 1) % data_.size()];
}

std::vector<float> Ring::values() const {
  std::vector<float> out;
  out.reserve(size_);
  size_t start = size_ < data_.size() ? 0 : head_;
  for (size_t i = 0; i < size_; ++i) out.push_back(data_[(start + i) % data_.size()]);
  return out;
}

float Ring::min() const {
  float m = std::numeric_limits<float>::infinity();
  for (size_t i = 0; i < size_; ++i) m = std::min(m, data_[i]);
  return size_ ? m : 0.0f;
}

float Ring::max() const {
  float m = -std::numeric_limits<float>::infinity();
  for (size_t i = 0; i < size_; ++i) m = std::max(m, data_[i]);
  return size_ ? m : 0.0f;
}

void copy_state(const StudioState& from, StudioState& to) {
  std::vector<LogLine> keep;
  bool same_log = to.log_version == from.log_version;
  if (same_log) keep.swap(to.log);
  // Copy everything but the log (and the compare frames, when unchanged), then put them back.
  std::vector<StyleFrame> frames;
  bool same_frames = to.scoring.compare_version == from.scoring.compare_version;
  if (same_frames) frames.swap(to.scoring.compare);
  to.project = from.project;
  to.instruction = from.instruction;
  to.reward = from.reward;
  to.preview = from.preview;
  to.inspect = from.inspect;
  to.training = from.training;
  if (same_frames) {
    to.scoring.scorer = from.scoring.scorer;
    to.scoring.unavailable = from.scoring.unavailable;
    to.scoring.score = from.scoring.score;
    to.scoring.compare.swap(frames);
  } else {
    to.scoring = from.scoring;
  }
  to.exports = from.exports;
  to.viewport = from.viewport;
  to.log_version = from.log_version;
  to.done_seq = from.done_seq;
  to.failed_seq = from.failed_seq;
  to.failed_reason = from.failed_reason;
  to.busy = from.busy;
  if (same_log) to.log.swap(keep);
  else to.log = from.log;
}

}  // namespace grove::studio
