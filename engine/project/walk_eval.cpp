#include "engine/project/walk_eval.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "engine/env/walk_env.h"
#include "engine/learn/algorithm.h"
#include "engine/model/body_state.h"
#include "engine/model/model_loader.h"
#include "engine/project/policy_player.h"
#include "engine/project/project_file.h"
#include "engine/project/run_configs.h"
#include "engine/project/run_folder.h"
#include "engine/sim/state_csv.h"

namespace grove::project {

namespace {

namespace fs = std::filesystem;
namespace bs = model::body_state;

std::vector<std::string> candidates_for(const std::string& policy) {
  std::error_code ec;
  if (fs::is_directory(policy, ec)) return RunFolder(policy).play_candidates();
  return {policy};
}

}  // namespace

WalkEvalReport evaluate_walk(const std::string& project_file, const std::string& policy, const WalkEvalOptions& o) {
  Project p = load_project(project_file);
  if (p.task.name != "walk") throw ProjectError(project_file + ": task.name: expected \"walk\", got \"" + p.task.name + "\"");
  if (p.task.pose_library.empty())
    throw ProjectError(project_file + ": task.pose_library: the evaluation needs a pose library");
  if (!(o.seconds > 0)) throw ProjectError("walk eval: --seconds must be positive");
  // "zero": the baseline of no policy at all (a = 0 holds each start pose under PD).
  const bool zero = policy == "zero";
  LoadedPolicy lp;
  if (!zero) lp = load_policy(candidates_for(policy));
  if (!zero && !lp.algorithm) {
    std::string why;
    for (const auto& r : lp.rejected) why += "; " + r;
    throw ProjectError(policy + ": no loadable checkpoint" + why);
  }
  auto spec = std::make_shared<const model::ModelSpec>(model::load_model(p.resolve(p.model.path)));
  env::TaskConfig tc = task_config(p, spec, nullptr);
  const int steps = std::max(1, (int)std::lround(o.seconds * p.sim.control_hz));
  tc.max_steps = steps + 1;  // the evaluation horizon, not the training episode length
  std::unique_ptr<env::Env> e = env::make_task(tc);
  auto* walk = dynamic_cast<env::WalkEnv*>(e.get());
  if (!walk) throw ProjectError(project_file + ": task 'walk' did not make a walk env");
  if (!zero && (lp.algorithm->obs_dim() != walk->obs_dim() || lp.algorithm->act_dim() != walk->act_dim()))
    throw ProjectError(lp.path + ": the policy's shape (obs " + std::to_string(lp.algorithm->obs_dim()) + ", act " +
                       std::to_string(lp.algorithm->act_dim()) + ") does not fit the walk env (obs " +
                       std::to_string(walk->obs_dim()) + ", act " + std::to_string(walk->act_dim()) + ")");

  WalkEvalReport rep;
  rep.project = project_file;
  rep.checkpoint = zero ? std::string("(none: zero actions)") : lp.path;
  rep.algorithm = zero ? std::string("zero") : lp.algorithm->name();
  rep.seconds = o.seconds;
  rep.min_distance = o.min_distance;
  if (!o.out_dir.empty()) fs::create_directories(o.out_dir);
  const double dt = 1.0 / p.sim.control_hz;
  std::vector<std::string> names;
  for (const auto& b : spec->bodies) names.push_back(b.name);
  const int np = (int)walk->config().poses.size();
  double sum_fwd = 0;
  for (int i = 0; i < np; ++i) {
    std::vector<float> obs = walk->reset_to_pose(i, (uint64_t)p.sim.seed);
    WalkStartOutcome out;
    out.pose_index = i;
    out.source = walk->config().poses[i].source;
    std::vector<float> s = walk->world().body_states();
    const double x0 = s[bs::kPos], y0 = s[bs::kPos + 1];
    out.min_height = s[bs::kPos + 2];
    std::unique_ptr<sim::StateCsvWriter> csv;
    if (!o.out_dir.empty()) {
      out.states_csv = (fs::path(o.out_dir) / ("states_pose" + std::to_string(i) + ".csv")).string();
      csv = std::make_unique<sim::StateCsvWriter>(out.states_csv, names);
      csv->write(0, 0.0, s.data());
    }
    int k = 0;
    for (; k < steps; ++k) {
      env::StepResult r =
          walk->step(zero ? std::vector<float>(walk->act_dim(), 0.0f) : lp.algorithm->act(obs, 1, true));
      obs = r.obs;
      s = walk->world().body_states();
      if (csv) csv->write(k + 1, (k + 1) * dt, s.data());
      out.min_height = std::min(out.min_height, (double)s[bs::kPos + 2]);
      if (r.terminated) {
        out.fell = true;
        out.fall_reason = walk->last_info().termination;
        ++k;
        break;
      }
    }
    if (csv) csv->close();
    out.seconds_up = k * dt;
    out.forward_m = s[bs::kPos] - x0;
    out.lateral_m = std::fabs(s[bs::kPos + 1] - y0);
    out.success = !out.fell && out.forward_m >= o.min_distance;
    rep.successes += out.success ? 1 : 0;
    sum_fwd += out.forward_m;
    rep.starts.push_back(out);
  }
  rep.mean_forward_m = np ? sum_fwd / np : 0.0;
  if (!o.out_dir.empty()) {
    nlohmann::json j;
    j["project"] = rep.project;
    j["checkpoint"] = rep.checkpoint;
    j["algorithm"] = rep.algorithm;
    j["seconds"] = rep.seconds;
    j["min_distance"] = rep.min_distance;
    j["successes"] = rep.successes;
    j["starts"] = nlohmann::json::array();
    for (const auto& s2 : rep.starts)
      j["starts"].push_back({{"pose_index", s2.pose_index}, {"source", s2.source}, {"forward_m", s2.forward_m},
                             {"lateral_m", s2.lateral_m}, {"seconds_up", s2.seconds_up}, {"fell", s2.fell},
                             {"fall_reason", s2.fall_reason}, {"min_height", s2.min_height}, {"success", s2.success},
                             {"states_csv", s2.states_csv}});
    std::ofstream f(fs::path(o.out_dir) / "eval.json");
    f << j.dump(1) << "\n";
  }
  return rep;
}

std::string walk_eval_table(const WalkEvalReport& r) {
  std::string out = "walk eval: " + r.algorithm + " policy " + r.checkpoint + "\n";
  char buf[400];
  std::snprintf(buf, sizeof buf, "%-4s %-34s %9s %9s %8s %-14s %s\n", "pose", "source", "forward_m", "lateral_m", "up_s",
                "fell", "result");
  out += buf;
  for (const WalkStartOutcome& s : r.starts) {
    std::string src = s.source.size() > 34 ? "..." + s.source.substr(s.source.size() - 31) : s.source;
    std::snprintf(buf, sizeof buf, "%-4d %-34s %9.2f %9.2f %8.2f %-14s %s\n", s.pose_index, src.c_str(), s.forward_m,
                  s.lateral_m, s.seconds_up, s.fell ? ("yes (" + s.fall_reason + ")").c_str() : "no",
                  s.success ? "PASS" : "fail");
    out += buf;
  }
  const int n = (int)r.starts.size();
  std::snprintf(buf, sizeof buf,
                "summary: %d of %d starts walk >= %.1f m in %.0f s without falling (%.0f%%; acceptance 80%%), mean forward %.2f m\n",
                r.successes, n, r.min_distance, r.seconds, n ? 100.0 * r.successes / n : 0.0, r.mean_forward_m);
  out += buf;
  return out;
}

}  // namespace grove::project
