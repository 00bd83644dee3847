#include "engine/project/run_report.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "engine/project/run_folder.h"

namespace grove::project {

namespace {

nlohmann::json named(const NamedValues& v) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, x] : v) j[k] = std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
  return j;
}

std::string num(double v) {
  if (!std::isfinite(v)) return "n/a";
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

const char* figure_meaning(const std::string& k) {
  if (k == "foot_slide_mps") return "mean horizontal speed of a foot while it touches the floor (m/s)";
  if (k == "stance_width_ratio") return "mean distance between the feet / hip width, both feet down";
  if (k == "stance_width_max_ratio") return "largest distance between the feet / hip width";
  if (k == "joint_limit_share") return "share of frames x limited dofs within 5 deg of a limit (not those standing rests on)";
  if (k == "mean_jerk_mps3") return "mean jerk of the body origins (m/s^3)";
  if (k == "symmetry_error_m") return "mean distance of left parts from the mirrored right ones (m)";
  if (k == "assist_mean_share") return "mean upright-assist torque / (body weight x standing height)";
  if (k == "assist_max_share") return "largest upright-assist torque / (body weight x standing height)";
  return "";
}

}  // namespace

std::string report_json(const Project& p, const RunResult& r) {
  nlohmann::json j;
  j["project"] = r.project_name;
  j["instruction"] = r.instruction;
  j["task"] = r.task;
  j["solver"] = r.solver;
  j["model"] = r.model_path;
  j["seed"] = p.sim.seed;
  j["deterministic"] = p.sim.deterministic;
  j["rates_hz"] = {{"control", p.sim.control_hz}, {"physics", p.sim.physics_hz}};
  j["reward"] = {{"author", r.reward_author},
                 {"provenance", r.reward_provenance},
                 {"versions", r.reward_versions},
                 {"rewrites", r.reward_rewrites},
                 {"source", r.reward_source}};
  j["final_components"] = named(r.final_components);
  j["expert"] = r.has_expert ? nlohmann::json{{"final", r.expert_final}, {"reward_distance", r.expert_distance}}
                             : nlohmann::json(nullptr);
  nlohmann::json checks = nlohmann::json::array();
  for (const auto& c : r.checks)
    checks.push_back({{"name", c.name}, {"passed", c.passed}, {"value", c.value}, {"detail", c.detail}});
  j["checks"] = checks;
  j["passed"] = eval::all_passed(r.checks);
  if (r.has_naturalness) {
    nlohmann::json n = named(eval::naturalness_values(r.naturalness));
    n["joint_dofs"] = r.naturalness.joint_dofs;
    n["foot_contact_s"] = r.naturalness.foot_contact_s;
    n["dof_source"] = r.naturalness.dof_source;
    j["naturalness"] = n;
  } else {
    j["naturalness"] = nullptr;
  }
  j["cost"] = {{"wall_seconds", r.wall_seconds},
               {"sim_seconds", r.sim_seconds},
               {"realtime_factor", r.realtime_factor},
               {"env_steps", r.env_steps}};
  j["solver_stats"] = named(r.solver_stats);
  nlohmann::json curve = nlohmann::json::array();
  for (const auto& c : r.curve) {
    nlohmann::json pt = {{r.curve_x, c.x}, {"value", std::isfinite(c.value) ? nlohmann::json(c.value) : nlohmann::json(nullptr)},
                         {"components", named(c.components)}};
    if (c.has_expert) pt["expert"] = c.expert;
    curve.push_back(pt);
  }
  j["curve"] = curve;
  nlohmann::json media = nlohmann::json::array();
  for (const auto& [kind, path] : r.media) media.push_back({{"kind", kind}, {"path", path}});
  j["media"] = media;
  j["messages"] = r.messages;
  return j.dump(2) + "\n";
}

std::string report_markdown(const Project& p, const RunResult& r) {
  std::ostringstream md;
  md << "# " << r.project_name << "\n\n";
  if (!r.instruction.empty() && r.task == "skill") md << "Instruction: **" << r.instruction << "**\n\n";
  md << "| setting | value |\n|---|---|\n"
     << "| model | `" << r.model_path << "` |\n"
     << "| task | " << r.task << " |\n"
     << "| solver | " << r.solver << " |\n"
     << "| seed | " << p.sim.seed << (p.sim.deterministic ? " (deterministic)" : "") << " |\n"
     << "| rates | " << p.sim.control_hz << " Hz control, " << p.sim.physics_hz << " Hz physics |\n"
     << "| upright assist | " << (p.assist.upright ? "on (magnitude reported below)" : "off") << " |\n"
     << "| wall time | " << num(r.wall_seconds) << " s |\n"
     << "| simulated | " << num(r.sim_seconds) << " s (" << num(r.realtime_factor) << "x real time) |\n\n";
  if (!r.checks.empty()) {
    md << "## Checks: " << (eval::all_passed(r.checks) ? "PASS" : "FAIL") << "\n\n| check | result | detail |\n|---|---|---|\n";
    for (const auto& c : r.checks) md << "| " << c.name << " | " << (c.passed ? "PASS" : "FAIL") << " | " << c.detail << " |\n";
    md << "\n";
  }
  if (r.has_naturalness) {
    md << "## Naturalness\n\n| figure | value | meaning |\n|---|---|---|\n";
    for (const auto& [k, v] : eval::naturalness_values(r.naturalness)) md << "| " << k << " | " << num(v) << " | " << figure_meaning(k) << " |\n";
    md << "\nJoint angles " << r.naturalness.dof_source << " (" << r.naturalness.joint_dofs << " limited dofs).\n\n";
  }
  md << "## Final reward components\n\n| component | value |\n|---|---|\n";
  for (const auto& [k, v] : r.final_components) md << "| " << k << " | " << num(v) << " |\n";
  md << "\n";
  if (r.has_expert)
    md << "Expert reward: final " << num(r.expert_final) << ", reward distance (seed 000 C.2) " << num(r.expert_distance)
       << " (0 = converged from the start, 1 = never).\n\n";
  md << "## Solver\n\n| stat | value |\n|---|---|\n";
  for (const auto& [k, v] : r.solver_stats) md << "| " << k << " | " << num(v) << " |\n";
  md << "\n";
  if (!r.media.empty()) {
    md << "## Media\n\n";
    for (const auto& [kind, path] : r.media) {
      if (path.size() > 4 && path.substr(path.size() - 4) == ".png") md << "![" << kind << "](" << path << ")\n\n";
      else md << "- " << kind << ": [" << path << "](" << path << ")\n";
    }
    md << "\n";
  }
  if (!r.reward_source.empty()) {
    md << "## Reward program (" << r.reward_author << ")\n\n" << r.reward_provenance << "\n\n```python\n"
       << r.reward_source << (r.reward_source.back() == '\n' ? "" : "\n") << "```\n\n";
    if (!r.reward_rewrites.empty()) {
      md << "Normalisation rewrites:\n\n";
      for (const auto& w : r.reward_rewrites) md << "- `" << w << "`\n";
      md << "\n";
    }
  }
  if (!r.messages.empty()) {
    md << "## Messages\n\n";
    for (const auto& m : r.messages) md << "- " << m << "\n";
  }
  return md.str();
}

void write_report(const Project& p, const RunResult& r) {
  namespace fs = std::filesystem;
  write_file_atomic((fs::path(r.run_dir) / "report.json").string(), report_json(p, r));
  write_file_atomic((fs::path(r.run_dir) / "report.md").string(), report_markdown(p, r));
}

}  // namespace grove::project
