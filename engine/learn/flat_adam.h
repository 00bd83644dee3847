// INTERNAL to engine/learn (includes LibTorch).
//
// FlatAdam: torch::optim::Adam over parameters that live in one contiguous buffer, with
// their gradients and Adam's two moments in contiguous buffers too. The Adam step does
// torch's arithmetic element for element (bitwise the per-tensor optimizer's, given the
// same gradients), but in one pass over ~300k floats instead of ~10 ops per parameter
// tensor (each op a dispatch and a pass over memory), and distributed training all-reduces
// the gradient buffer in place: no torch::cat before the collective, no copy back after.
//
// The torch::optim::Adam object stays the state's home for checkpoints (its archive
// format is unchanged, old checkpoints load); its per-parameter moments are views into
// the flat buffers. After loading modules or the optimizer (both re-point tensors at
// the loaded storage) call rebind().
#pragma once

#include <torch/torch.h>

#include <memory>
#include <vector>

namespace grove::learn::nets {

class FlatAdam {
 public:
  // `params` in the order the optimizer and its checkpoints list them. The gradient
  // buffer has `grad_extra` floats after the gradients, for values that travel with
  // them (distributed PPO's loss terms).
  FlatAdam(std::vector<torch::Tensor> params, const torch::optim::AdamOptions& options, int64_t grad_extra = 0);

  torch::optim::Adam& optimizer() { return *opt_; }
  const torch::optim::Adam& optimizer() const { return *opt_; }

  // Copies parameter values and Adam state (missing state = a fresh moment) back into
  // the flat buffers and points the tensors at them again.
  void rebind();

  void zero_grad() { grads_.zero_(); }
  int64_t numel() const { return numel_; }
  // [numel + grad_extra]: every gradient in parameter order, then the extra slots.
  torch::Tensor& grad_buffer() { return grads_; }
  // Elements [begin, end) of the parameters (and their gradients) that belong to params[i..j).
  int64_t offset(size_t param_index) const { return offsets_[param_index]; }

  // Gradient clipping as torch::nn::utils::clip_grad_norm_ when max_grad_norm > 0 (the
  // gradients scaled by min(1, max / (L2 norm + 1e-6)); the norm summed in double over the
  // buffer, so it can differ from torch's float norm of norms in the last bits), then one
  // torch::optim::Adam step (no weight decay, no amsgrad), fused into one pass. The gradient
  // buffer is left unscaled.
  void step(double max_grad_norm);

 private:
  float clip_coefficient(double max_norm) const;

  std::vector<torch::Tensor> params_;
  std::vector<int64_t> offsets_;  // params_.size() + 1 entries
  int64_t numel_ = 0;
  torch::Tensor values_, grads_, exp_avg_, exp_avg_sq_, denom_;
  std::vector<torch::Tensor> grad_views_;
  std::unique_ptr<torch::optim::Adam> opt_;
};

}  // namespace grove::learn::nets
