#include "engine/project/project_file.h"



#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/model/input_file.h"
#include "engine/model/toml_bounds.h"
#include "engine/project/run_folder.h"
#include "engine/project/settings_check.h"
#include "engine/project/toml_binding.h"
#include "engine/project/toml_text.h"
#include "engine/sim/upright_assist.h"
#include "engine/sim/world.h"

namespace grove::project {

namespace fs = std::filesystem;

std::string Project::resolve(const std::string& relative) const {
  if (relative.empty()) return relative;
  fs::path p(relative);
  if (p.is_absolute() || file.empty()) return p.lexically_normal().string();
  return (fs::path(file).parent_path() / p).lexically_normal().string();
}

Project parse_project(const std::string& text, const std::string& virtual_path) {
  // Size and nesting are checked first: toml++ recurses without a depth limit.
  try {
    model::check_toml_bounds(text, virtual_path);
  } catch (const model::InputFileError& e) {
    throw ProjectError(e.what());
  }
  toml::table table;
  try {
    table = toml::parse(text, virtual_path);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << virtual_path << ":" << e.source().begin.line << ":" << e.source().begin.column
        << ": TOML syntax error: " << e.description();
    throw ProjectError(msg.str());
  }
  Project p;
  p.file = virtual_path;
  // The schema version decides how the rest is read: check it first.
  if (const toml::node* s = table.get("schema")) {
    auto v = s->value_exact<int64_t>();
    if (!v) throw ProjectError(where(virtual_path, s) + ": schema: expected an integer");
    if (*v != kSchemaVersion)
      throw ProjectError(where(virtual_path, s) + ": schema: version " + std::to_string(*v) +
                         " is not supported (this grove reads version " +
                         std::to_string(kSchemaVersion) + ")");
  } else {
    throw ProjectError(virtual_path + ": missing 'schema = 1' (the project schema version)");
  }
  TomlReader reader(table, virtual_path, "");
  p.visit(reader);
  reader.reject_unknown();
  return p;
}

Project load_project(const std::string& path) {
  std::string text;
  try {
    text = model::read_input_file(path, model::kMaxTomlBytes, "project file");
  } catch (const model::InputFileError& e) {
    throw ProjectError(e.what());
  }
  if (text.find('\0') != std::string::npos)
    throw ProjectError(path + ": not a text file (contains NUL bytes)");
  return parse_project(text, path);
}

namespace {

// Drops string keys that are empty both here and in the defaults (`program = ''` says
// nothing a reader would not assume); the file still loads to the same structs.
void drop_empty_defaults(toml::table& t, const toml::table& defaults) {
  std::vector<std::string> drop;
  for (auto& [k, node] : t) {
    const toml::node* d = defaults.get(k.str());
    if (auto* sub = node.as_table()) {
      if (d && d->as_table()) drop_empty_defaults(*sub, *d->as_table());
    } else if (auto* s = node.as_string()) {
      const toml::value<std::string>* ds = d ? d->as_string() : nullptr;
      if (s->get().empty() && ds && ds->get().empty()) drop.push_back(std::string(k.str()));
    }
  }
  for (const auto& k : drop) t.erase(k);
}

}  // namespace

std::string to_toml(const Project& project) {
  Project copy = project;
  toml::table table;
  TomlWriter writer(table);
  copy.visit(writer);
  Project defaults;
  toml::table default_table;
  TomlWriter default_writer(default_table);
  defaults.visit(default_writer);
  drop_empty_defaults(table, default_table);
  std::ostringstream out;
  out << "# Grove Studio project (schema " << kSchemaVersion << "). Run: grove run <this file>\n";
  out << toml::toml_formatter(table);
  out << "\n";
  // Floats in their shortest round-trip form (0.7, not 0.69999999999999996).
  return shortest_floats(out.str());
}

void save_project(const Project& project, const std::string& path) {
  write_file_atomic(path, to_toml(project));
}

std::vector<std::string> check_project(const Project& p) {
  std::vector<std::string> problems;
  // The file again, parsed (bounded) only for the lines of the keys the messages name.
  toml::table doc;
  bool have_doc = false;
  if (!p.file.empty()) {
    try {
      std::string text = model::read_input_file(p.file, model::kMaxTomlBytes, "project file");
      model::check_toml_bounds(text, p.file);
      doc = toml::parse(text, p.file);
      have_doc = true;
    } catch (const std::exception&) {
      // a project built in memory or a file gone since: messages without lines
    }
  }
  auto bad = [&](const std::string& key, const std::string& what) {
    std::string loc = p.file;
    if (have_doc) {
      toml::node_view<toml::node> n = doc.at_path(key);
      if (n) loc += ":" + std::to_string(n.node()->source().begin.line);
    }
    problems.push_back(loc + ": " + key + ": " + model::quote_for_message(what, 300));
  };
  // Files a run reads: regular files only (a FIFO or /dev/zero would hang or fill the memory).
  auto regular = [&](const std::string& key, const std::string& path) {
    std::error_code ec;
    fs::file_status st = fs::status(path, ec);
    if (ec || !fs::exists(st)) bad(key, "file not found: " + path);
    else if (!fs::is_regular_file(st)) bad(key, "not a regular file: " + path);
  };
  std::error_code ec;
  std::string model = p.resolve(p.model.path);
  if (p.model.path.empty()) bad("model.path", "is empty");
  else regular("model.path", model);
  if (p.sim.physics_hz <= 0 || p.sim.physics_hz > 100000) bad("sim.physics_hz", "must be in (0, 100000]");
  if (p.sim.physics_hz > 0 && p.sim.control_hz > 0) {
    double ratio = p.sim.physics_hz / p.sim.control_hz;
    if (ratio < 1.0 || std::abs(ratio - std::round(ratio)) > 1e-6)
      bad("sim.physics_hz", "must be a whole multiple of sim.control_hz");
  }
  if (p.sim.workers < 1 || p.sim.workers > 256) bad("sim.workers", "must be in [1, 256]");
  if (p.sim.num_envs < 1 || p.sim.num_envs > 65536) bad("sim.num_envs", "must be in [1, 65536]");
  {
    // The owner's check (sim/world.h) on the struct every stage will receive.
    sim::WorldOptions w;
    w.solver_iterations = p.sim.solver_iterations;
    if (const std::string why = sim::check_world_options(w); !why.empty()) bad("sim.solver_iterations", why);
  }
  if (p.task.name == "skill" && p.task.instruction.empty()) bad("task.instruction", "the skill task needs an instruction");
  if (!p.task.target_pose.empty()) regular("task.target_pose", p.resolve(p.task.target_pose));
  if (!p.task.pose_library.empty()) regular("task.pose_library", p.resolve(p.task.pose_library));
  if (!p.task.pose_image.empty()) {
    regular("task.pose_image", p.resolve(p.task.pose_image));
    if (p.task.name != "skill") bad("task.pose_image", "a pose photo is a reward for the skill task");
    if (!p.reward.program.empty()) bad("task.pose_image", "give either reward.program or task.pose_image");
  }
  if (p.output.video_size < 16 || p.output.video_size > 4096 || p.output.video_size % 2)
    bad("output.video_size", "must be even and in [16, 4096]");
  for (const auto& s : p.output.styles)
    if (s != "sim" && s != "studio") bad("output.styles", "unknown style '" + s + "' (sim, studio)");
  {
    sim::UprightAssistGains g;  // the file's 0 means the default (project::assist_gains)
    if (p.assist.kp != 0) g.kp = p.assist.kp;
    if (p.assist.kd != 0) g.kd = p.assist.kd;
    if (const std::string why = sim::check_assist_gains(g); !why.empty()) bad("assist." + why.substr(0, why.find(' ')), why);
  }
  if (!(p.assist.max_share >= 0 && p.assist.max_share <= 1)) bad("assist", "max_share must be in [0, 1]");
  if (!p.reward.program.empty()) regular("reward.program", p.resolve(p.reward.program));
  for (const auto& [name, w] : p.reward.component_weights)
    if (std::fabs(w) > 1000) bad("reward.component_weights." + name, "must be in [-1000, 1000]");
  check_settings(p, bad);
  try {
    plan::validate(p.solver.mpc);
  } catch (const std::exception& e) {
    bad("solver.mpc", e.what());
  }
  if (p.llm.config.api_key_env.find_first_of(" =$") != std::string::npos)
    bad("llm.api_key_env", "must be the NAME of an environment variable (the key itself never goes in a project)");
  return problems;
}

}  // namespace grove::project
