// RunResult: everything a finished run hands to its report and media writers
// (plain data; the reward program itself stays in the run folder).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "engine/model/body_state.h"
#include "engine/eval/naturalness.h"
#include "engine/eval/skill_checks.h"

namespace grove::project {

using NamedValues = std::vector<std::pair<std::string, double>>;

// One point of a curve over training (or over simulated time for mpc).
struct CurvePoint {
  double x = 0.0;            // iteration (rl) or simulated seconds (mpc)
  int64_t env_steps = 0;
  double value = 0.0;        // mean episode return (rl) or step reward (mpc)
  NamedValues components;    // mean of every reward component
  bool has_expert = false;
  double expert = 0.0;
};

struct RunResult {
  std::string run_dir;
  std::string project_name;
  std::string instruction;
  std::string task;
  std::string solver;
  std::string model_path;
  // The reward that was optimised (latest version).
  std::string reward_author;
  std::string reward_source;
  std::string reward_provenance;
  std::vector<std::string> reward_rewrites;
  int reward_versions = 1;
  // The result as a trajectory for videos: [frames, bodies, kBodyStateWidth] at frame_dt.
  std::vector<std::string> body_names;
  std::vector<float> trajectory;
  int frames = 0;
  double frame_dt = 1.0 / 30.0;
  // Curves: x label "iteration" (rl) or "time_s" (mpc).
  std::string curve_x = "iteration";
  std::vector<CurvePoint> curve;
  NamedValues final_components;
  bool has_expert = false;
  double expert_final = 0.0;
  double expert_distance = 0.0;   // seed 000 C.2, when has_expert
  // no_fall (unless the skill goes down) and one check per skill of the instruction
  // (eval/skill_checks.h); the run fails when any fails.
  std::vector<eval::SkillCheck> checks;
  // The upright assist (empty when it was off): |torque| per frame (N m), and the torque
  // it is measured against, body weight x standing height (m g h).
  std::vector<float> assist_torque;
  double assist_reference_nm = 0.0;
  // Naturalness figures of the result trajectory (eval/naturalness.h).
  bool has_naturalness = false;
  eval::Naturalness naturalness;
  // Cost.
  double wall_seconds = 0.0;
  double sim_seconds = 0.0;
  double realtime_factor = 0.0;
  int64_t env_steps = 0;
  NamedValues solver_stats;      // rollouts/s, iterations, best return, ...
  std::vector<std::string> messages;
  // Media written by the media stage (paths relative to run_dir).
  std::vector<std::pair<std::string, std::string>> media;  // (kind, path)
};

}  // namespace grove::project
