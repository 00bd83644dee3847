// Walk evaluation (issue 15 acceptance): a trained policy on the walk task from every pose of
// the project's pose library, deterministic actions, `seconds` of simulated time each (the
// episode is not cut at the training length). A start succeeds when the pelvis travels
// >= min_distance forward (+x) and the character never falls (the env's termination: base
// below 0.5 m or roll / pitch past 1.2 rad).
#pragma once

#include <string>
#include <vector>

namespace grove::project {

struct WalkEvalOptions {
  double seconds = 10.0;
  double min_distance = 1.0;
  std::string out_dir;  // "" = no files; else states_poseN.csv per start and eval.json
};

struct WalkStartOutcome {
  int pose_index = -1;
  std::string source;
  double forward_m = 0;      // pelvis x at the end (or at the fall) minus at the start
  double lateral_m = 0;      // |y| drift
  double seconds_up = 0;     // simulated time before a fall (= seconds when it stays up)
  bool fell = false;
  std::string fall_reason;   // height / roll / pitch / diverged
  double min_height = 0;     // lowest pelvis height
  bool success = false;
  std::string states_csv;
};

struct WalkEvalReport {
  std::string project, checkpoint, algorithm;
  double seconds = 0, min_distance = 0;
  std::vector<WalkStartOutcome> starts;
  int successes = 0;
  double mean_forward_m = 0;
};

// Loads the project (task "walk", a pose library), the policy (a run folder: best, latest,
// latest.prev; a .ckpt file; or "zero": zero actions, the no-policy baseline) and evaluates. Throws ProjectError (bad project, no library, no
// loadable checkpoint: the reasons listed).
WalkEvalReport evaluate_walk(const std::string& project_file, const std::string& policy,
                             const WalkEvalOptions& options);
// The per-start table and the summary line.
std::string walk_eval_table(const WalkEvalReport& report);

}  // namespace grove::project
