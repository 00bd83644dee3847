// grove info MODEL: what a model file contains, as the importer sees it: bodies in
// order with masses, joints with types and ranges, dofs, actuators, total mass,
// standing height and warnings. --json for machines. Exit 3 for invalid files.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "engine/model/kinematics.h"
#include "engine/model/model_loader.h"

namespace grove::cli {

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

struct InfoArgs {
  std::string path;
  bool json = false;
  bool strict = false;
  bool floating_base = false;
  std::vector<std::string> search_paths;
};

std::string body_label(const model::ModelSpec& s, int b) {
  if (b < 0) return "world";
  return s.bodies[b].name.empty() ? "#" + std::to_string(b) : s.bodies[b].name;
}

std::vector<int> joint_bodies(const model::ModelSpec& s) {
  std::vector<int> owner(s.joints.size(), -1);
  for (size_t b = 0; b < s.bodies.size(); ++b)
    for (int j : s.bodies[b].joints) owner[j] = static_cast<int>(b);
  return owner;
}

bool angular(model::JointType t) { return t == model::JointType::Hinge || t == model::JointType::Ball; }

nlohmann::ordered_json to_json(const model::ModelSpec& s) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["name"] = s.name;
  j["file"] = s.source_file;
  ordered_json bodies = ordered_json::array();
  for (size_t b = 0; b < s.bodies.size(); ++b) {
    const auto& bs = s.bodies[b];
    bodies.push_back({{"index", b},
                      {"name", bs.name},
                      {"parent", bs.parent < 0 ? ordered_json(nullptr) : ordered_json(body_label(s, bs.parent))},
                      {"mass", bs.mass},
                      {"geoms", bs.geoms.size()}});
  }
  j["bodies"] = bodies;
  auto owner = joint_bodies(s);
  ordered_json joints = ordered_json::array();
  for (size_t i = 0; i < s.joints.size(); ++i) {
    const auto& jt = s.joints[i];
    ordered_json o{{"name", jt.name}, {"type", model::to_string(jt.type)}, {"body", body_label(s, owner[i])},
                   {"limited", jt.limited}};
    if (jt.limited) {
      if (angular(jt.type)) o["range_deg"] = {jt.range_lo * kRadToDeg, jt.range_hi * kRadToDeg};
      else o["range_m"] = {jt.range_lo, jt.range_hi};
    }
    joints.push_back(o);
  }
  j["joints"] = joints;
  j["dof_names"] = model::dof_names(s);
  j["dof_count"] = model::dof_layout(s).size();
  j["velocity_dof_count"] = s.dof_count();
  ordered_json acts = ordered_json::array();
  for (const auto& a : s.actuators)
    acts.push_back({{"name", a.name},
                    {"joint", a.joint >= 0 ? s.joints[a.joint].name : ""},
                    {"gear", a.gear},
                    {"ctrlrange", {a.ctrl_lo, a.ctrl_hi}},
                    {"force_limit", a.force_limit},
                    {"kp", a.kp},
                    {"kd", a.kd}});
  j["actuator_count"] = s.actuators.size();
  j["actuators"] = acts;
  j["total_mass"] = s.total_mass();
  j["standing_height"] = model::standing_height(s);
  j["timestep"] = s.option.timestep;
  j["warnings"] = s.warnings;
  return j;
}

void print_text(const model::ModelSpec& s) {
  char line[512];
  std::cout << "model: " << s.name << " (" << s.source_file << ")\n";
  std::cout << "bodies (" << s.bodies.size() << "):\n";
  for (size_t b = 0; b < s.bodies.size(); ++b) {
    std::snprintf(line, sizeof line, "  %3zu  %-24s parent %-20s mass %9.4f kg\n", b, body_label(s, int(b)).c_str(),
                  body_label(s, s.bodies[b].parent).c_str(), s.bodies[b].mass);
    std::cout << line;
  }
  auto owner = joint_bodies(s);
  std::cout << "joints (" << s.joints.size() << "):\n";
  for (size_t i = 0; i < s.joints.size(); ++i) {
    const auto& jt = s.joints[i];
    std::string range = "unlimited";
    if (jt.type == model::JointType::Free) range = "-";
    else if (jt.limited) {
      char r[96];
      if (angular(jt.type))
        std::snprintf(r, sizeof r, "[%8.2f, %8.2f] deg", jt.range_lo * kRadToDeg, jt.range_hi * kRadToDeg);
      else
        std::snprintf(r, sizeof r, "[%8.4f, %8.4f] m", jt.range_lo, jt.range_hi);
      range = r;
    }
    std::snprintf(line, sizeof line, "  %3zu  %-24s %-6s body %-20s %s\n", i,
                  jt.name.empty() ? ("#" + std::to_string(i)).c_str() : jt.name.c_str(), model::to_string(jt.type),
                  body_label(s, owner[i]).c_str(), range.c_str());
    std::cout << line;
  }
  std::cout << "dofs: " << model::dof_layout(s).size() << " joint dofs (" << s.dof_count()
            << " velocity DoF including free joints)\n";
  std::cout << "actuators: " << s.actuators.size() << "\n";
  std::snprintf(line, sizeof line, "total mass: %.4f kg\nstanding height: %.4f m\ntimestep: %g s\n", s.total_mass(),
                model::standing_height(s), s.option.timestep);
  std::cout << line;
  std::cout << "warnings (" << s.warnings.size() << ")" << (s.warnings.empty() ? "\n" : ":\n");
  for (const auto& w : s.warnings) std::cout << "  " << w << "\n";
}

void run_info(const InfoArgs& a) {
  model::LoadOptions o;
  o.strict = a.strict;
  o.search_paths = a.search_paths;
  o.urdf_floating_base = a.floating_base;
  model::ModelSpec s;
  try {
    s = model::load_model(a.path, o);
  } catch (const model::ModelError& e) {
    throw CliError(kBadInput, e.what());
  }
  // Names come from the file: invalid UTF-8 is replaced (U+FFFD), never a JSON exception.
  if (a.json) std::cout << to_json(s).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  else print_text(s);
}

}  // namespace

void add_info_command(CLI::App& app) {
  auto args = std::make_shared<InfoArgs>();
  auto* cmd = app.add_subcommand("info", "Describe a model file (MJCF or URDF): bodies, joints, DoF, masses, height");
  cmd->add_option("MODEL", args->path, "model file (.xml MJCF or .urdf)")->required();
  cmd->add_flag("--json", args->json, "print JSON instead of text");
  cmd->add_flag("--strict", args->strict, "treat importer warnings (unsupported features) as errors");
  cmd->add_option("--search-path", args->search_paths, "extra directories for package:// and relative meshes");
  cmd->add_flag("--floating-base", args->floating_base, "URDF: give the root link a free joint");
  cmd->footer("Exit codes: 0 ok, 3 the model file is invalid (the message names file, line and element).");
  cmd->callback([args] { run_info(*args); });
}

}  // namespace grove::cli
