#include "engine/learn/replay_buffer.h"

#include <cstring>
#include <stdexcept>

namespace grove::learn {

ReplayBuffer::ReplayBuffer(int capacity, int obs_dim, int act_dim)
    : capacity_(capacity), obs_dim_(obs_dim), act_dim_(act_dim) {
  if (capacity <= 0 || obs_dim <= 0 || act_dim <= 0)
    throw std::invalid_argument("ReplayBuffer: capacity and dims must be positive");
  obs_.resize(static_cast<size_t>(capacity) * obs_dim);
  next_obs_.resize(static_cast<size_t>(capacity) * obs_dim);
  act_.resize(static_cast<size_t>(capacity) * act_dim);
  reward_.resize(capacity);
  terminal_.resize(capacity);
}

void ReplayBuffer::add(const float* obs, const float* act, float reward, const float* next_obs,
                       bool terminal) {
  const size_t k = cursor_;
  std::memcpy(&obs_[k * obs_dim_], obs, sizeof(float) * obs_dim_);
  std::memcpy(&next_obs_[k * obs_dim_], next_obs, sizeof(float) * obs_dim_);
  std::memcpy(&act_[k * act_dim_], act, sizeof(float) * act_dim_);
  reward_[k] = reward;
  terminal_[k] = terminal ? 1.0f : 0.0f;
  cursor_ = (cursor_ + 1) % capacity_;
  if (size_ < capacity_) ++size_;
}

void ReplayBuffer::sample(int batch, std::mt19937_64& rng, Batch* out) const {
  if (size_ == 0) throw std::logic_error("ReplayBuffer::sample on an empty buffer");
  out->n = batch;
  out->obs.resize(static_cast<size_t>(batch) * obs_dim_);
  out->next_obs.resize(static_cast<size_t>(batch) * obs_dim_);
  out->act.resize(static_cast<size_t>(batch) * act_dim_);
  out->reward.resize(batch);
  out->terminal.resize(batch);
  for (int b = 0; b < batch; ++b) {
    // Plain modulo of a 64-bit draw: identical on every platform (the std
    // distributions are implementation defined).
    const size_t k = rng() % static_cast<uint64_t>(size_);
    std::memcpy(&out->obs[b * obs_dim_], &obs_[k * obs_dim_], sizeof(float) * obs_dim_);
    std::memcpy(&out->next_obs[b * obs_dim_], &next_obs_[k * obs_dim_], sizeof(float) * obs_dim_);
    std::memcpy(&out->act[b * act_dim_], &act_[k * act_dim_], sizeof(float) * act_dim_);
    out->reward[b] = reward_[k];
    out->terminal[b] = terminal_[k];
  }
}

namespace {
void put(std::string& s, const void* p, size_t n) { s.append(static_cast<const char*>(p), n); }
void get(const std::string& s, size_t& pos, void* p, size_t n) {
  if (pos + n > s.size()) throw std::runtime_error("replay buffer state is truncated");
  std::memcpy(p, s.data() + pos, n);
  pos += n;
}
}  // namespace

std::string ReplayBuffer::save() const {
  std::string s;
  int32_t hdr[5] = {capacity_, obs_dim_, act_dim_, size_, cursor_};
  put(s, hdr, sizeof hdr);
  // Only the filled part: rows [0, size) (the ring is filled from 0 before it wraps).
  const size_t n = size_;
  put(s, obs_.data(), sizeof(float) * n * obs_dim_);
  put(s, next_obs_.data(), sizeof(float) * n * obs_dim_);
  put(s, act_.data(), sizeof(float) * n * act_dim_);
  put(s, reward_.data(), sizeof(float) * n);
  put(s, terminal_.data(), sizeof(float) * n);
  return s;
}

void ReplayBuffer::load(const std::string& bytes) {
  size_t pos = 0;
  int32_t hdr[5];
  get(bytes, pos, hdr, sizeof hdr);
  if (hdr[0] != capacity_ || hdr[1] != obs_dim_ || hdr[2] != act_dim_ || hdr[3] < 0 || hdr[3] > capacity_ ||
      hdr[4] < 0 || hdr[4] >= capacity_)
    throw std::runtime_error("replay buffer state has another shape (capacity " + std::to_string(hdr[0]) +
                             ", obs " + std::to_string(hdr[1]) + ", act " + std::to_string(hdr[2]) + ")");
  size_ = hdr[3];
  cursor_ = hdr[4];
  const size_t n = size_;
  get(bytes, pos, obs_.data(), sizeof(float) * n * obs_dim_);
  get(bytes, pos, next_obs_.data(), sizeof(float) * n * obs_dim_);
  get(bytes, pos, act_.data(), sizeof(float) * n * act_dim_);
  get(bytes, pos, reward_.data(), sizeof(float) * n);
  get(bytes, pos, terminal_.data(), sizeof(float) * n);
  if (pos != bytes.size()) throw std::runtime_error("replay buffer state has trailing bytes");
}

}  // namespace grove::learn
