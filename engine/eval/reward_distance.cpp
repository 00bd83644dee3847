#include "engine/eval/reward_distance.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace grove::eval {

RewardDistance expert_reward_distance(const std::vector<RewardCurvePoint>& curve, double r_max) {
  if (!(r_max > 0) || !std::isfinite(r_max))
    throw std::invalid_argument("expert_reward_distance: r_max must be a positive finite number");
  if (curve.empty()) throw std::invalid_argument("expert_reward_distance: the curve is empty");
  RewardDistance out;
  int64_t prev = 0;
  for (const auto& p : curve) {
    if (p.env_steps <= prev)
      throw std::invalid_argument("expert_reward_distance: env_steps must be positive and strictly increasing");
    const double e = std::isfinite(p.expert_reward) ? std::clamp(p.expert_reward, 0.0, r_max) : 0.0;
    out.area += (r_max - e) * static_cast<double>(p.env_steps - prev);
    prev = p.env_steps;
  }
  out.total_steps = prev;
  out.points = static_cast<int>(curve.size());
  out.distance = out.area / (r_max * static_cast<double>(prev));
  return out;
}

}  // namespace grove::eval
