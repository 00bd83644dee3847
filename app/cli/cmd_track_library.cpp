// grove track library PROJECT: the text-annotated motion library (issue 16 item 3) from three
// sources, plus mirrored versions of all:
//   walker      clips of `grove robot library` (Unitree's policy under 120 commands), copied
//   image_pose  poses from images (`grove pose IMAGE --json`) as key-framed clips
//   humanoid15  humanoid15 skills (result/states.csv of `grove run`) retargeted onto the G1
// Key-framed and retargeted targets are played on the project's G1 rig under PD and recorded,
// so every clip is a motion the simulated robot made; rollouts that fall are rejected. Every
// clip gets 3-4 templated descriptions and held-out WordNet paraphrases.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>

#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/progress.h"
#include "engine/env/task_registry.h"
#include "engine/project/track_section.h"
#include "engine/robot/clip_mirror.h"
#include "engine/robot/h15_retarget.h"
#include "engine/robot/keyframe_clip.h"
#include "engine/robot/pose_keyframes.h"
#include "engine/robot/wordnet.h"

namespace grove::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct LibArgs {
  std::string project;
  std::string out = "runs/g1_library";
  std::string walker = "runs/motion_library/clips";
  std::vector<std::string> poses;
  std::vector<std::string> humanoid15;
  std::string wordnet = "/usr/share/wordnet";
  bool quiet = false;
};

struct Writer {
  std::string out;
  const robot::WordNet& wn;
  std::map<std::string, int> counts;
  double seconds = 0;
  void put(robot::MotionClip c, const std::string& name, uint64_t seed) {
    if (c.paraphrases.empty())
      for (size_t i = 0; i < c.descriptions.size() && c.paraphrases.size() < 3; ++i)
        for (const auto& p : wn.paraphrase(c.descriptions[i], 1, seed + i))
          if (std::find(c.descriptions.begin(), c.descriptions.end(), p) == c.descriptions.end()) c.paraphrases.push_back(p);
    for (int m = 0; m < 2; ++m) {
      const robot::MotionClip& w = m ? robot::mirror_clip(c) : c;
      const fs::path dir = fs::path(out) / w.source;
      fs::create_directories(dir);
      robot::write_clip(w, (dir / (name + (m ? "_mirrored" : "") + ".clip.json")).string());
      counts[w.source] += 1;
      seconds += w.seconds();
    }
  }
};

// "09-squat-20261217-191132" -> the run's instruction from its project.toml, else the folder name.
std::string skill_text(const fs::path& states) {
  const fs::path run = states.parent_path().parent_path();
  std::ifstream in(run / "project.toml");
  std::string line;
  const std::regex re("^\\s*instruction\\s*=\\s*[\"']([^\"']+)[\"']");
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, re)) return m[1];
  std::string n = run.filename().string();
  n = std::regex_replace(n, std::regex("^[0-9]+-"), "");
  n = std::regex_replace(n, std::regex("-[0-9]{8}-[0-9]{6}$"), "");
  std::replace(n.begin(), n.end(), '-', ' ');
  return n;
}

std::string slug(std::string s) {
  for (char& c : s) c = std::isalnum((unsigned char)c) ? (char)std::tolower((unsigned char)c) : '_';
  return s;
}

void run_library(const LibArgs& a) {
  project::Project p;
  try {
    p = project::load_track_project(a.project).project;
  } catch (const std::exception& e) {
    throw CliError(kBadInput, e.what());
  }
  model::ModelSpec spec;
  robot::ResolvedRobot rr;
  try {
    spec = robot::load_robot_model(env::resolve_model_path(p.resolve(p.model.path)), p.robot, p.model.strict);
    rr = robot::resolve_robot(p.robot, spec, p.sim.physics_hz);
  } catch (const std::exception& e) {
    throw CliError(kBadInput, a.project + ": " + e.what());
  }
  std::unique_ptr<robot::WordNet> wn;
  try {
    wn = std::make_unique<robot::WordNet>(a.wordnet);
  } catch (const std::exception& e) {
    throw CliError(kUnavailable, e.what());
  }
  robot::RobotRig rig(spec, rr, p.sim.solver_iterations);
  const double fps = rr.physics_hz / rr.policy_every;
  Writer w{a.out, *wn, {}, 0};
  json report = {{"project", a.project}, {"out", a.out}};
  ProgressBar bar(!a.quiet);

  // 1. The walker.
  json wrep = {{"folder", a.walker}, {"clips", 0}};
  if (!a.walker.empty()) {
    std::error_code ec;
    if (!fs::is_directory(a.walker, ec))
      throw CliError(kBadInput, a.walker + ": walker clip folder not found (make it with grove robot library projects/g1_walk.toml)");
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(a.walker))
      if (e.path().string().size() > 10 && e.path().string().substr(e.path().string().size() - 10) == ".clip.json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    int i = 0;
    for (const auto& f : files) {
      robot::MotionClip c;
      try {
        c = robot::read_clip(f.string(), (int)rr.joints.size());
      } catch (const robot::ClipError& e) {
        throw CliError(kBadInput, e.what());
      }
      if (std::fabs(c.fps - fps) > 1e-6) throw CliError(kBadInput, f.string() + ": fps differs from the project's policy rate");
      c.source = "walker";
      std::string name = f.filename().string();
      name.resize(name.size() - 10);
      w.put(c, name, (uint64_t)i);
      bar.update("walker clips", ++i, (long)files.size());
    }
    wrep["clips"] = i;
  }
  report["walker"] = wrep;

  // 2. Poses from images as key-framed clips: 3 amplitudes each.
  json prep = json::array();
  int pi = 0;
  for (const auto& f : a.poses) {
    robot::ImagePose ip;
    try {
      ip = robot::read_image_pose(f);
    } catch (const robot::RobotError& e) {
      throw CliError(kBadInput, e.what());
    }
    for (double amp : {0.6, 0.8, 1.0}) {
      std::vector<std::string> notes;
      const std::vector<double> pose = robot::image_pose_targets(ip, rr, spec, amp, &notes);
      const auto targets = robot::ramp_hold_return(rr.q_bar, pose, 1.0, 1.5, fps);
      robot::KeyframeResult k = robot::record_keyframe_clip(rig, targets, "image_pose");
      char name[160];
      std::snprintf(name, sizeof name, "%s_amp%.1f", ip.name.c_str(), amp);
      json e = {{"clip", name}, {"file", f}, {"view", ip.view}, {"amplitude", amp}, {"clamped", notes}, {"fell", k.fell}};
      if (k.fell) {
        e["why"] = k.why;
      } else {
        k.clip.descriptions = robot::describe_pose_targets(pose, rr, (uint64_t)pi);
        e["descriptions"] = k.clip.descriptions;
        e["max_target_error_rad"] = k.max_target_error;
        w.put(k.clip, name, 1000 + (uint64_t)pi);
      }
      prep.push_back(e);
      ++pi;
      bar.update("image poses", pi, (long)a.poses.size() * 3);
    }
  }
  report["image_pose"] = prep;

  // 3. humanoid15 skills retargeted: at the recorded speed and 25% slower.
  json hrep = json::array();
  int hi = 0;
  for (const auto& f : a.humanoid15) {
    robot::H15Trajectory t;
    try {
      t = robot::read_states_csv(f);
    } catch (const robot::RobotError& e) {
      throw CliError(kBadInput, e.what());
    }
    const std::string text = skill_text(f);
    for (double speed : {1.0, 0.75}) {
      robot::H15Trajectory ts = t;
      for (double& x : ts.time) x /= speed;
      // Keypoint IK first; when the G1 falls under those targets, the joint-angle mapping alone.
      robot::RetargetReport rep, rep_ik;
      robot::KeyframeResult k;
      bool used_ik = true;
      for (bool ik : {true, false}) {
        std::vector<std::vector<double>> targets;
        try {
          targets = robot::retarget_h15(ts, rr, spec, fps, &rep, ik);
        } catch (const robot::RobotError& e) {
          throw CliError(kBadInput, e.what());
        }
        if (ik) rep_ik = rep;
        k = robot::record_keyframe_clip(rig, targets, "humanoid15");
        used_ik = ik;
        if (!k.fell) break;
      }
      // The gallery's humanoid15 runs often end fallen or flailing, and the G1 follows: keep what
      // came at least 1 s before the G1 fell when that is 3 s or more.
      const int cut = (int)std::lround(fps);
      bool truncated = false;
      if (k.fell && k.clip.frames() >= 3 * cut + cut) {
        robot::truncate_clip(k.clip, k.clip.frames() - cut);
        truncated = true;
        k.fell = false;
      }
      char name[200];
      std::snprintf(name, sizeof name, "%s_speed%.2f", slug(text).c_str(), speed);
      json e = {{"clip", name}, {"file", f}, {"instruction", text}, {"speed", speed}, {"frames", rep.frames},
                {"mapped_keypoint_error_m", rep_ik.mapped_keypoint_m}, {"ik_keypoint_error_m", rep_ik.ik_keypoint_m},
                {"max_ik_keypoint_error_m", rep_ik.max_ik_keypoint_m}, {"used_ik", used_ik}, {"clamped_values", rep.clamped}, {"fell", k.fell},
                {"truncated_1s_before_fall", truncated}, {"kept_seconds", k.fell ? 0.0 : k.clip.seconds()}};
      if (k.fell) {
        e["why"] = k.why;
      } else {
        const std::string slow = speed < 1 ? " slowly" : "";
        k.clip.descriptions = {text + slow, "please " + text + slow, text + slow + " and hold the pose", "now " + text + slow};
        e["descriptions"] = k.clip.descriptions;
        e["max_target_error_rad"] = k.max_target_error;
        w.put(k.clip, name, 5000 + (uint64_t)hi);
      }
      hrep.push_back(e);
      ++hi;
      bar.update("humanoid15 skills", hi, (long)a.humanoid15.size() * 2);
    }
  }
  report["humanoid15"] = hrep;
  bar.finish();
  json counts = json::object();
  int before = 0, all = 0;
  for (const auto& kv : w.counts) {
    counts[kv.first] = kv.second;
    all += kv.second;
    if (kv.first.find("_mirrored") == std::string::npos) before += kv.second;
  }
  report["clips_by_source"] = counts;
  report["clips_before_mirroring"] = before;
  report["clips"] = all;
  report["hours"] = w.seconds / 3600.0;
  fs::create_directories(a.out);
  std::ofstream(fs::path(a.out) / "library_report.json") << report.dump(2) << "\n";
  for (const auto& kv : w.counts) std::printf("  %-22s %4d clips\n", kv.first.c_str(), kv.second);
  std::printf("library: %d clips before mirroring, %d with mirrors, %.3f h at %.0f Hz; %s/library_report.json\n", before, all,
              w.seconds / 3600.0, fps, a.out.c_str());
}

}  // namespace

void add_track_library(CLI::App* track) {
  auto a = std::make_shared<LibArgs>();
  CLI::App* c = track->add_subcommand(
      "library", "Build the text-annotated motion library: walker clips, image poses and retargeted humanoid15 skills, all mirrored");
  c->add_option("PROJECT", a->project, "project with the G1 [robot] section the clips are recorded on (projects/g1_track.toml)")->required();
  c->add_option("--out", a->out, "library folder (default runs/g1_library)");
  c->add_option("--walker", a->walker, "folder of walker clips from grove robot library (default runs/motion_library/clips; '' = none)");
  c->add_option("--poses", a->poses, "pose files from grove pose IMAGE --json");
  c->add_option("--humanoid15", a->humanoid15, "humanoid15 result/states.csv files of grove run (the instruction is read from the run's project.toml)");
  c->add_option("--wordnet", a->wordnet, "WordNet database folder (Debian wordnet-base: /usr/share/wordnet)");
  c->add_flag("--quiet", a->quiet, "no progress output");
  c->footer("Exit codes: 3 for a bad project, clip, pose or states file (the message names it), 4 without WordNet.");
  c->callback([a] { run_library(*a); });
}

}  // namespace grove::cli
