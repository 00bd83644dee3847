// Training, evaluating and rolling out the tracking policy (grove track ...): the one place that
// assembles TrackEnvs into a VecEnv and PPO into a Trainer, so the front ends only present.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/model/model_spec.h"
#include "engine/robot/robot_rig.h"
#include "engine/track/reference.h"
#include "engine/track/track_config.h"
#include "engine/track/track_rollout.h"

namespace grove::learn { class Algorithm; struct TrainerStats; }

namespace grove::track {

struct TrackSetup {
  std::shared_ptr<const model::ModelSpec> spec;
  robot::ResolvedRobot robot;
  int solver_iterations = 20;
  TrackConfig config;
  std::shared_ptr<const std::vector<Reference>> library;
};

// Loads the library folder (every clip at the policy rate, with the rig's joints).
TrackSetup make_setup(std::shared_ptr<const model::ModelSpec> spec, robot::ResolvedRobot robot, int solver_iterations,
                      TrackConfig config, const std::string& library_dir);

struct TrainSummary {
  int64_t iterations = 0, env_steps = 0;
  double wall_seconds = 0, mean_episode_return = 0, mean_episode_length = 0;
  std::string checkpoint;  // the newest checkpoint (latest.ckpt)
  bool resumed = false;
};

// PPO (config.ppo) on config.num_envs TrackEnvs into run_dir (metrics.csv, checkpoints/);
// stops at config.max_iterations or after config.budget_minutes of wall time.
TrainSummary train_tracker(const TrackSetup& setup, const std::string& run_dir, bool resume,
                           const std::function<void(const learn::TrainerStats&)>& progress = {});

// The tracker from a checkpoint (throws std::runtime_error naming the file when unusable or
// when its observation/action sizes do not fit TrackEnv).
std::unique_ptr<learn::Algorithm> load_tracker(const std::string& checkpoint);

// Every clip once, from its first frame, under randomisation seeded by config.seed + clip.
// policy null = zero actions (PD on the action base alone, the recorded targets: the baseline).
EvalSummary evaluate(const TrackSetup& setup, learn::Algorithm* policy, const std::vector<int>& clips,
                     const std::function<void(int done, int total)>& progress = {},
                     std::vector<RolloutTrace>* traces = nullptr);

// Reference body states of clip frames (a kinematic world at the clip's root pose and angles).
std::vector<std::vector<float>> reference_states(const TrackSetup& setup, int clip, const std::vector<int>& frames);

}  // namespace grove::track
