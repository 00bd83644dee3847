// grove walk check|eval: the walking environment of seed 001 Task 2 (task "walk", WalkEnv).
//
//   grove walk check [PROJECT.toml] [--model M] [--library LIB] [--pose all|neutral|N] [--out DIR]
//     the seed's test_module2.py: mapping and limit report, the raw / clamped pose log, one
//     zero-action step, a 500-step hold and single-joint actuation per joint, for the neutral
//     pose and every library pose (or the one asked). --out writes each hold as states CSV
//     (grove render ... --states) and check.json. Exit 1 when a check fails.
//   grove walk eval PROJECT.toml RUN|CHECKPOINT [--seconds 10] [--min-distance 1] [--out DIR]
//     the trained policy from every library pose: forward distance in the time, fell or not,
//     one row per start, and the share of starts that walk >= min-distance without falling.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "engine/env/task_registry.h"
#include "engine/env/walk_checks.h"
#include "engine/env/walk_env.h"
#include "engine/model/model_loader.h"
#include "engine/project/project_file.h"
#include "engine/project/walk_eval.h"
#include "engine/sim/state_csv.h"

namespace grove::cli {

namespace {

namespace fs = std::filesystem;

struct WalkArgs {
  std::string project;
  std::string model = "models/walker16.xml";
  std::string library;
  std::string pose = "all";
  std::string out;
  int hold_steps = 500;
  // eval
  std::string policy;
  double seconds = 10.0;
  double min_distance = 1.0;
  bool states = true;
};

void write_states(const std::string& path, const sim::World& w, const std::vector<float>& s, int frames, double dt) {
  std::vector<std::string> names;
  for (const auto& b : w.spec().bodies) names.push_back(b.name);
  sim::StateCsvWriter out(path, names);
  for (int f = 0; f < frames; ++f) out.write(f, f * dt, s.data() + (size_t)f * names.size() * model::kBodyStateWidth);
  out.close();
}

std::unique_ptr<env::WalkEnv> make_env(const WalkArgs& a) {
  env::TaskConfig tc;
  tc.task = "walk";
  tc.model = a.model;
  tc.pose_library = a.library;
  if (!a.project.empty()) {
    project::Project p;
    try {
      p = project::load_project(a.project);
    } catch (const std::exception& e) {
      throw CliError(kBadInput, e.what());
    }
    if (p.task.name != "walk") throw CliError(kBadInput, a.project + ": task.name: expected \"walk\", got \"" + p.task.name + "\"");
    tc.model = p.resolve(p.model.path);
    tc.control_hz = p.sim.control_hz;
    tc.physics_hz = p.sim.physics_hz;
    if (a.library.empty() && !p.task.pose_library.empty()) tc.pose_library = p.resolve(p.task.pose_library);
  }
  std::unique_ptr<env::Env> e;
  try {
    e = env::make_task(tc);
  } catch (const model::ModelError& x) {
    throw CliError(kBadInput, x.what());
  } catch (const std::invalid_argument& x) {
    throw CliError(kBadInput, x.what());
  }
  return std::unique_ptr<env::WalkEnv>(static_cast<env::WalkEnv*>(e.release()));
}

void do_check(const WalkArgs& a) {
  auto env = make_env(a);
  std::cout << env::walk_mapping_report(*env);
  std::vector<int> starts;
  const int np = (int)env->config().poses.size();
  if (a.pose == "all") {
    starts.push_back(-1);
    for (int i = 0; i < np; ++i) starts.push_back(i);
  } else if (a.pose == "neutral") {
    starts.push_back(-1);
  } else {
    try {
      starts.push_back(std::stoi(a.pose));
    } catch (const std::exception&) {
      throw CliError(kUsage, "--pose: expected all, neutral or a pose index, got '" + a.pose + "'");
    }
    if (starts[0] < 0 || starts[0] >= np)
      throw CliError(kUsage, "--pose " + a.pose + ": the library has " + std::to_string(np) + " poses");
  }
  if (!a.out.empty()) fs::create_directories(a.out);
  env::WalkCheckOptions o;
  o.hold_steps = a.hold_steps;
  int failed = 0, holds_ok = 0;
  nlohmann::json js = nlohmann::json::array();
  const double dt = env->world().spec().option.timestep * env->config().substeps;
  for (int s : starts) {
    env::WalkStartReport r = env::run_walk_checks(*env, s, o);
    std::cout << "\n" << env::walk_reset_report(*env, r.reset);
    nlohmann::json jc = nlohmann::json::array();
    for (const env::WalkCheck& c : r.checks) {
      std::cout << "  " << (c.pass ? "PASS" : "FAIL") << "  " << c.name << ": " << c.detail << "\n";
      failed += c.pass ? 0 : 1;
      if (c.name == "hold" && c.pass) ++holds_ok;
      jc.push_back({{"name", c.name}, {"pass", c.pass}, {"detail", c.detail}});
    }
    std::string csv;
    if (!a.out.empty()) {
      csv = (fs::path(a.out) / (s < 0 ? std::string("hold_neutral.csv") : "hold_pose" + std::to_string(s) + ".csv")).string();
      write_states(csv, env->world(), r.hold_states, r.hold_frames, dt);
    }
    js.push_back({{"pose_index", s}, {"source", r.reset.source}, {"checks", jc}, {"hold_states", csv}});
  }
  std::cout << "\nsummary: " << starts.size() << " starts, " << holds_ok << " hold for " << a.hold_steps
            << " steps, " << failed << " failed checks\n";
  if (!a.out.empty()) {
    std::ofstream f(fs::path(a.out) / "check.json");
    f << js.dump(1) << "\n";
  }
  if (failed) throw CliError(kFailure, std::to_string(failed) + " walk checks failed");
}

void do_eval(const WalkArgs& a) {
  project::WalkEvalOptions o;
  o.seconds = a.seconds;
  o.min_distance = a.min_distance;
  o.out_dir = a.out;
  project::WalkEvalReport r;
  try {
    r = project::evaluate_walk(a.project, a.policy, o);
  } catch (const project::ProjectError& e) {
    throw CliError(kBadInput, e.what());
  } catch (const model::ModelError& e) {
    throw CliError(kBadInput, e.what());
  } catch (const std::invalid_argument& e) {
    throw CliError(kBadInput, e.what());
  }
  std::cout << project::walk_eval_table(r);
  if (r.starts.empty()) throw CliError(kFailure, "no starts evaluated");
}

}  // namespace

void add_walk_command(CLI::App& app) {
  CLI::App* w = app.add_subcommand("walk", "The walking environment of seed 001 (task 'walk'): diagnostics and policy evaluation");
  w->require_subcommand(1);
  {
    auto a = std::make_shared<WalkArgs>();
    CLI::App* c = w->add_subcommand("check", "Seed 001 Task 2 checks: mapping and limits, zero-action step, 500-step hold, single-joint actuation");
    c->add_option("project", a->project, "a walk project (.toml): its model, rates and pose library");
    c->add_option("--model", a->model, "model file without a project (default models/walker16.xml)");
    c->add_option("--library", a->library, "pose library JSON (grove pose --library); default: the project's");
    c->add_option("--pose", a->pose, "all (neutral + every library pose), neutral, or a library pose index");
    c->add_option("--hold-steps", a->hold_steps, "steps of the zero-action hold (seed: 500)");
    c->add_option("--out", a->out, "folder for each hold's states CSV (grove render --states) and check.json");
    c->footer("Exit codes: 1 when a check fails, 2 usage, 3 a bad model, project or library (file and key named).");
    c->callback([a] { do_check(*a); });
  }
  {
    auto a = std::make_shared<WalkArgs>();
    CLI::App* c = w->add_subcommand("eval", "A trained walk policy from every library pose: distance in 10 s, falls, the per-start table");
    c->add_option("project", a->project, "the walk project the policy was trained on (.toml)")->required();
    c->add_option("policy", a->policy, "run folder (checkpoints/best.ckpt, else latest), a .ckpt file, or zero (the zero-action baseline)")->required();
    c->add_option("--seconds", a->seconds, "simulated seconds per start (default 10)");
    c->add_option("--min-distance", a->min_distance, "forward metres a start must reach without falling (default 1)");
    c->add_option("--out", a->out, "write each start's states CSV and eval.json here");
    c->footer("Exit codes: 1 when the policy cannot be loaded, 3 a bad project or library.");
    c->callback([a] { do_eval(*a); });
  }
}

}  // namespace grove::cli
