// grove robot library PROJECT: the sim-to-sim walker as a motion-library source. Runs the
// project's policy under a grid of velocity commands (forward/backward at several speeds,
// turning, sidestepping, standing still) and writes every rollout that did not fall as a
// motion clip (engine/robot/motion_clip.h) with 3-4 templated descriptions, plus index.json.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/progress.h"
#include "engine/env/task_registry.h"
#include "engine/project/project_file.h"
#include "engine/robot/motion_clip.h"
#include "engine/robot/walker_library.h"

namespace grove::cli {

namespace {

namespace fs = std::filesystem;

struct LibraryArgs {
  std::string project;
  std::string out = "runs/motion_library";
  double seconds = 6.0;
  double warmup = 1.0;
  int limit = 0;
  bool quiet = false;
};

void run_library(const LibraryArgs& a) {
  project::Project p;
  try {
    p = project::load_project(a.project);
  } catch (const std::exception& e) {
    throw CliError(kBadInput, e.what());
  }
  model::ModelSpec spec;
  robot::ResolvedRobot rr;
  std::unique_ptr<robot::PolicyAdapter> adapter;
  std::unique_ptr<robot::TorchPolicy> policy;
  try {
    spec = robot::load_robot_model(env::resolve_model_path(p.resolve(p.model.path)), p.robot, p.model.strict);
    rr = robot::resolve_robot(p.robot, spec, p.sim.physics_hz);
    if (p.robot.adapter == "none") throw robot::RobotError("robot.adapter is 'none': the walker source needs a policy");
    adapter = robot::make_adapter(p.robot.adapter, rr);
    policy = robot::TorchPolicy::load(p.resolve(p.robot.policy), adapter->obs_dim(), adapter->act_dim());
  } catch (const std::exception& e) {
    throw CliError(kBadInput, a.project + ": " + e.what());
  }
  robot::RobotRig rig(spec, rr, p.sim.solver_iterations);
  std::vector<robot::WalkerCommand> grid = robot::walker_grid();
  if (a.limit > 0 && a.limit < (int)grid.size()) grid.resize(a.limit);
  fs::create_directories(fs::path(a.out) / "clips");
  nlohmann::json index = nlohmann::json::array();
  int kept = 0;
  double kept_seconds = 0;
  ProgressBar bar(!a.quiet);
  for (size_t i = 0; i < grid.size(); ++i) {
    const auto& c = grid[i];
    bool fell = false;
    robot::MotionClip clip = robot::record_walker_clip(rig, *adapter, *policy, c, a.seconds, a.warmup, &fell);
    clip.descriptions = robot::describe_walk(c, i);
    nlohmann::json e = {{"command", {c.vx, c.vy, c.wz}}, {"fell", fell}, {"descriptions", clip.descriptions}};
    if (!fell) {
      char name[128];
      std::snprintf(name, sizeof name, "%03zu_%s.clip.json", i, robot::walk_slug(c).c_str());
      robot::write_clip(clip, (fs::path(a.out) / "clips" / name).string());
      e["file"] = std::string("clips/") + name;
      e["frames"] = clip.frames();
      ++kept;
      kept_seconds += clip.seconds();
    }
    index.push_back(e);
    bar.update("walker clips", (long)i + 1, (long)grid.size());
  }
  bar.finish();
  nlohmann::json summary = {{"source", "sim2sim_walker"}, {"project", a.project}, {"commands", grid.size()},
                            {"clips", kept}, {"failed", (int)grid.size() - kept},
                            {"seconds_per_clip", a.seconds}, {"warmup_seconds", a.warmup},
                            {"hours", kept_seconds / 3600.0}, {"entries", index}};
  std::ofstream(fs::path(a.out) / "index.json") << summary.dump(2) << "\n";
  std::printf("walker source: %d of %zu commands kept as clips (%zu fell), %.3f h of motion at %.0f Hz\n", kept,
              grid.size(), grid.size() - kept, kept_seconds / 3600.0, rr.physics_hz / rr.policy_every);
  std::printf("library: %s/index.json, %s/clips/*.clip.json (not mirrored; other sources not built yet)\n",
              a.out.c_str(), a.out.c_str());
}

struct ClipArgs {
  std::vector<std::string> files;
  int joints = 29;
};

// Reads every clip fully (the checks of read_clip) and prints one line per file.
void check_clips(const ClipArgs& a) {
  int bad = 0;
  for (const auto& f : a.files) {
    try {
      robot::MotionClip c = robot::read_clip(f, a.joints);
      std::printf("%s: ok, %s from %s, %d frames (%.2f s at %.0f Hz), %zu joints, %zu keypoints, %zu descriptions: \"%s\"\n",
                  f.c_str(), c.robot.c_str(), c.source.c_str(), c.frames(), c.seconds(), c.fps, c.joint_names.size(),
                  c.keypoint_names.size(), c.descriptions.size(), c.descriptions[0].c_str());
    } catch (const robot::ClipError& e) {
      std::fprintf(stderr, "grove: error: %s\n", e.what());
      ++bad;
    }
  }
  if (bad) throw CliError(kBadInput, std::to_string(bad) + " of " + std::to_string(a.files.size()) + " clip files are invalid");
}

}  // namespace

void add_robot_library(CLI::App* robot) {
  auto ca = std::make_shared<ClipArgs>();
  CLI::App* cc = robot->add_subcommand("clip", "Check motion clip files (format, joint count, finite values) and summarise them");
  cc->add_option("FILES", ca->files, "clip files (.clip.json)")->required();
  cc->add_option("--joints", ca->joints, "joint count every clip must have (default 29, the G1; 0 = any)");
  cc->footer("Exit code 3 when a file is invalid; the message names the file, key and frame.");
  cc->callback([ca] { check_clips(*ca); });

  auto a = std::make_shared<LibraryArgs>();
  CLI::App* c = robot->add_subcommand(
      "library", "Motion-library source: the project's walking policy under a command grid, each successful rollout a clip with descriptions");
  c->add_option("PROJECT", a->project, "project with a policy adapter (e.g. projects/g1_walk.toml)")->required();
  c->add_option("--out", a->out, "output folder (default runs/motion_library)");
  c->add_option("--seconds", a->seconds, "clip length after the warm-up, s (default 6)")->check(CLI::PositiveNumber);
  c->add_option("--warmup", a->warmup, "seconds dropped at the start of every rollout (default 1)")->check(CLI::NonNegativeNumber);
  c->add_option("--limit", a->limit, "only the first N commands of the 120-command grid");
  c->add_flag("-q,--quiet", a->quiet, "no progress bar");
  c->footer("Clip format: engine/robot/motion_clip.h (JSON, 50 Hz: root trajectory, 29 joint angles and velocities, "
            "wrist/ankle keypoints, 3-4 descriptions).");
  c->callback([a] { run_library(*a); });
}

}  // namespace grove::cli
