// The task registry: names, descriptions and a factory. The project registry, the CLI, the
// studio and the tests read this list (a test walks it).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/env/character_env.h"

namespace grove::model { struct ModelSpec; }

namespace grove::env {

struct TaskConfig {
  std::string task = "hold";
  // Model file (MJCF/URDF); empty = the task's default model. Relative paths are tried
  // as given, then against the source tree.
  std::string model;
  std::shared_ptr<const model::ModelSpec> spec;  // preloaded model (wins over `model`)
  double control_hz = 0.0;   // 0 = the task's default
  double physics_hz = 0.0;   // 0 = the task's default
  int max_steps = 0;         // 0 = the task's default
  sim::WorldOptions world;   // whole, as its owner (sim/world.h) defines and checks it
  ActionMode action_mode = ActionMode::PdTargets;  // tasks on motor models use Torques anyway
  bool upright_assist = false;
  sim::UprightAssistGains assist;  // whole, defaults and check in sim/upright_assist.h
  std::vector<double> target_pose;           // hold: empty = the defined pose
  std::shared_ptr<BatchReward> reward;       // skill: required
  std::string pose_library;                  // walk: reset poses (grove pose --library), empty = neutral
};

struct TaskInfo {
  std::string name;
  std::string description;
  std::string default_model;   // path relative to the source tree
  double control_hz = 30.0;
  double physics_hz = 120.0;
  int max_steps = 300;
  bool needs_reward = false;   // skill
};

const std::vector<TaskInfo>& task_list();
const TaskInfo* find_task(const std::string& name);  // null when unknown
// Builds the task; throws std::invalid_argument (unknown task, wrong model) naming the problem.
std::unique_ptr<Env> make_task(const TaskConfig& config);
// Resolves a model path as make_task does (as given, then under the source tree).
std::string resolve_model_path(const std::string& path);

}  // namespace grove::env
