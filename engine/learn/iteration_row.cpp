#include "engine/learn/iteration_row.h"

#include <chrono>
#include <cmath>

namespace grove::learn {

MetricsRow make_row(const IterationStats& s, const TrainerStats& t) {
  MetricsRow r;
  r.iteration = s.iteration;
  r.env_steps = s.env_steps;
  r.wall_time = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  r.values = {{"episode_return", s.mean_episode_return},
              {"episode_length", s.mean_episode_length},
              {"episodes", static_cast<double>(s.episodes_finished)},
              {"step_reward", s.mean_step_reward},
              {"smoothed_return", t.smoothed_return},
              {"steps_per_second", t.steps_per_second},
              {"assist", s.mean_assist},
              {"diverged_fraction", s.diverged_fraction},
              {"time/collect_seconds", s.collect_seconds},
              {"time/update_seconds", s.update_seconds}};
  if (s.has_expert) r.values.emplace_back("expert_reward", s.mean_expert_reward);
  for (const auto& [k, v] : s.components) r.values.emplace_back("reward/" + k, v);
  for (const auto& [k, v] : s.diagnostics) r.values.emplace_back("train/" + k, v);
  return r;
}

IterationStats from_row(const MetricsRow& r) {
  IterationStats s;
  s.iteration = r.iteration;
  s.env_steps = r.env_steps;
  for (const auto& [k, v] : r.values) {
    if (k == "episode_return") s.mean_episode_return = v;
    else if (k == "episode_length") s.mean_episode_length = v;
    else if (k == "episodes") s.episodes_finished = static_cast<int>(std::isfinite(v) ? v : 0);
    else if (k == "step_reward") s.mean_step_reward = v;
    else if (k == "assist") s.mean_assist = v;
    else if (k == "diverged_fraction") s.diverged_fraction = v;
    else if (k == "expert_reward") { s.has_expert = true; s.mean_expert_reward = v; }
    else if (k.rfind("reward/", 0) == 0) s.components.emplace_back(k.substr(7), v);
    else if (k.rfind("train/", 0) == 0) s.diagnostics.emplace_back(k.substr(6), v);
  }
  return s;
}

}  // namespace grove::learn
