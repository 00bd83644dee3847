// grove robot stand|walk PROJECT: a robot under joint PD (the project's [robot] section), holding
// its default pose or driven by a TorchScript policy through a named observation/action adapter
// (e.g. Unitree's G1 walking policy motion.pt through legged_gym_walk). Prints distance, speed,
// heading drift and falls, writes report.json, and a video with a contact sheet (sim style).
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/library_errors.h"
#include "app/cli/progress.h"
#include "engine/env/task_registry.h"
#include "engine/model/model_loader.h"
#include "engine/project/project_file.h"
#include "engine/robot/policy_adapter.h"
#include "engine/robot/policy_rollout.h"
#include "engine/robot/robot_rig.h"
#include "engine/robot/torch_policy.h"
#include "render/frame_source_gl.h"
#include "app/media/trajectory_video.h"

namespace grove::cli {

namespace {

namespace fs = std::filesystem;

struct RobotArgs {
  std::string project;
  double seconds = -1.0;     // default: stand 60, walk 20
  std::string command;       // "vx,vy,wz"; default the project's robot.command
  std::string out;
  bool no_video = false;
  bool quiet = false;
  std::string backend;
};

std::vector<double> parse_command(const std::string& s) {
  std::vector<double> v;
  std::stringstream ss(s);
  std::string tok;
  while (std::getline(ss, tok, ',')) {
    try {
      size_t used = 0;
      v.push_back(std::stod(tok, &used));
      if (used != tok.size() || !std::isfinite(v.back())) throw std::invalid_argument(tok);
    } catch (const std::exception&) {
      throw CliError(kUsage, "--command '" + s + "': '" + tok + "' is not a number (expected vx,vy,yaw_rate)");
    }
  }
  if (v.size() != 3) throw CliError(kUsage, "--command '" + s + "': expected 3 numbers vx,vy,yaw_rate");
  return v;
}

std::string stamp() {
  std::time_t t = std::time(nullptr);
  char b[32];
  std::strftime(b, sizeof b, "%Y%m%d-%H%M%S", std::gmtime(&t));
  return b;
}

int run_robot(const RobotArgs& a, bool walk) {
  project::Project p;
  try {
    p = project::load_project(a.project);
  } catch (const std::exception& e) {
    throw CliError(kBadInput, e.what());
  }
  const std::string model_path = env::resolve_model_path(p.resolve(p.model.path));
  model::ModelSpec spec;
  try {
    spec = robot::load_robot_model(model_path, p.robot, p.model.strict);
  } catch (const std::exception& e) {
    throw CliError(kBadInput, e.what());
  }
  robot::ResolvedRobot rr;
  try {
    rr = robot::resolve_robot(p.robot, spec, p.sim.physics_hz);
  } catch (const robot::RobotError& e) {
    throw CliError(kBadInput, a.project + ": " + e.what());
  }
  std::unique_ptr<robot::PolicyAdapter> adapter;
  std::unique_ptr<robot::TorchPolicy> policy;
  if (walk) {
    if (p.robot.adapter == "none")
      throw CliError(kBadInput, a.project + ": robot.adapter is 'none': 'grove robot walk' needs a policy adapter");
    try {
      adapter = robot::make_adapter(p.robot.adapter, rr);
      if (p.robot.policy.empty()) throw robot::RobotError("robot.policy is empty: name the TorchScript policy file");
      policy = robot::TorchPolicy::load(p.resolve(p.robot.policy), adapter->obs_dim(), adapter->act_dim());
    } catch (const robot::RobotError& e) {
      throw CliError(kBadInput, a.project + ": " + e.what());
    } catch (const robot::PolicyError& e) {
      throw CliError(kBadInput, a.project + ": " + e.what());
    }
  }
  robot::RolloutOptions ro;
  ro.seconds = a.seconds > 0 ? a.seconds : (walk ? 20.0 : 60.0);
  ro.command = walk ? (a.command.empty() ? p.robot.command : parse_command(a.command)) : std::vector<double>{0, 0, 0};
  ro.record_hz = a.no_video ? 0.0 : 25.0;
  robot::RobotRig rig(spec, rr, p.sim.solver_iterations);

  std::printf("robot: %s (%s), %zu bodies, %zu driven joints\n", spec.name.c_str(), model_path.c_str(),
              spec.bodies.size(), rr.joints.size());
  std::printf("rates: physics %.0f Hz, PD %.0f Hz, policy %.0f Hz; contacts: %s; no assist\n", rr.physics_hz,
              p.robot.pd_hz, p.robot.policy_hz, p.robot.self_collision.c_str());
  if (walk)
    std::printf("policy: %s (%s) via adapter %s (%d obs -> %d actions, scale %.3g)\ncommand: vx %.2f m/s, vy %.2f m/s, yaw rate %.2f rad/s\n",
                policy->path().c_str(), policy->describe().c_str(), adapter->name().c_str(), adapter->obs_dim(),
                adapter->act_dim(), p.robot.action_scale, ro.command[0], ro.command[1], ro.command[2]);
  else
    std::printf("mode: hold the default pose under PD for %.0f s\n", ro.seconds);
  ProgressBar bar;
  robot::RolloutResult res = robot::run_rollout(rig, adapter.get(), policy.get(), ro, [&](double t) {
    if (!a.quiet) bar.update(walk ? "walk" : "stand", (int)(t * 10), (int)(ro.seconds * 10));
  });
  bar.finish();
  const robot::RolloutMetrics& m = res.metrics;

  std::printf("time:     %.2f s simulated in %.1f s wall (%.2fx real time), %lld policy steps\n", m.seconds,
              m.wall_seconds, m.wall_seconds > 0 ? m.seconds / m.wall_seconds : 0.0, (long long)m.policy_steps);
  std::printf("distance: %.2f m (forward %.2f m, lateral %.2f m), path %.2f m (%.3f m/s)\n", m.distance_m, m.forward_m,
              m.lateral_m, m.path_m, m.mean_path_speed);
  std::printf("speed:    forward %.3f m/s, lateral %.3f m/s, yaw rate %.3f rad/s\n", m.mean_forward_speed,
              m.mean_lateral_speed, m.mean_yaw_rate);
  std::printf("heading:  drift %.1f deg (yaw change minus commanded yaw rate x time)\n", m.heading_drift_deg);
  std::printf("root:     start %.3f m, lowest %.3f m, max tilt %.1f deg; max |tau| %.1f N m; max |q - q*| after 1 s %.3f rad\n",
              m.start_root_height, m.min_root_height, m.max_tilt_deg, m.max_abs_torque, m.max_joint_error);
  std::printf("falls:    %s\n", m.fell ? ("FELL at t = " + std::to_string(m.fall_time) + " s (" + m.fall_reason + ")").c_str() : "none");

  std::string out = a.out;
  if (out.empty())
    out = (fs::path(p.resolve(p.output.dir)) / (p.name + (walk ? "-walk-" : "-stand-") + stamp())).string();
  fs::create_directories(out);
  nlohmann::json j = {{"project", a.project}, {"model", model_path}, {"mode", walk ? "walk" : "stand"},
                      {"command", ro.command}, {"seconds", m.seconds}, {"wall_seconds", m.wall_seconds},
                      {"distance_m", m.distance_m}, {"forward_m", m.forward_m}, {"lateral_m", m.lateral_m}, {"path_m", m.path_m}, {"mean_path_speed", m.mean_path_speed},
                      {"mean_forward_speed", m.mean_forward_speed}, {"mean_lateral_speed", m.mean_lateral_speed},
                      {"mean_yaw_rate", m.mean_yaw_rate}, {"heading_drift_deg", m.heading_drift_deg},
                      {"fell", m.fell}, {"fall_time", m.fall_time}, {"fall_reason", m.fall_reason},
                      {"start_root_height", m.start_root_height}, {"min_root_height", m.min_root_height},
                      {"max_tilt_deg", m.max_tilt_deg}, {"max_abs_torque", m.max_abs_torque},
                      {"max_joint_error", m.max_joint_error}, {"physics_hz", rr.physics_hz},
                      {"pd_hz", p.robot.pd_hz}, {"policy_hz", p.robot.policy_hz},
                      {"adapter", p.robot.adapter}, {"self_collision", p.robot.self_collision}};
  if (policy) j["policy"] = policy->describe();
  std::ofstream(out + "/report.json") << j.dump(2) << "\n";
  std::printf("report:   %s/report.json\n", out.c_str());

  if (!a.no_video && !res.frames.empty()) {
    guarded([&] {
      render::GlFrameSource gl(a.backend);
      render::TrajectoryVideoRequest rq;
      rq.style = render::Style::Sim;
      rq.camera = "track";
      rq.width = 640, rq.height = 480;
      rq.fps = 25.0;
      rq.video_path = out + "/video_sim.mp4";
      rq.sheet_path = out + "/video_sim_sheet.png";
      char title[160];
      std::snprintf(title, sizeof title, "%s %s  cmd (%.2f, %.2f, %.2f)  %.2f m/s  %s", spec.name.c_str(),
                    walk ? "walk" : "stand", ro.command[0], ro.command[1], ro.command[2], m.mean_forward_speed,
                    m.fell ? "FELL" : "no fall");
      rq.sheet_title = title;
      rq.times = res.times;
      ProgressBar vb;
      const render::TrajectoryVideo v = render::render_trajectory_video(gl, rig.spec(), res.frames, rq, [&](int d, int t) {
        if (!a.quiet) vb.update("video", d, t);
      });
      vb.finish();
      std::printf("video:    %s (%d frames), %s\n", v.video_path.c_str(), v.frames, v.sheet_path.c_str());
    });
  }
  return m.fell ? kFailure : kOk;
}

void add_mode(CLI::App* robot, const char* name, const char* help, bool walk) {
  auto a = std::make_shared<RobotArgs>();
  CLI::App* c = robot->add_subcommand(name, help);
  c->add_option("PROJECT", a->project, "project file with a [robot] section (e.g. projects/g1_walk.toml)")->required();
  c->add_option("--seconds", a->seconds, walk ? "simulated seconds (default 20)" : "simulated seconds (default 60)");
  if (walk) c->add_option("--command", a->command, "velocity command vx,vy,yaw_rate (m/s, m/s, rad/s); default robot.command");
  c->add_option("--out", a->out, "output folder (default OUTPUT_DIR/NAME-walk|stand-DATE)");
  c->add_flag("--no-video", a->no_video, "skip the video and contact sheet");
  c->add_option("--backend", a->backend, "headless GL backend for the video");
  c->add_flag("-q,--quiet", a->quiet, "no progress bar");
  c->footer("Exit code 1 when the robot fell, 3 for a bad project, model or policy file, 4 when no GL backend is available for the video.");
  c->callback([a, walk] {
    int rc = run_robot(*a, walk);
    if (rc != kOk) throw CliError(rc, "the robot fell (see the summary above)");
  });
}

}  // namespace

void add_robot_command(CLI::App& app) {
  CLI::App* r = app.add_subcommand(
      "robot", "A robot under joint PD from the project's [robot] section: stand at the default pose, or walk with a policy");
  r->require_subcommand(1);
  add_mode(r, "stand", "Hold the default pose under PD (no assist) and report whether it stays up", false);
  add_mode(r, "walk",
           "Run a TorchScript locomotion policy through the project's observation/action adapter with a velocity command",
           true);
  add_robot_library(r);
}

}  // namespace grove::cli
