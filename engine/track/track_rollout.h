// One tracking rollout of a whole clip: the tracker (or none: zero actions, i.e. the clip's
// recorded PD targets replayed open-loop under action_base = target) follows clip `clip` from
// its first frame to its last under Table 7 randomisation drawn from `seed`, optionally with
// action noise. Success = no fall and the mean wrist/ankle keypoint error (root frame) over the
// clip below success_keypoint_m.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/track/track_env.h"

namespace grove::learn { class Algorithm; }

namespace grove::track {

struct ClipOutcome {
  std::string name, source;
  bool success = false;
  bool fell = false;
  int frames = 0;            // frames tracked (the clip's length unless it fell)
  int clip_frames = 0;
  double mean_keypoint_m = 0, max_keypoint_m = 0, mean_dof_rms = 0, mean_root_m = 0, max_root_m = 0;
  double seconds = 0;        // simulated
  std::string ended;         // clip end, fell, keypoint error, root error, physics diverged
};

// Per policy step of a rollout (what the dataset stores).
struct RolloutTrace {
  std::vector<std::vector<float>> rows;         // dataset rows (see dataset_writer.h for the layout)
  std::vector<std::vector<float>> body_states;  // tracked robot, every `record_every` steps
  std::vector<int> frames;                      // the reference frame of each body_states entry
};

// policy null = zero actions. trace null = no recording.
ClipOutcome run_clip(TrackEnv& env, learn::Algorithm* policy, int clip, uint64_t seed, double success_keypoint_m,
                     RolloutTrace* trace = nullptr, int record_every = 2);

struct EvalSummary {
  std::vector<ClipOutcome> clips;
  int successes = 0;
  double success_rate = 0;
  double mean_keypoint_m = 0;
};
EvalSummary summarize(std::vector<ClipOutcome> clips);

}  // namespace grove::track
