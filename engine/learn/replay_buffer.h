// ReplayBuffer: a ring of transitions (s, a, r, s', terminal), shared by SAC
// (continuous actions) and DQN (bin indices stored as floats). Torch-free.
// `terminal` is the true end of the task: truncated steps are stored with
// terminal = false and s' = the final observation, so targets bootstrap.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace grove::learn {

class ReplayBuffer {
 public:
  ReplayBuffer(int capacity, int obs_dim, int act_dim);

  void add(const float* obs, const float* act, float reward, const float* next_obs, bool terminal);
  int size() const { return size_; }
  int capacity() const { return capacity_; }
  int obs_dim() const { return obs_dim_; }
  int act_dim() const { return act_dim_; }

  // `batch` indices uniformly with replacement; arrays row-major.
  struct Batch {
    int n = 0;
    std::vector<float> obs, act, reward, next_obs, terminal;
  };
  void sample(int batch, std::mt19937_64& rng, Batch* out) const;

  // Exact binary image (capacity, cursor, contents) for resume checkpoints.
  std::string save() const;
  // Throws std::runtime_error if the blob does not match this buffer's shape.
  void load(const std::string& bytes);

 private:
  int capacity_, obs_dim_, act_dim_;
  int size_ = 0, cursor_ = 0;
  std::vector<float> obs_, act_, reward_, next_obs_, terminal_;
};

}  // namespace grove::learn
