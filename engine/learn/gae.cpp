#include "engine/learn/gae.h"

#include <algorithm>
#include <stdexcept>

namespace grove::learn {

void compute_gae(int T, int N, const std::vector<float>& rewards, const std::vector<float>& values,
                 const std::vector<float>& next_values, const std::vector<uint8_t>& terminated,
                 const std::vector<uint8_t>& ended, double gamma, double lambda,
                 std::vector<float>* advantages, std::vector<float>* returns) {
  const size_t n = static_cast<size_t>(T) * N;
  if (rewards.size() != n || values.size() != n || next_values.size() != n || terminated.size() != n ||
      ended.size() != n)
    throw std::invalid_argument("compute_gae: arrays must all be [T, N]");
  advantages->assign(n, 0.0f);
  returns->assign(n, 0.0f);
  for (int i = 0; i < N; ++i) {
    double next_adv = 0.0;
    for (int t = T - 1; t >= 0; --t) {
      const size_t k = static_cast<size_t>(t) * N + i;
      const double not_term = terminated[k] ? 0.0 : 1.0;
      const double not_end = ended[k] ? 0.0 : 1.0;
      const double delta = rewards[k] + gamma * not_term * next_values[k] - values[k];
      const double adv = delta + gamma * lambda * not_end * next_adv;
      (*advantages)[k] = static_cast<float>(adv);
      (*returns)[k] = static_cast<float>(adv + values[k]);
      next_adv = adv;
    }
  }
}

double adapt_learning_rate(double lr, double kl, double threshold, double lr_min, double lr_max) {
  if (kl > 2.0 * threshold) lr = lr / 1.5;
  else if (kl < 0.5 * threshold) lr = lr * 1.5;
  return std::clamp(lr, lr_min, lr_max);
}

}  // namespace grove::learn
