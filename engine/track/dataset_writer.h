// The language-action dataset (seed 002 A.3; issue 16 item 5, read by issue 17): successful
// tracking rollouts of every library clip under Table 7 randomisation plus action noise, each
// stored with its clip's descriptions, states and actions.
//
// Layout of a dataset folder:
//   index.json   {"format": "grove-language-action", "version": 1, "robot", "fps",
//                 "joint_names": [29], "keypoint_names": [4], "row_width": 146,
//                 "columns": {"root_pos": [0, 3], ...},      // [offset, count] per field
//                 "summary": {clips, rollouts, successes, success_rate, kept_hours, ...},
//                 "episodes": [{"file": "rollouts/NAME_r03.f32", "clip": NAME, "source",
//                               "descriptions": [...], "rollout": 3, "seed", "frames",
//                               "mean_keypoint_m"}, ...]}
//   rollouts/*.f32  frames x row_width float32, little-endian, row-major, one row per 50 Hz
//                   policy step, after the step:
//     root_pos 3 (world, m) | root_quat 4 (w x y z) | root_linvel 3 (world) |
//     root_angvel 3 (root frame) | gravity 3 (projected, root frame) | q 29 | qd 29 |
//     action 29 (eq. 10: (q_target - q_bar) / alpha, noise included) | q_target 29 (rad) |
//     keypoints 12 (wrists and ankles in the root frame) | ref_frame 1 | time 1 (s)
// Only successful rollouts are written; index.json is written last and atomically, so a
// folder without it is an interrupted run.
#pragma once

#include <string>
#include <vector>

#include "engine/track/track_env.h"
#include "engine/track/track_rollout.h"

namespace grove::track {

inline constexpr int kDatasetRowWidth = 146;

// One row for the step the env just took with policy output `a` (already applied).
std::vector<float> dataset_row(const TrackEnv& env, const std::vector<float>& a);

struct DatasetSummary {
  int clips = 0, rollouts = 0, successes = 0;
  double success_rate = 0, kept_seconds = 0, kept_hours = 0;
  int clips_with_success = 0;
};

class DatasetWriter {
 public:
  DatasetWriter(std::string dir, const TrackEnv& env, double fps);
  // Writes the rollout when it succeeded; counts it either way.
  void add(const Reference& clip, int rollout, uint64_t seed, const ClipOutcome& outcome, const RolloutTrace& trace);
  void note_clip(bool any_success) { summary_.clips += 1, summary_.clips_with_success += any_success; }
  // Writes index.json (atomically) and returns the summary.
  DatasetSummary finish(const std::vector<std::pair<std::string, std::string>>& settings);
  const DatasetSummary& summary() const { return summary_; }

 private:
  std::string dir_;
  std::vector<std::string> joints_;
  std::string robot_;
  double fps_;
  DatasetSummary summary_;
  std::vector<std::string> episodes_;  // JSON text per kept episode
};

}  // namespace grove::track
