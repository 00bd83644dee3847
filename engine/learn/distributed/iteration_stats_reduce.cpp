#include "engine/learn/distributed/iteration_stats_reduce.h"

#include <cmath>
#include <limits>
#include <vector>

#include "engine/learn/distributed/communicator.h"

namespace grove::learn {

void reduce_iteration_stats(IterationStats& s, Communicator& comm) {
  const double steps = static_cast<double>(s.steps_this_iteration);
  const double eps = s.episodes_finished;
  auto finite = [](double v) { return std::isfinite(v) ? v : 0.0; };
  // [steps, episodes, components count, return*eps, length*eps, reward*steps, expert*steps,
  //  has_expert, assist*steps, diverged*steps, -collect, -update (negated maxima below), components*steps...]
  std::vector<double> v = {steps,
                           eps,
                           static_cast<double>(s.components.size()),
                           eps > 0 ? finite(s.mean_episode_return) * eps : 0.0,
                           eps > 0 ? finite(s.mean_episode_length) * eps : 0.0,
                           finite(s.mean_step_reward) * steps,
                           s.has_expert ? finite(s.mean_expert_reward) * steps : 0.0,
                           s.has_expert ? 1.0 : 0.0,
                           finite(s.mean_assist) * steps,
                           finite(s.diverged_fraction) * steps};
  for (const auto& c : s.components) v.push_back(finite(c.second) * steps);
  const size_t timing = v.size();
  // The slowest rank's phase times: a sum cannot give a max, so every rank sends its own
  // times in its own slot (world_size slots each, zeros elsewhere).
  const int w = comm.world_size(), r = comm.rank();
  v.resize(timing + 2 * static_cast<size_t>(w), 0.0);
  v[timing + 2 * r] = s.collect_seconds;
  v[timing + 2 * r + 1] = s.update_seconds;
  comm.allreduce_sum(v.data(), v.size(), "iteration statistics");
  if (v[2] != static_cast<double>(s.components.size()) * w)
    throw DistributedError("rank " + std::to_string(r) + ": the ranks report different reward components (" +
                           std::to_string(s.components.size()) + " here): every rank must run the same task and reward");
  const double all_steps = v[0] > 0 ? v[0] : 1.0;
  s.steps_this_iteration = static_cast<int64_t>(v[0]);
  s.episodes_finished = static_cast<int>(v[1]);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.mean_episode_return = v[1] > 0 ? v[3] / v[1] : nan;
  s.mean_episode_length = v[1] > 0 ? v[4] / v[1] : nan;
  s.mean_step_reward = v[5] / all_steps;
  s.has_expert = v[7] > 0;
  // Ranks without an expert add zeros: the mean is over the steps of ranks with one.
  s.mean_expert_reward = s.has_expert ? v[6] / (all_steps * v[7] / w) : 0.0;
  s.mean_assist = v[8] / all_steps;
  s.diverged_fraction = v[9] / all_steps;
  for (size_t i = 0; i < s.components.size(); ++i) s.components[i].second = v[10 + i] / all_steps;
  double collect = 0, update = 0;
  for (int k = 0; k < w; ++k) {
    collect = std::max(collect, v[timing + 2 * k]);
    update = std::max(update, v[timing + 2 * k + 1]);
  }
  s.collect_seconds = collect;
  s.update_seconds = update;
}

}  // namespace grove::learn
