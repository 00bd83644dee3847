// Torch-free pieces of PPO that are worth testing by hand: generalised advantage
// estimation and the KL-adaptive learning rate.
#pragma once

#include <cstdint>
#include <vector>

namespace grove::learn {

// GAE over a rollout of T steps of N envs, arrays row-major [T, N]:
//   rewards[t,i]      r_t
//   values[t,i]       V(s_t)
//   next_values[t,i]  V(s_{t+1}); for a step that ended the episode this must be
//                     V(final_obs) (bootstrapping a truncation); ignored when terminated
//   terminated[t,i]   true end of the task: no bootstrap
//   ended[t,i]        terminated OR truncated: the recursion does not cross it
// delta_t = r_t + gamma (1 - terminated_t) next_value_t - V(s_t)
// A_t     = delta_t + gamma lambda (1 - ended_t) A_{t+1},  A_T = 0
// returns = A + V.
void compute_gae(int T, int N, const std::vector<float>& rewards, const std::vector<float>& values,
                 const std::vector<float>& next_values, const std::vector<uint8_t>& terminated,
                 const std::vector<uint8_t>& ended, double gamma, double lambda,
                 std::vector<float>* advantages, std::vector<float>* returns);

// rl_games' adaptive schedule: lr / 1.5 when kl > 2 threshold, lr * 1.5 when
// kl < threshold / 2, else unchanged; always within [lr_min, lr_max].
double adapt_learning_rate(double lr, double kl, double threshold, double lr_min, double lr_max);

}  // namespace grove::learn
