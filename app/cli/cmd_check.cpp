// grove check PROJECT: validates a project file and everything it names (model,
// pose files, reward program, solver settings) without running it.
#include <CLI/CLI.hpp>

#include <iostream>

#include "app/cli/commands.h"
#include "engine/model/model_loader.h"
#include "engine/project/project_file.h"

namespace grove::cli {

namespace {
int run_check(const std::string& path, bool quiet) {
  project::Project p;
  try {
    p = project::load_project(path);
  } catch (const project::ProjectError& e) {
    throw CliError(kBadInput, e.what());
  }
  std::vector<std::string> problems = project::check_project(p);
  std::string model_path = p.resolve(p.model.path);
  size_t warnings = 0;
  if (problems.empty()) {
    try {
      model::LoadOptions options;
      options.strict = p.model.strict;
      model::ModelSpec spec = model::load_model(model_path, options);
      warnings = spec.warnings.size();
      for (const auto& w : spec.warnings) std::cerr << "warning: " << w << "\n";
    } catch (const model::ModelError& e) {
      problems.push_back(std::string("model: ") + e.what());
    }
  }
  for (const auto& s : problems) std::cerr << "error: " << s << "\n";
  if (!problems.empty()) {
    std::cerr << path << ": " << problems.size() << " problem(s)\n";
    return kBadInput;
  }
  if (!quiet)
    std::cout << path << ": ok (model " << model_path << ", task " << p.task.name << ", "
              << warnings << " model warning(s))\n";
  return kOk;
}
}  // namespace

void add_check_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("check", "Validate a project file and the files it names, without running it");
  auto path = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  cmd->add_option("PROJECT", *path, "project file (.toml)")->required();
  cmd->add_flag("-q,--quiet", *quiet, "print nothing when the project is fine");
  cmd->callback([path, quiet] {
    int rc = run_check(*path, *quiet);
    if (rc != kOk) throw CliError(rc, *path + ": check failed");
  });
}

}  // namespace grove::cli
