// Render jobs shared by `grove render` and `grove render --batch`: what to render (poses,
// trajectories) x how (styles, cameras, size) -> PNG files, MP4s, contact sheets, and a
// manifest.jsonl. A library of its own (grove_media) so the tests drive it without the CLI binary.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/model/body_state.h"
#include "engine/model/model_spec.h"
#include "app/media/batch_shard.h"
#include "render/gl_renderer.h"

namespace grove::render {

// An input file (states CSV, pose, batch file) is invalid: the CLI maps it to exit code 3. A
// std::invalid_argument, so callers that catch that keep working.
struct RenderInputError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};


// Trajectory of body states, one [bodies x kBodyStateWidth] row per frame.
struct Trajectory {
  std::vector<std::vector<float>> frames;
  std::vector<double> times;  // seconds, when the file has them
};
// Reads a trajectory CSV (engine/sim/state_csv.h, as `grove sim --out` writes it) and checks
// its bodies against the model. Throws std::invalid_argument naming file, line and column.
Trajectory read_states_csv(const std::string& path, const model::ModelSpec& spec);

// "zero" (or "") = the defined pose; otherwise a pose JSON file (engine/model/pose_file.h).
std::vector<float> pose_states(const model::ModelSpec& spec, const std::string& pose);

// Parses the size option: "224" -> 224x224, "640x480" -> 640x480; checks it (check_frame_size).
void parse_size(const std::string& text, int* width, int* height);

// Expands camera names into concrete views: "ring:5" -> 5 views, others -> one.
struct CameraView {
  std::string camera;  // as given, e.g. "ring:5"
  int view = 0;
  std::string label() const;  // "ring:5/2" or the name; also used in file names
};
// Validates every name against the model (UnknownCamera lists valid names).
std::vector<CameraView> expand_cameras(const std::vector<std::string>& names, const model::ModelSpec& spec);

struct BatchItem {
  std::string source;  // "pose:NAME" or "trajectory:NAME"
  std::string pose;    // pose name, or "NAME@FRAME" for a trajectory frame
  Style style = Style::Sim;
  CameraView camera;
  std::string path;    // relative to the output folder
  std::vector<float> states;
};

struct BatchSpec {
  std::string model_path;
  std::string out_dir;
  int width = 224, height = 224;
  std::vector<Style> styles{Style::Sim, Style::Studio};
  std::vector<std::string> cameras{"ring:5"};
  struct PoseEntry { std::string name, file; };
  struct TrajectoryEntry { std::string name, states; int every = 1; };
  std::vector<PoseEntry> poses;
  std::vector<TrajectoryEntry> trajectories;
};

// Reads a batch TOML (paths relative to it):
//   model = "../models/humanoid15.xml"   out = "renders"   size = 224 (or "640x480")
//   styles = ["sim", "studio"]           cameras = ["ring:5", "track"]
//   [[pose]]        name = "zero"   file = "zero" | "pose.json"
//   [[trajectory]]  name = "walk"   states = "walk.csv"   every = 10
// Unknown keys, bad types, sizes, styles -> std::invalid_argument naming the file.
BatchSpec load_batch(const std::string& path);

struct BatchResult {
  int rendered = 0;
  int skipped = 0;  // already on disk from an earlier run
  std::string manifest;
};
// Renders every item not yet on disk (images are written atomically, so an interrupted run
// resumes where it stopped), then writes out_dir/manifest.jsonl with one line per image in
// a fixed order: {"source","pose","style","camera","path"}. progress(done, total) is
// called after each item. A shard (batch_shard.h) renders only its items and writes
// its own manifest (shard_manifest_name).
BatchResult run_batch(const BatchSpec& spec, const std::function<void(int, int)>& progress = {},
                      const Shard& shard = {});

}  // namespace grove::render
