// The PPO minibatch loss (clipped surrogate, optionally clipped value loss, entropy bonus)
// and its gradient with respect to the network outputs, in one pass over the rows:
//
//   loss = -mean(min(r A, clip(r, 1 - c, 1 + c) A)) + value_coef * L_V - entropy_coef * H
//   r = exp(log N(a | mu, exp(log_std)) - old_logp),  A = (normalised) advantages
//   L_V = mean(max((v - R)^2, (old_v + clip(v - old_v, -c, c) - R)^2))  (or mean((v - R)^2))
//
// The gradients follow autograd's rules for min/max/clamp (ties split evenly, no gradient
// through a clamp outside its range), so backpropagating d_mu and d_v through the policy
// and value networks gives the gradients loss.backward() would, up to rounding. Written out
// because as ATen ops the ~40 tiny tensors of this loss (and their backward) cost more per
// minibatch than the networks' own matrix products. Torch-free.
#pragma once

#include <cstdint>
#include <vector>

namespace grove::learn {

struct PpoLossSettings {
  double clip = 0.2;
  bool clip_value = true;
  double value_coef = 0.5;
  double entropy_coef = 0.0;
  bool normalize_advantages = true;
};

// Row-major [rows, act_dim] or [rows] arrays of one minibatch; log_std [act_dim].
struct PpoLossInputs {
  int64_t rows = 0;
  int act_dim = 0;
  const float* mu = nullptr;
  const float* log_std = nullptr;
  const float* action = nullptr;
  const float* old_logp = nullptr;
  const float* old_mu = nullptr;  // the rollout policy's means (for the KL)
  const float* advantage = nullptr;
  const float* value = nullptr;
  const float* old_value = nullptr;
  const float* ret = nullptr;  // value targets
};

struct PpoLossTerms {
  double policy_loss = 0, value_loss = 0, entropy = 0, clip_fraction = 0;
  // Per action dimension, mean over rows of (old_mu - mu)^2: with the log stds before and
  // after the update it gives the analytic KL of the minibatch (ppo_kl).
  std::vector<double> mean_sq_mu_change;
};

// Writes d loss / d mu [rows, act_dim], d loss / d log_std [act_dim] and d loss / d value [rows].
PpoLossTerms ppo_loss(const PpoLossInputs& in, const PpoLossSettings& s, float* d_mu, float* d_log_std,
                      float* d_value);

// KL(old || new) of the diagonal Gaussians, summed over action dims, mean over the rows
// whose mean squared change of the means is `mean_sq_mu_change`.
double ppo_kl(const float* old_log_std, const float* new_log_std, const std::vector<double>& mean_sq_mu_change);

}  // namespace grove::learn
