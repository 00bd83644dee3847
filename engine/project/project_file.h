// Project files: one TOML file (schema version 1) names everything a run needs —
// model, task, instruction, reward author, scorer, solver, budgets, seeds and
// outputs. `grove run PROJECT` executes it; the studio opens, edits and saves the
// same file. Every section is a config struct whose defaults live in its visit()
// (config_fields.h), so load(save(p)) == p and unknown keys are errors.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/project/config_fields.h"
#include "engine/project/project_error.h"
#include "engine/project/registry.h"
#include "engine/project/solver_sections.h"
#include "engine/robot/robot_config.h"
#include "engine/sim/world.h"

namespace grove::project {

inline constexpr int kSchemaVersion = 1;

struct ModelSection {
  std::string path = "../models/humanoid15.xml";  // relative to the project file
  bool strict = false;                           // model warnings become errors
  template <class V> void visit(V& v) {
    v.field("path", path, "model file (MJCF .xml or URDF .urdf), relative to the project file");
    v.field("strict", strict, "treat unsupported model features as errors");
  }
};

struct TaskSection {
  std::string name = "skill";
  std::string instruction = "raise both arms above your head";
  double episode_seconds = 10.0;
  std::string target_pose;  // pose JSON for the hold task; empty = the model's defined pose
  std::string pose_library;  // walk task: start poses from images (grove pose --library)
  std::string pose_image;    // skill task: the reward is "hold the pose of this photo"
  std::string pose_detector = "movenet-lightning";
  template <class V> void visit(V& v) {
    v.field("name", Choice{&name, registry_names("task")},
            "task: skill (instruction reward), hold, ant_forward, cartpole");
    v.field("instruction", instruction, "the open-vocabulary instruction (skill task)");
    v.field("episode_seconds", episode_seconds, "episode length in simulated seconds");
    v.field("target_pose", target_pose, "pose JSON to hold (hold task), relative to the project file");
    v.field("pose_library", pose_library,
            "walk task: pose library JSON of image-derived start poses (grove pose --library), relative to the project file");
    v.field("pose_image", pose_image,
            "skill task: a photo of a person; the reward becomes 'hold this pose' (its joint angles) instead of "
            "the instruction's, with the posture and balance terms; relative to the project file");
    v.field("pose_detector", pose_detector, "detector for pose_image (grove pose --detector names)");
  }
};

struct SimSection {
  int64_t seed = 1;
  double control_hz = 30.0;
  double physics_hz = 120.0;
  bool deterministic = true;  // one stepping thread: same seed, same numbers
  int workers = 1;
  int num_envs = 8;
  int solver_iterations = sim::WorldOptions{}.solver_iterations;
  template <class V> void visit(V& v) {
    v.field("seed", seed, "random seed for everything in the run");
    v.field("control_hz", control_hz, "policy / planner rate");
    v.field("physics_hz", physics_hz, "physics rate (substeps = physics_hz / control_hz)");
    v.field("deterministic", deterministic, "reproducible mode: one stepping thread");
    v.field("workers", workers, "worker threads for parallel mode");
    v.field("num_envs", num_envs, "parallel environments for training");
    v.field("solver_iterations", solver_iterations,
            "ODE QuickStep iterations per physics step: fewer are faster and leave more joint drift "
            "(grove bench physics measures both)");
  }
};

// The upright assist is a crutch: off by default, and where a project turns it on every
// report shows its mean and max torque as a share of body weight x standing height, and
// the run's assist check fails above max_share.
struct AssistSection {
  bool upright = false;
  double kp = 0.0;  // 0 = the task's default gains
  double kd = 0.0;
  double max_share = 0.05;  // limit on the mean assist torque / (m g h)
  template <class V> void visit(V& v) {
    v.field("upright", upright, "virtual pelvis torque toward upright: a reported crutch, off by default");
    v.field("kp", kp, "assist stiffness, N m / rad (0 = the task default)");
    v.field("kd", kd, "assist damping, N m s / rad (0 = the task default)");
    v.field("max_share", max_share,
            "the assist check fails when the mean assist torque exceeds this share of body weight x standing height");
  }
};

struct OutputSection {
  std::string dir = "../runs";  // relative to the project file
  bool video = true;
  std::vector<std::string> styles{"sim", "studio"};
  int video_size = 480;
  template <class V> void visit(V& v) {
    v.field("dir", dir, "where run folders are created, relative to the project file");
    v.field("video", video, "write videos of the result");
    v.field("styles", styles, "render styles for videos: sim, studio");
    v.field("video_size", video_size, "video height in pixels (width = 4/3 of it)");
  }
};

struct Project {
  int schema = kSchemaVersion;
  std::string name = "untitled";
  std::string description;
  ModelSection model;
  TaskSection task;
  SimSection sim;
  AssistSection assist;
  OutputSection output;
  RewardSection reward;
  LlmSection llm;
  ScorerSection scorer;
  SolverSection solver;
  robot::RobotConfig robot;  // PD rates, gains, default pose, policy adapter (grove robot)

  std::string file;  // where it was loaded from (not serialised)

  template <class V> void visit(V& v) {
    v.field("schema", schema, "project schema version (1)");
    v.field("name", name, "project name");
    v.field("description", description, "free text");
    v.section("model", model);
    v.section("task", task);
    v.section("sim", sim);
    v.section("assist", assist);
    v.section("output", output);
    v.section("reward", reward);
    v.section("llm", llm);
    v.section("scorer", scorer);
    v.section("solver", solver);
    v.section("robot", robot);
  }

  // Paths in the project resolved against the project file's folder.
  std::string resolve(const std::string& relative) const;
};

// Parse errors, unknown keys, wrong types and bad values throw ProjectError
// naming file:line and the dotted key.
Project load_project(const std::string& path);
Project parse_project(const std::string& text, const std::string& virtual_path);
// TOML text of the whole project (every field).
std::string to_toml(const Project& project);
// Atomic: writes PATH.tmp, fsyncs, renames.
void save_project(const Project& project, const std::string& path);
// Semantic checks beyond types (rates, counts, files that must exist). Returns
// human-readable problems, empty when fine.
std::vector<std::string> check_project(const Project& project);

}  // namespace grove::project
