// The run report: report.json (machine-readable, everything in RunResult but the
// trajectory) and report.md (for people: settings, the reward program, final
// component values, checks, expert reward, plots and videos by relative path).
#pragma once

#include <string>

#include "engine/project/project_file.h"
#include "engine/project/run_result.h"

namespace grove::project {

std::string report_json(const Project& project, const RunResult& result);
std::string report_markdown(const Project& project, const RunResult& result);
// Writes run_dir/report.json and run_dir/report.md atomically.
void write_report(const Project& project, const RunResult& result);

}  // namespace grove::project
