// TorchPolicy: a TorchScript policy file (e.g. Unitree's motion.pt) behind a torch-free header.
//
// load() checks the file against the sizes an adapter needs: it runs one dry forward pass of a
// [1, obs_dim] zero batch and checks the output is [1, act_dim]; a mismatch is a PolicyError
// naming the file, the sizes expected and the input size the file's first layer takes.
// Recurrent policies exported by legged_gym (PolicyExporterLSTM) keep their LSTM hidden and cell
// state in module buffers that forward() updates in place; reset() calls the module's own
// reset_memory() when it has one (zeroing them), so every episode starts from a zero state.
// LibTorch runs on one intra-op thread: deterministic, and polite on a shared 2-core machine.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace grove::robot {

struct PolicyError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class TorchPolicy {
 public:
  static std::unique_ptr<TorchPolicy> load(const std::string& path, int obs_dim, int act_dim);
  ~TorchPolicy();
  void reset();
  // One step; obs.size() == obs_dim. Returns act_dim values.
  std::vector<float> act(const std::vector<float>& obs);
  bool recurrent() const;          // has hidden-state buffers
  std::string describe() const;    // e.g. "TorchScript PolicyExporterLSTM, LSTM state 2 x [1,1,64], reset_memory()"
  const std::string& path() const;

 private:
  TorchPolicy();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace grove::robot
