// Run folders: every `grove run` writes into its own folder
//   <output.dir>/<project name>-<YYYYmmdd-HHMMSS>[-N]/
// holding a copy of the project (project.toml), the reward program versions, logs,
// checkpoints, the result trajectory, videos and the report.
#pragma once

#include <string>

#include "engine/project/project_file.h"

namespace grove::project {

// Creates a new, empty run folder (never reuses one). `root` overrides
// output.dir when non-empty. Writes project.toml into it.
std::string create_run_folder(const Project& project, const std::string& root = "");
// Writes text to path atomically (temp + fsync + rename). Throws ProjectError.
void write_file_atomic(const std::string& path, const std::string& text);
// A safe folder name from a project name ("My bow!" -> "my-bow").
std::string slug(const std::string& name);

}  // namespace grove::project
