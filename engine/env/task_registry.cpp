#include "engine/env/task_registry.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "engine/env/tasks.h"
#include "engine/env/walk_env.h"
#include "engine/model/model_loader.h"

namespace grove::env {

const std::vector<TaskInfo>& task_list() {
  static const std::vector<TaskInfo> tasks = {
      {"hold", "Keep a target pose (default: standing). Reward: exp-normalised pose tracking + alive; "
               "ends when the pelvis drops below 80% of its start height.",
       "models/humanoid15.xml", 30.0, 120.0, 300, false},
      {"ant_forward", "Ant running forward (+x). Reward and expert reward: forward velocity "
                      "(seed 000 C.2), plus alive and control cost.",
       "models/ant.xml", 20.0, 100.0, 500, false},
      {"cartpole", "Balance a pole on a cart (one motor on the cart). +1 per step until the pole "
                   "passes 12 degrees or the cart leaves the rail.",
       "models/cartpole.xml", 50.0, 100.0, 500, false},
      {"skill", "An instruction's skill: the reward comes from a reward program (BatchReward); "
                "its components are reported per step.",
       "models/humanoid15.xml", 30.0, 120.0, 300, true},
      {"walk", "Seed 001 Task 2: walk forward from image-derived start poses (task.pose_library). PD "
               "position control, reward forward velocity - upright - energy - action + alive; ends on "
               "a fall (base < 0.5 m, roll/pitch > 1.2 rad).",
       "models/walker16.xml", 60.0, 240.0, 2000, false},
  };
  return tasks;
}

const TaskInfo* find_task(const std::string& name) {
  for (const TaskInfo& t : task_list())
    if (t.name == name) return &t;
  return nullptr;
}

std::string resolve_model_path(const std::string& path) {
  if (std::ifstream(path).good()) return path;
#ifdef GROVE_SOURCE_DIR
  if (!path.empty() && path[0] != '/') {
    std::string p = std::string(GROVE_SOURCE_DIR) + "/" + path;
    if (std::ifstream(p).good()) return p;
  }
#endif
  return path;
}

namespace {

// The walk task (WalkEnv): rates from the config, the pose library read and checked against
// the joint map.
std::unique_ptr<Env> make_walk_task(const TaskConfig& config, const TaskInfo& info,
                                    std::shared_ptr<const model::ModelSpec> spec) {
  if (config.upright_assist)
    throw std::invalid_argument("task 'walk' has no upright assist (set assist.upright = false)");
  WalkConfig w;
  const double control_hz = config.control_hz > 0 ? config.control_hz : info.control_hz;
  w.physics_hz = config.physics_hz > 0 ? config.physics_hz : info.physics_hz;
  w.substeps = std::max(1, (int)std::lround(w.physics_hz / control_hz));
  w.max_steps = config.max_steps > 0 ? config.max_steps : info.max_steps;
  w.world = config.world;
  if (!config.pose_library.empty()) {
    PoseLibrary lib;
    try {
      lib = read_pose_library(config.pose_library);
    } catch (const PoseLibraryError& e) {
      throw std::invalid_argument(e.what());
    }
    if (lib.joint_map != w.joint_map) {
      std::string got;
      for (const auto& n : lib.joint_map) got += (got.empty() ? "" : ",") + n;
      throw std::invalid_argument(config.pose_library + ": key 'joint_map': [" + got +
                                  "] is not the walk task's joint map (the seed's 16 joints of walker16)");
    }
    w.poses = std::move(lib.poses);
  }
  return std::make_unique<WalkEnv>(std::move(spec), std::move(w));
}

}  // namespace

std::unique_ptr<Env> make_task(const TaskConfig& config) {
  const TaskInfo* info = find_task(config.task);
  if (!info) {
    std::string names;
    for (const TaskInfo& t : task_list()) names += (names.empty() ? "" : ", ") + t.name;
    throw std::invalid_argument("unknown task '" + config.task + "' (known: " + names + ")");
  }
  std::shared_ptr<const model::ModelSpec> spec = config.spec;
  if (!spec) {
    std::string path = resolve_model_path(config.model.empty() ? info->default_model : config.model);
    spec = std::make_shared<const model::ModelSpec>(model::load_model(path));
  }
  if (config.task == "walk") return make_walk_task(config, *info, std::move(spec));
  CharacterEnvConfig c;
  c.control_hz = config.control_hz > 0 ? config.control_hz : info->control_hz;
  c.physics_hz = config.physics_hz > 0 ? config.physics_hz : info->physics_hz;
  c.max_steps = config.max_steps > 0 ? config.max_steps : info->max_steps;
  c.action_mode = config.action_mode;
  // The structs travel whole; their owners say what is valid (checked once, here at the door).
  if (const std::string why = sim::check_world_options(config.world); !why.empty())
    throw std::invalid_argument("task world: " + why);
  if (const std::string why = sim::check_assist_gains(config.assist); !why.empty())
    throw std::invalid_argument("task assist: " + why);
  c.world = config.world;
  c.upright_assist = config.upright_assist;
  c.assist = config.assist;
  // Motor-only models (no PD gains) are driven by torques.
  bool any_pd = false;
  for (const auto& a : spec->actuators) any_pd = any_pd || a.kp > 0;
  if (!any_pd) c.action_mode = ActionMode::Torques;

  if (config.task == "hold") return std::make_unique<HoldTask>(spec, c, config.target_pose);
  if (config.task == "ant_forward") return std::make_unique<AntForwardTask>(spec, c);
  if (config.task == "cartpole") {
    c.init_noise = 0.0;  // the task randomises its own start
    return std::make_unique<CartpoleTask>(spec, c);
  }
  if (config.task == "skill") return std::make_unique<SkillTask>(spec, c, config.reward);
  throw std::invalid_argument("task '" + config.task + "' is listed but has no factory");
}

}  // namespace grove::env
