// Pose2CLIP dataset: (pose input, CLIP image feature) pairs (seed 000 D.1, E.2).
//
// Pose library: poses as body states [bodies x kBodyStateWidth] from
//   - random poses within the joint limits (uniform per dof, seeded),
//   - rollouts (state trajectories, e.g. CSV files of trained runs), kept 1 in
//     `sample_rate` frames (Table A1 uses 1/5),
//   - single pose files,
// then deduplicated: poses whose Euler-angle vectors fall in the same cell of a
// grid of `dedup_cell` radians are kept once (first wins), which downsamples the
// repetitive stretches of motions (D.1).
//
// Builder: every pose is rendered studio style from `views` ring viewpoints
// (camera "ring:5") at 224x224 through the FrameSource, encoded by the CLIP image
// encoder; its feature is the unit mean of the unit view features. Pairs are
// written in shards (shard_00000.bin: float32 rows [input_dim + feature_dim],
// little endian) listed in manifest.json with counts and SHA-256. A rerun with
// the same library resumes after the last complete shard. Progress on stderr.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/model/body_state.h"
#include "engine/model/model_spec.h"
#include "engine/reward/frame_source.h"

namespace grove::reward::score {

class ClipModel;

struct PoseSample {
  std::vector<float> body_states;  // [bodies x kBodyStateWidth]
  std::string source;              // "random", "rollout:<name>", "pose:<name>"
};

class PoseLibrary {
 public:
  explicit PoseLibrary(const model::ModelSpec& spec) : spec_(&spec) {}
  // Random poses: each 1-DoF joint uniform in its range (unlimited: +-pi/2),
  // body states computed by the given forward function (e.g. sim::World).
  using ForwardFn = std::function<std::vector<float>(const std::vector<double>& dof_positions)>;
  void add_random(int count, uint64_t seed, const ForwardFn& forward);
  // A rollout [frames x bodies x kBodyStateWidth]; keeps frames 0, rate, 2 rate, ...
  void add_rollout(const std::vector<float>& states, int frames, int sample_rate, const std::string& name);
  void add_pose(const std::vector<float>& body_states, const std::string& name);
  // Removes near duplicates (see above); returns how many were dropped.
  int deduplicate(double cell_rad = 0.05);

  const std::vector<PoseSample>& poses() const { return poses_; }
  size_t size() const { return poses_.size(); }
  // Order-sensitive hash of all poses (resuming checks it).
  std::string fingerprint() const;

 private:
  const model::ModelSpec* spec_;
  std::vector<PoseSample> poses_;
};

struct DatasetOptions {
  std::string out_dir;
  std::string variant = "pose2clip";  // pose2clip (bodies x 3) | pose2clip-m (24 x 3 + 1)
  std::string style = "studio";
  std::string camera = "ring:5";
  int views = 5;
  int image_size = 224;
  int shard_size = 4096;     // pairs per shard
  int batch_size = 32;       // frames per encode_image call
  bool progress = true;      // progress bar on stderr
  std::string clip_model_id;  // recorded in the manifest (name or sha256)
};

struct DatasetSummary {
  int pairs = 0;
  int shards = 0;
  int resumed_pairs = 0;     // pairs found complete from an earlier run
  int input_dim = 0;
  int feature_dim = 0;
  std::string manifest_path;
};

DatasetSummary build_pose2clip_dataset(const model::ModelSpec& spec, const PoseLibrary& library, ClipModel& clip,
                                       FrameSource& frames, const DatasetOptions& options);

// All pairs of a dataset folder (checks the shards' SHA-256 against the manifest).
struct Pose2ClipData {
  int n = 0;
  int input_dim = 0;
  int feature_dim = 0;
  std::string variant;
  std::string model_name;
  std::vector<float> inputs;    // [n, input_dim]
  std::vector<float> features;  // [n, feature_dim], unit rows
};
Pose2ClipData load_pose2clip_dataset(const std::string& dir);

// "\r[#####.....]  512/2000 label" on stderr (no-op when total == 0).
void print_progress(const std::string& label, int64_t done, int64_t total);

}  // namespace grove::reward::score
