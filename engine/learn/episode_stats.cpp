#include "engine/learn/episode_stats.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace grove::learn {

void EpisodeStats::reset(int num_envs) {
  running_return_.assign(num_envs, 0.0);
  running_length_.assign(num_envs, 0);
}

void EpisodeStats::begin_iteration() {
  steps_ = 0;
  episodes_ = 0;
  return_sum_ = length_sum_ = reward_sum_ = 0;
  expert_steps_ = 0;
  expert_sum_ = assist_sum_ = 0;
  diverged_ = 0;
  components_.clear();
}

void EpisodeStats::record(const env::VecStep& step) {
  const size_t n = step.reward.size();
  if (running_return_.size() != n) reset(static_cast<int>(n));
  for (size_t i = 0; i < n; ++i) {
    ++steps_;
    reward_sum_ += step.reward[i];
    running_return_[i] += step.reward[i];
    running_length_[i] += 1;
    if (i < step.info.size()) {
      const env::Info& info = step.info[i];
      for (const auto& [name, value] : info.terms) {
        bool found = false;
        for (auto& c : components_)
          if (c.first == name) {
            c.second += value;
            found = true;
            break;
          }
        if (!found) components_.emplace_back(name, value);
      }
      if (info.has_expert) {
        ++expert_steps_;
        expert_sum_ += info.expert_reward;
      }
      assist_sum_ += info.assist_magnitude;
      if (info.diverged) ++diverged_;
    }
    if (step.terminated[i] || step.truncated[i]) {
      ++episodes_;
      return_sum_ += running_return_[i];
      length_sum_ += static_cast<double>(running_length_[i]);
      running_return_[i] = 0;
      running_length_[i] = 0;
    }
  }
}

void EpisodeStats::fill(IterationStats& out) const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double steps = steps_ > 0 ? static_cast<double>(steps_) : 1.0;
  out.steps_this_iteration = steps_;
  out.episodes_finished = episodes_;
  out.mean_episode_return = episodes_ ? return_sum_ / episodes_ : nan;
  out.mean_episode_length = episodes_ ? length_sum_ / episodes_ : nan;
  out.mean_step_reward = reward_sum_ / steps;
  out.components.clear();
  for (const auto& c : components_) out.components.emplace_back(c.first, c.second / steps);
  out.has_expert = expert_steps_ > 0;
  out.mean_expert_reward = expert_steps_ ? expert_sum_ / expert_steps_ : 0.0;
  out.mean_assist = assist_sum_ / steps;
  out.diverged_fraction = diverged_ / steps;
}

// Only the running episode accumulators matter across iterations.
std::string EpisodeStats::save() const {
  std::ostringstream os;
  os.precision(17);
  os << running_return_.size();
  for (size_t i = 0; i < running_return_.size(); ++i) os << ' ' << std::hexfloat << running_return_[i]
                                                          << std::defaultfloat << ' ' << running_length_[i];
  return os.str();
}

void EpisodeStats::load(const std::string& bytes) {
  std::istringstream is(bytes);
  size_t n = 0;
  if (!(is >> n)) throw std::runtime_error("episode statistics state is malformed");
  running_return_.assign(n, 0.0);
  running_length_.assign(n, 0);
  for (size_t i = 0; i < n; ++i) {
    // hexfloat input is not supported by every libstdc++ stream: parse via strtod.
    std::string r;
    if (!(is >> r >> running_length_[i])) throw std::runtime_error("episode statistics state is truncated");
    running_return_[i] = std::strtod(r.c_str(), nullptr);
  }
}

}  // namespace grove::learn
