// Media of a finished run: result videos in each requested style (MP4 read back,
// plus a contact sheet) and plots (return / reward over training or time, and each
// component). Paths are added to RunResult::media relative to the run folder. Here, not in
// render/, because it reads the engine's RunResult: the renderer stays below engine/project.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/model/model_spec.h"
#include "engine/project/run_result.h"

namespace grove::cli {

struct RunMediaOptions {
  std::vector<std::string> styles{"sim", "studio"};
  bool video = true;
  int height = 480;              // width = 4/3 height, rounded to even
  std::string camera = "track";
  std::string backend;           // headless GL backend, "" = default
  int max_video_frames = 600;    // longer trajectories are subsampled evenly
};

// Plots never need GL; videos do. A missing GL backend or mannequin is reported in
// result.messages and the plots are still written (the run's numbers are never lost).
void write_run_media(const model::ModelSpec& spec, project::RunResult& result, const RunMediaOptions& options,
                     const std::function<void(const std::string&, int, int)>& progress = {});

// Plots only (used by write_run_media; public for tests and `grove play`).
void write_run_plots(project::RunResult& result);

}  // namespace grove::cli
