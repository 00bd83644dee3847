// grove sim MODEL|PROJECT [--steps N] [--seed S] [--actions zero|random] [--out states.csv]
//
// Simulates a model headless through the hold task's environment (PD targets at the
// control rate; a = 0 holds the defined pose; motor-only models get torques) and prints a
// summary: steps, simulated and wall time, physics steps/s, final root height, divergence
// warnings. A .toml argument is a project file: its model, rates, seed and assist are used.
// The episode never ends early here: a fall is just simulated on; a divergence resets. An ODE
// fault (an internal check of the physics engine failed; the World contained it) ends the run
// with exit code 1 and the message naming the body and joints involved.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <memory>
#include <random>
#include <string>

#include "app/cli/commands.h"
#include "engine/env/character_env.h"
#include "engine/env/task_registry.h"
#include "engine/model/model_loader.h"
#include "engine/project/project_file.h"
#include "engine/project/run_configs.h"
#include "engine/sim/state_csv.h"
#include "engine/sim/world.h"

namespace grove::cli {

namespace {

struct SimArgs {
  std::string input;
  long long steps = 1000;
  long long seed = -1;  // -1: the project's seed, or 1
  std::string actions = "zero";
  std::string out;
};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void run_sim(const SimArgs& a) {
  env::TaskConfig cfg;
  cfg.task = "hold";
  std::string model_path = a.input;
  uint64_t seed = 1;
  if (ends_with(a.input, ".toml")) {
    project::Project p;
    try {
      p = project::load_project(a.input);
    } catch (const std::exception& e) {
      throw CliError(kBadInput, e.what());
    }
    model_path = p.resolve(p.model.path);
    seed = (uint64_t)p.sim.seed;
    cfg.control_hz = p.sim.control_hz;
    cfg.physics_hz = p.sim.physics_hz;
    cfg.upright_assist = p.assist.upright;
    cfg.assist = project::assist_gains(p);  // the project's resolution, as grove run has it
    cfg.world = project::world_options(p);
  }
  if (a.seed >= 0) seed = (uint64_t)a.seed;
  std::shared_ptr<const model::ModelSpec> spec;
  try {
    spec = std::make_shared<const model::ModelSpec>(model::load_model(env::resolve_model_path(model_path)));
  } catch (const std::exception& e) {
    throw CliError(kBadInput, e.what());
  }
  cfg.spec = spec;
  cfg.max_steps = 1 << 30;
  std::unique_ptr<env::Env> e;
  try {
    e = env::make_task(cfg);
  } catch (const std::exception& ex) {
    throw CliError(kBadInput, std::string("cannot simulate ") + model_path + ": " + ex.what());
  }
  auto* ce = dynamic_cast<env::CharacterEnv*>(e.get());
  const int substeps = ce ? ce->substeps() : 1;
  const double dt = e->world().spec().option.timestep;
  const long long control_steps = (a.steps + substeps - 1) / substeps;

  std::unique_ptr<sim::StateCsvWriter> csv;
  std::vector<std::string> names;
  for (const auto& b : spec->bodies) names.push_back(b.name);
  if (!a.out.empty()) {
    try {
      csv = std::make_unique<sim::StateCsvWriter>(a.out, names);
    } catch (const std::exception& ex) {
      throw CliError(kFailure, ex.what());
    }
  }

  env::Info info;
  e->reset(seed, env::ResetOptions{}, &info);
  const float z0 = e->world().body_states()[2];
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ull);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<float> act(e->act_dim(), 0.0f);
  std::vector<float> states(e->world().body_count() * sim::kBodyStateWidth);
  long long physics_steps = 0, resets = 0;
  int warnings = 0;
  double assist_sum = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (long long i = 0; i < control_steps; ++i) {
    if (a.actions == "random")
      for (float& x : act) x = u(rng);
    env::StepResult r = e->step(act);
    physics_steps += substeps;
    assist_sum += r.info.assist_magnitude;
    if (csv) {
      e->world().body_states(states.data());
      csv->write(physics_steps, physics_steps * dt, states.data());
    }
    if (e->world().ode_faults() > 0)
      throw CliError(kFailure, "simulating " + model_path + " failed: " + e->world().last_fault());
    if (r.info.diverged) {
      warnings += e->world().divergence_warnings();
      std::fprintf(stderr, "grove sim: %s; reset\n", e->world().last_warning().c_str());
      e->reset(seed + (uint64_t)++resets, env::ResetOptions{}, &info);
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  warnings += e->world().divergence_warnings();
  if (csv) csv->close();

  const float z = e->world().body_states()[2];
  std::printf("model: %s (%s)\n", spec->name.c_str(), model_path.c_str());
  std::printf("actions: %s, seed %llu, %s\n", a.actions.c_str(), (unsigned long long)seed,
              cfg.upright_assist ? "upright assist on" : "no assist");
  std::printf("steps: %lld physics (%lld control steps, %d substeps, dt %.6f s)\n", physics_steps,
              control_steps, substeps, dt);
  std::printf("sim time: %.3f s\n", physics_steps * dt);
  std::printf("wall time: %.3f s\n", wall);
  std::printf("steps/s: %.0f physics steps per second (env, one thread)\n",
              wall > 0 ? physics_steps / wall : 0.0);
  std::printf("final %s height: %.3f m (start %.3f m)\n", spec->bodies[0].name.c_str(), z, z0);
  if (cfg.upright_assist) std::printf("mean assist torque: %.2f N m\n", assist_sum / std::max(1LL, control_steps));
  std::printf("divergence warnings: %d (resets %lld)\n", warnings, resets);
  if (csv) std::printf("states: %s\n", a.out.c_str());
}

}  // namespace

void add_sim_command(CLI::App& app) {
  auto args = std::make_shared<SimArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sim", "Simulate a model (or a project's model) headless and print a summary");
  cmd->add_option("MODEL", args->input, "model file (MJCF .xml / URDF) or project file (.toml)")->required();
  cmd->add_option("--steps", args->steps, "physics steps to simulate (default 1000)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", args->seed, "random seed (default: the project's, or 1)");
  cmd->add_option("--actions", args->actions, "zero (hold the defined pose) or random")
      ->check(CLI::IsMember({"zero", "random"}));
  cmd->add_option("--out", args->out, "write body states (CSV, one row per control step)");
  cmd->callback([args] { run_sim(*args); });
}

}  // namespace grove::cli
