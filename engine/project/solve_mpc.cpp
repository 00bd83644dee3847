#include <chrono>
#include <cmath>

#include "engine/model/body_state.h"
#include "engine/model/model_spec.h"
#include "engine/plan/preview.h"
#include "engine/project/run_configs.h"
#include "engine/project/solvers.h"
#include "engine/reward/combined_reward.h"
#include "engine/reward/program/program_bodies.h"

namespace grove::project {

void solve_mpc(const Project& project, std::shared_ptr<const model::ModelSpec> spec, RunReward* reward,
               const SolveOptions& options, RunResult& result, RunObserver* observer) {
  if (!reward || !reward->combined)
    throw ProjectError(project.file + ": solver.name = \"mpc\" needs a reward program (task.name = \"skill\")");
  plan::PreviewConfig cfg = preview_config(project);
  try {
    plan::validate(cfg);
  } catch (const std::invalid_argument& e) {
    throw ProjectError(project.file + ": solver.mpc: " + e.what());
  }
  plan::Preview preview(spec, cfg, reward->combined);
  const reward::BodiesRead read = reward::bodies_read(reward->source, static_cast<int>(spec->bodies.size()));
  preview.set_exploration_focus(read.bodies, read.all);
  double seconds = options.seconds > 0 ? options.seconds
                   : project.solver.mpc_seconds > 0 ? project.solver.mpc_seconds
                                                    : project.task.episode_seconds;
  result.frame_dt = 1.0 / cfg.control_hz;
  result.curve_x = "time_s";
  result.body_names.clear();
  for (const auto& b : spec->bodies) result.body_names.push_back(b.name);
  // The defined pose is frame 0, so videos and checks see the start too.
  {
    std::vector<float> s0 = preview.world().body_states();
    result.trajectory.insert(result.trajectory.end(), s0.begin(), s0.end());
    if (cfg.assist.enabled) result.assist_torque.push_back(0.0f);
  }
  auto t0 = std::chrono::steady_clock::now();
  plan::PreviewFrame last;
  double assist_sum = 0.0;
  int64_t steps = 0;
  preview.run_for(seconds, [&](const plan::PreviewFrame& f) {
    result.trajectory.insert(result.trajectory.end(), f.body_states.begin(), f.body_states.end());
    CurvePoint p;
    p.x = f.sim_time;
    p.env_steps = f.control_steps;
    p.value = f.reward;
    for (size_t i = 0; i < f.component_names.size() && i < f.components.size(); ++i)
      p.components.emplace_back(f.component_names[i], f.components[i]);
    result.curve.push_back(std::move(p));
    assist_sum += f.assist_magnitude;
    if (cfg.assist.enabled) result.assist_torque.push_back(static_cast<float>(f.assist_magnitude));
    ++steps;
    if (observer) {
      char detail[128];
      std::snprintf(detail, sizeof detail, "t=%.2fs reward %.3f rtf %.2fx", f.sim_time, f.reward, f.realtime_factor);
      observer->progress("mpc", std::min(1.0, f.sim_time / seconds), detail);
    }
    last = f;
    return true;
  });
  double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result.frames = static_cast<int>(result.trajectory.size() / (spec->bodies.size() * model::kBodyStateWidth));
  result.sim_seconds = last.sim_time;
  result.wall_seconds = wall;
  result.realtime_factor = wall > 0 ? last.sim_time / wall : 0.0;
  result.env_steps = last.control_steps;
  for (size_t i = 0; i < last.component_names.size() && i < last.components.size(); ++i)
    result.final_components.emplace_back(last.component_names[i], last.components[i]);
  result.solver_stats = {{"rollouts_per_control_step", static_cast<double>(cfg.planner.rollouts)},
                         {"horizon_s", cfg.planner.horizon},
                         {"planner_threads", static_cast<double>(cfg.planner.effective_threads())},
                         {"rollouts_per_second", last.planner.mean_rollouts_per_second},
                         {"realtime_factor", result.realtime_factor},
                         {"mean_assist_nm", steps > 0 ? assist_sum / steps : 0.0},
                         // 1 = the legs followed a leg controller (plan/leg_controller.h: a gait or a
                         // stance), the sampler the rest
                         {"leg_controller", preview.has_leg_controller() ? 1.0 : 0.0}};
  if (last.diverged || !last.error.empty())
    result.messages.push_back("mpc stopped early: " + (last.error.empty() ? std::string("world diverged") : last.error));
}

}  // namespace grove::project
