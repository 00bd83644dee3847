#include "engine/project/sweep.h"

#include <toml++/toml.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "engine/project/project_error.h"
#include "engine/project/project_file.h"
#include "engine/project/toml_binding.h"

namespace grove::project {

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_atomic(const fs::path& p, const std::string& text) {
  const fs::path tmp = p.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) throw ProjectError("cannot write " + tmp.string());
  }
  fs::rename(tmp, p);
}

std::string value_text(const toml::node& n) {
  std::ostringstream s;
  n.visit([&](const auto& v) { s << v; });
  return s.str();
}

// The project keys that hold paths relative to the project file: absolute in a job's copy.
const char* const kPathKeys[][2] = {{"model", "path"},           {"reward", "program"},       {"robot", "policy"},
                                    {"task", "pose_image"},      {"task", "pose_library"},    {"task", "target_pose"},
                                    {"track", "library"}};

// Sets a dotted key (tables created on the way) to the TOML value in `text`.
void set_dotted(toml::table& root, const std::string& key, const std::string& text, const std::string& where) {
  toml::table* t = &root;
  std::string rest = key;
  for (size_t dot; (dot = rest.find('.')) != std::string::npos;) {
    const std::string part = rest.substr(0, dot);
    rest = rest.substr(dot + 1);
    if (!t->contains(part)) t->insert(part, toml::table{});
    t = (*t)[part].as_table();
    if (!t) throw ProjectError(where + ": settings key '" + key + "': '" + part + "' is not a table in the project");
  }
  toml::table v;
  try {
    v = toml::parse("v = " + text);
  } catch (const toml::parse_error& e) {
    throw ProjectError(where + ": settings key '" + key + "': value " + text + " is not TOML: " + std::string(e.description()));
  }
  t->insert_or_assign(rest, *v.get("v"));
}

}  // namespace

SweepSpec load_sweep(const std::string& path) {
  toml::table t;
  try {
    t = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw ProjectError(path + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  SweepSpec s;
  s.file = path;
  const fs::path dir = fs::absolute(path).parent_path();
  auto fail = [&](const toml::node* n, const std::string& key, const std::string& what) {
    throw ProjectError(where(path, n) + ": " + key + ": " + what);
  };
  for (const auto& [k, n] : t) {
    const std::string key(k.str());
    if (key == "project" || key == "name" || key == "out" || key == "command") {
      if (!n.is_string()) fail(&n, key, "expected a string");
      const std::string v = *n.value<std::string>();
      if (key == "project") s.project = fs::weakly_canonical(dir / v).string();
      if (key == "name") s.name = v;
      if (key == "out") s.out_dir = (dir / v).lexically_normal().string();
      if (key == "command") {
        if (v != "run" && v != "train") fail(&n, key, "'" + v + "' is not one of: run, train");
        s.command = v;
      }
    } else if (key == "iterations") {
      if (!n.is_integer() || *n.value<int64_t>() < 1) fail(&n, key, "expected an integer >= 1");
      s.iterations = *n.value<int64_t>();
    } else if (key == "instructions" || key == "seeds") {
      const toml::array* a = n.as_array();
      if (!a || a->empty()) fail(&n, key, "expected a non-empty array");
      for (const auto& e : *a) {
        if (key == "seeds") {
          if (!e.is_integer() || *e.value<int64_t>() < 0) fail(&e, key, "seeds are integers >= 0");
          s.seeds.push_back(*e.value<int64_t>());
        } else {
          if (!e.is_string() || e.value<std::string>()->empty()) fail(&e, key, "instructions are non-empty strings");
          s.instructions.push_back(*e.value<std::string>());
        }
      }
    } else if (key == "settings") {
      const toml::table* st = n.as_table();
      if (!st) fail(&n, key, "expected a table of key = [values]");
      for (const auto& [sk, sv] : *st) {
        const std::string skey(sk.str());
        const toml::array* a = sv.as_array();
        if (!a || a->empty()) fail(&sv, "settings." + skey, "expected a non-empty array of values");
        std::vector<std::string> vals;
        for (const auto& e : *a) vals.push_back(value_text(e));
        s.settings.emplace_back(skey, vals);
      }
    } else {
      fail(&n, key, "unknown key (valid: project, name, out, command, iterations, instructions, seeds, settings)");
    }
  }
  if (s.project.empty()) throw ProjectError(path + ": 'project' (the base project file) is required");
  if (!fs::exists(s.project)) throw ProjectError(path + ": project: " + s.project + " does not exist");
  if (s.name.empty()) s.name = fs::path(path).stem().string();
  if (s.out_dir.empty()) s.out_dir = (dir / "sweeps" / s.name).lexically_normal().string();
  return s;
}

std::vector<SweepJob> expand_sweep(const SweepSpec& s) {
  toml::table base;
  try {
    base = toml::parse_file(s.project);
  } catch (const toml::parse_error& e) {
    throw ProjectError(s.project + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  const fs::path pdir = fs::path(s.project).parent_path();
  for (const auto& k : kPathKeys) {
    toml::table* sec = base[k[0]].as_table();
    if (!sec) continue;
    if (auto* v = sec->get_as<std::string>(k[1]); v && !v->get().empty() && fs::path(v->get()).is_relative())
      sec->insert_or_assign(k[1], (pdir / v->get()).lexically_normal().string());
  }
  // The cartesian product, the last dimension varying fastest.
  std::vector<std::string> instr = s.instructions.empty() ? std::vector<std::string>{""} : s.instructions;
  std::vector<int64_t> seeds = s.seeds.empty() ? std::vector<int64_t>{-1} : s.seeds;
  size_t combos = 1;
  for (const auto& st : s.settings) combos *= st.second.size();
  std::vector<SweepJob> jobs;
  for (const auto& in : instr)
    for (int64_t seed : seeds)
      for (size_t c = 0; c < combos; ++c) {
        SweepJob j;
        j.index = static_cast<int>(jobs.size());
        char name[32];
        std::snprintf(name, sizeof name, "job-%03d", j.index);
        j.dir = (fs::path(s.out_dir) / name).string();
        j.project_file = (fs::path(j.dir) / "project.toml").string();
        j.instruction = in;
        j.seed = seed;
        size_t rest = c;
        for (size_t k = s.settings.size(); k-- > 0;) {
          const auto& vals = s.settings[k].second;
          j.settings.insert(j.settings.begin(), {s.settings[k].first, vals[rest % vals.size()]});
          rest /= vals.size();
        }
        toml::table t = base;
        const std::string where = s.file + ": job " + std::to_string(j.index);
        if (!in.empty()) {
          std::ostringstream quoted;
          quoted << toml::value<std::string>(in);
          set_dotted(t, "task.instruction", quoted.str(), where);
        }
        if (seed >= 0) set_dotted(t, "sim.seed", std::to_string(seed), where);
        if (s.iterations > 0) set_dotted(t, "solver.iterations", std::to_string(s.iterations), where);
        set_dotted(t, "output.dir", "\"runs\"", where);
        for (const auto& [k, v] : j.settings) set_dotted(t, k, v, where);
        if (!in.empty()) j.label += "instruction=\"" + in + "\" ";
        if (seed >= 0) j.label += "seed=" + std::to_string(seed) + " ";
        for (const auto& [k, v] : j.settings) j.label += k + "=" + v + " ";
        if (!j.label.empty()) j.label.pop_back();
        std::ostringstream text;
        text << "# " << s.name << " job " << j.index << " (grove sweep " << s.file << "): " << j.label << "\n" << t << "\n";
        j.project_text = text.str();
        try {
          parse_project(j.project_text, j.project_file);
        } catch (const ProjectError& e) {
          throw ProjectError(where + " (" + j.label + "): " + e.what());
        }
        jobs.push_back(std::move(j));
      }
  return jobs;
}

void write_job(const SweepJob& j) {
  fs::create_directories(j.dir);
  if (fs::exists(j.project_file)) {
    if (read_text(j.project_file) == j.project_text) return;
    throw ProjectError(j.project_file + " holds another expansion of this job (the sweep file changed): use a new "
                       "'out' folder or remove " + j.dir);
  }
  write_atomic(j.project_file, j.project_text);
}

std::string job_status(const SweepJob& j) {
  const fs::path fin = fs::path(j.dir) / "finished.json";
  if (fs::exists(fin)) {
    try {
      const int code = nlohmann::json::parse(read_text(fin)).value("exit_code", -1);
      return code == 0 || code == 1 ? "done" : "failed";
    } catch (const std::exception&) {
      return "failed";
    }
  }
  return fs::exists(fs::path(j.dir) / "started.json") ? "running" : "pending";
}

void mark_started(const SweepJob& j) {
  fs::create_directories(j.dir);
  fs::remove(fs::path(j.dir) / "finished.json");
  write_atomic(fs::path(j.dir) / "started.json", nlohmann::json{{"job", j.index}, {"label", j.label}}.dump() + "\n");
}

void mark_finished(const SweepJob& j, int code) {
  write_atomic(fs::path(j.dir) / "finished.json", nlohmann::json{{"job", j.index}, {"exit_code", code}}.dump() + "\n");
}

std::string sweep_summary(const SweepSpec& s, const std::vector<SweepJob>& jobs) {
  std::ostringstream table, csv;
  csv << "job,status,label,iterations,best_smoothed_return,eval_mean_return,checks_passed,wall_seconds\n";
  table << std::left << std::setw(5) << "job" << std::setw(9) << "status" << std::setw(11) << "iterations"
        << std::setw(14) << "best_return" << std::setw(14) << "eval_return" << std::setw(8) << "checks" << std::setw(9)
        << "wall_s" << "settings\n";
  auto num = [](const nlohmann::json& j, const char* k) -> std::string {
    if (!j.is_object() || !j.contains(k) || !j[k].is_number()) return "";
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", j[k].get<double>());
    return b;
  };
  for (const auto& job : jobs) {
    const std::string status = job_status(job);
    nlohmann::json report;
    const fs::path runs = fs::path(job.dir) / "runs";
    if (fs::is_directory(runs))
      for (const auto& e : fs::directory_iterator(runs))
        if (fs::exists(e.path() / "report.json")) {
          try {
            report = nlohmann::json::parse(read_text(e.path() / "report.json"));
          } catch (const std::exception&) {
          }
        }
    const nlohmann::json stats = report.is_object() ? report.value("solver_stats", nlohmann::json::object()) : nlohmann::json();
    const nlohmann::json cost = report.is_object() ? report.value("cost", nlohmann::json::object()) : nlohmann::json();
    const std::string checks = report.is_object() && report.contains("passed") ? (report["passed"].get<bool>() ? "pass" : "fail") : "";
    const std::string it = num(stats, "iterations"), best = num(stats, "best_smoothed_return"),
                      eval = num(stats, "eval_mean_return"), wall = num(cost, "wall_seconds");
    table << std::left << std::setw(5) << job.index << std::setw(9) << status << std::setw(11) << it << std::setw(14)
          << best << std::setw(14) << eval << std::setw(8) << checks << std::setw(9) << wall << job.label << "\n";
    std::string label = job.label;
    for (auto& c : label)
      if (c == '"') c = '\'';
    csv << job.index << "," << status << ",\"" << label << "\"," << it << "," << best << "," << eval << "," << checks
        << "," << wall << "\n";
  }
  fs::create_directories(s.out_dir);
  write_atomic(fs::path(s.out_dir) / "summary.csv", csv.str());
  return table.str();
}

std::string slurm_script(const SweepSpec& s, int jobs, const std::string& grove) {
  auto q = [](const std::string& v) {  // single-quoted for bash
    std::string o = "'";
    for (char c : v) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return o + "'";
  };
  const std::string logs = (fs::path(s.out_dir) / "slurm").string();
  std::ostringstream o;
  o << "#!/bin/bash\n"
    << "# grove sweep " << s.file << " as a Slurm job array: task N runs job N of the same expansion\n"
    << "# (" << jobs << " jobs in " << s.out_dir << "). Submit: sbatch " << (fs::path(s.out_dir) / "sweep.sbatch").string()
    << "\n# Summary when done: grove sweep " << s.file << " --summary\n"
    << "#SBATCH --job-name=" << "grove-" << s.name << "\n"
    << "#SBATCH --array=0-" << (jobs - 1) << "\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --output=" << logs << "/%A_%a.out\n"
    << "set -euo pipefail\n"
    << "GROVE=\"${GROVE:-" << grove << "}\"\n"
    << "TASK=\"${SLURM_ARRAY_TASK_ID:?run this with sbatch (SLURM_ARRAY_TASK_ID is not set)}\"\n"
    << "mkdir -p " << q(logs) << "\n"
    << "extra=()\n"
    << "if [ \"${GROVE_SWEEP_DRY_RUN:-0}\" = 1 ]; then extra+=(--dry-run); fi\n"
    << "exec \"$GROVE\" sweep " << q(fs::absolute(s.file).string()) << " --task \"$TASK\" ${extra[@]+\"${extra[@]}\"}\n";
  return o.str();
}

}  // namespace grove::project
