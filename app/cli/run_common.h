// What `grove run`, `grove train` and `grove play` share: the CLI's RunObserver
// (a progress bar), media + report writing, and the closing summary.
#pragma once

#include <string>

#include "app/cli/progress.h"
#include "engine/project/project_file.h"
#include "engine/project/run_observer.h"
#include "engine/project/run_result.h"

namespace grove::cli {

class CliRunObserver : public project::RunObserver {
 public:
  explicit CliRunObserver(bool quiet) : bar_(!quiet), quiet_(quiet) {}
  void progress(const std::string& stage, double fraction, const std::string& detail) override {
    bar_.update(stage, fraction, detail);
  }
  void message(const std::string& text) override;
  ProgressBar& bar() { return bar_; }

 private:
  ProgressBar bar_;
  bool quiet_;
};

// Loads a project file, turning ProjectError into a CliError(kBadInput).
project::Project load_project_or_fail(const std::string& path);
// Videos (project output styles), plots, report.json/md; prints the summary. Returns the exit code:
// kOk, or kFailure when a skill check failed.
int finish_run(const project::Project& project, project::RunResult& result, CliRunObserver& observer, bool video);

}  // namespace grove::cli
