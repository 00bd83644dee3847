// grove bench mpc: predictive-sampling MPC on the quickstart task (humanoid15,
// "raise both arms above your head", offline author, the posture layer and the
// exploration focus exactly as grove run sets them up, assist off), with 1 rollout
// thread (deterministic mode) and with 2 (parallel mode), printed as JSON with each
// run's no-fall outcome (lowest head height over standing).
#include "app/bench/bench_mpc.h"

#include <CLI/CLI.hpp>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>

#include "engine/model/body_state.h"
#include "app/cli/commands.h"
#include "engine/model/model_loader.h"
#include "engine/plan/preview.h"
#include "engine/project/project_error.h"
#include "engine/project/reward_setup.h"
#include "engine/reward/combined_reward.h"
#include "engine/reward/program/program_bodies.h"

namespace grove::cli {

namespace {

constexpr const char* kInstruction = "raise both arms above your head";

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double load_average() {
  std::ifstream f("/proc/loadavg");
  double a = 0.0;
  f >> a;
  return a;
}

nlohmann::json planner_json(const plan::PlannerConfig& c) {
  return {{"rollouts", c.rollouts},   {"horizon", c.horizon},         {"knots", c.knots},
          {"interpolation", c.interpolation}, {"noise", c.noise}, {"temperature", c.temperature},
          {"discount", c.discount},   {"threads", c.effective_threads()}, {"deterministic", c.deterministic},
          {"seed", c.seed}, {"background_noise", c.background_noise}, {"home_relax", c.home_relax},
          {"home_candidate", c.home_candidate}, {"key_poses", c.key_poses}, {"elites", c.elites}, {"iterations", c.iterations}};
}

// Height of the head's top above the head body's origin (upright), from its geoms.
double head_top_offset(const model::ModelSpec& spec, int head) {
  double top = 0.0;
  if (head < 0) return top;
  for (int g : spec.bodies[static_cast<size_t>(head)].geoms) {
    const model::GeomSpec& geom = spec.geoms[static_cast<size_t>(g)];
    const auto& q = geom.quat;  // w x y z: |z component of the geom's local z axis|
    const double zz = std::abs(1 - 2 * (q[1] * q[1] + q[2] * q[2]));
    double extent = 0.0;
    switch (geom.type) {
      case model::GeomType::Sphere: extent = geom.size[0]; break;
      case model::GeomType::Capsule: extent = geom.size[0] + geom.size[1] * zz; break;
      case model::GeomType::Cylinder: extent = geom.size[0] + geom.size[1] * zz; break;
      case model::GeomType::Box: extent = geom.size[2]; break;
      default: break;
    }
    top = std::max(top, geom.pos[2] + extent);
  }
  return top;
}

// One MPC run of `seconds` simulated time.
nlohmann::json run_once(std::shared_ptr<const model::ModelSpec> spec, const project::Project& project,
                        plan::PreviewConfig config, double seconds) {
  // A fresh reward per run (RewardProgram is one evaluate() at a time), set up as grove run does.
  const project::RunReward reward = project::setup_reward(project, *spec, "", nullptr);
  plan::Preview preview(spec, config, reward.combined);
  const reward::BodiesRead read = reward::bodies_read(reward.source, static_cast<int>(spec->bodies.size()));
  preview.set_exploration_focus(read.bodies, read.all);
  const int head = spec->body_index("head");
  const int lh = spec->body_index("left_hand");
  const int rh = spec->body_index("right_hand");
  const double top = head_top_offset(*spec, head);

  double first_above = -1.0, above_seconds = 0.0, best_margin = -1e9;
  double first_above_origin = -1.0, above_origin_seconds = 0.0;  // lenient: above the head body's origin
  const double head0 = head >= 0 ? preview.world().body_states()[model::body_index(static_cast<size_t>(head), model::body_state::kPos + 2)] : 0.0;
  double lowest_head = head0;
  const double dt = 1.0 / config.control_hz;
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = cpu_seconds();
  const bool ok = preview.run_for(seconds, [&](const plan::PreviewFrame& f) {
    if (head >= 0 && lh >= 0 && rh >= 0) {
      auto z = [&](int b) { return f.body_states[model::body_index(static_cast<size_t>(b), model::body_state::kPos + 2)]; };
      lowest_head = std::min<double>(lowest_head, z(head));
      const double margin = std::min(z(lh), z(rh)) - (z(head) + top);
      if (margin + top > 0.0) {
        above_origin_seconds += dt;
        if (first_above_origin < 0.0) first_above_origin = f.sim_time;
      }
      best_margin = std::max(best_margin, margin);
      if (margin > 0.0) {
        above_seconds += dt;
        if (first_above < 0.0) first_above = f.sim_time;
      }
    }
    return true;
  });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double cpu = cpu_seconds() - cpu0;
  const plan::PreviewFrame f = preview.frame();

  nlohmann::json components = nlohmann::json::object();
  for (size_t i = 0; i < f.component_names.size() && i < f.components.size(); ++i)
    components[f.component_names[i]] = f.components[i];
  const double steps = std::max<double>(1.0, static_cast<double>(f.control_steps));
  nlohmann::json out = {
      {"threads", config.planner.effective_threads()},
      {"deterministic", config.planner.deterministic},
      {"ok", ok},
      {"sim_seconds", f.sim_time},
      {"wall_seconds", wall},
      {"cpu_seconds", cpu},
      {"realtime_factor", wall > 0 ? f.sim_time / wall : 0.0},
      // What the run would reach on otherwise idle cores: simulated seconds per CPU
      // second used, times the threads that could run in parallel.
      {"realtime_factor_per_cpu_second", cpu > 0 ? f.sim_time / cpu : 0.0},
      {"rollouts_per_second", f.planner.mean_rollouts_per_second},
      {"plan_ms_per_step", 1e3 * f.planner.total_plan_seconds / steps},
      {"reward_ms_last_step", 1e3 * f.planner.reward_seconds},
      {"best_cost", f.planner.best_cost},
      {"mean_cost", f.planner.mean_cost},
      {"reward", f.reward},
      {"components", components},
      {"both_hands_above_head_first_at", first_above >= 0 ? nlohmann::json(first_above) : nlohmann::json()},
      {"both_hands_above_head_seconds", above_seconds},
      {"best_lower_hand_above_head_top_m", best_margin},
      {"both_hands_above_head_origin_first_at",
       first_above_origin >= 0 ? nlohmann::json(first_above_origin) : nlohmann::json()},
      {"both_hands_above_head_origin_seconds", above_origin_seconds},
      {"head_top_above_head_origin_m", top},
      {"assist_magnitude_last", f.assist_magnitude},
      // The no-fall outcome: the head stayed at >= 90% of its standing height throughout.
      {"lowest_head_fraction", head0 > 0 ? lowest_head / head0 : 0.0},
      {"stood", head0 > 0 && lowest_head >= 0.9 * head0},
  };
  if (!f.error.empty()) out["error"] = f.error;
  return out;
}

}  // namespace

nlohmann::json bench_mpc(const std::string& model_path, double seconds) {
  return bench_mpc(model_path, seconds, plan::PreviewConfig{});
}

nlohmann::json bench_mpc(const std::string& model_path, double seconds, const plan::PreviewConfig& base) {
  if (!(seconds > 0.0) || !std::isfinite(seconds))
    throw CliError(kUsage, "bench mpc: --seconds must be > 0");
  std::shared_ptr<const model::ModelSpec> spec;
  try {
    spec = std::make_shared<model::ModelSpec>(model::load_model(model_path));
  } catch (const std::exception& e) {
    throw CliError(kBadInput, e.what());
  }
  // The quickstart's task and reward settings on this model (the posture layer included).
  project::Project project;
  project.file = std::string(GROVE_SOURCE_DIR) + "/projects/quickstart.toml";
  project.task.name = "skill";
  project.task.instruction = kInstruction;
  nlohmann::json runs = nlohmann::json::array();
  try {
    for (int threads : {1, 2}) {
      plan::PreviewConfig c = base;
      c.planner.threads = threads;
      c.planner.deterministic = threads == 1;
      runs.push_back(run_once(spec, project, c, seconds));
    }
  } catch (const project::ProjectError& e) {
    throw CliError(kFailure, e.what());
  }
  nlohmann::json out = {
      {"bench", "mpc"},
      {"model", model_path},
      {"instruction", kInstruction},
      {"author", "offline"},
      {"posture_layer", true},
      {"control_hz", base.control_hz},
      {"physics_hz", base.physics_hz},
      {"planner", planner_json(base.planner)},
      {"assist", base.assist.enabled ? nlohmann::json{{"kp", base.assist.gains.kp}, {"kd", base.assist.gains.kd}}
                                     : nlohmann::json(false)},
      {"hardware_threads", std::thread::hardware_concurrency()},
      {"load_average_1min", load_average()},
      {"runs", runs},
  };
  const double r1 = runs[0].value("rollouts_per_second", 0.0);
  const double r2 = runs[1].value("rollouts_per_second", 0.0);
  out["speedup_2_threads"] = r1 > 0 ? r2 / r1 : 0.0;
  return out;
}

void add_bench_mpc(CLI::App& bench) {
  CLI::App* cmd = bench.add_subcommand(
      "mpc", "Predictive-sampling MPC on the quickstart task (posture layer, assist off): rollouts/s, real-time "
             "factor and whether the humanoid stood (head >= 90% of standing), 1 and 2 threads");
  auto model = std::make_shared<std::string>(std::string(GROVE_SOURCE_DIR) + "/models/humanoid15.xml");
  auto seconds = std::make_shared<double>(10.0);
  auto config = std::make_shared<plan::PreviewConfig>();
  cmd->add_option("--model", *model, "model file")->capture_default_str();
  cmd->add_option("--seconds", *seconds, "simulated seconds per run")->capture_default_str();
  cmd->add_option("--rollouts", config->planner.rollouts, "rollouts per control step")->capture_default_str();
  cmd->add_option("--horizon", config->planner.horizon, "planning horizon (s)")->capture_default_str();
  cmd->add_option("--knots", config->planner.knots, "spline knots")->capture_default_str();
  cmd->add_option("--noise", config->planner.noise, "knot noise (fraction of half-range)")->capture_default_str();
  cmd->add_option("--seed", config->planner.seed, "noise seed")->capture_default_str();
  cmd->add_option("--background-noise", config->planner.background_noise,
                  "noise multiplier of the joints the reward does not need")->capture_default_str();
  cmd->add_option("--iterations", config->planner.iterations, "planning iterations per control step")
      ->capture_default_str();
  cmd->add_option("--interpolation", config->planner.interpolation, "zero | linear | cubic")->capture_default_str();
  cmd->callback([model, seconds, config] {
    try {
      plan::validate(*config);
    } catch (const std::invalid_argument& e) {
      throw CliError(kUsage, e.what());
    }
    std::cout << bench_mpc(*model, *seconds, *config).dump(2) << "\n";
  });
}

}  // namespace grove::cli
