// grove track train|eval|dataset PROJECT: the whole-body tracking policy of seed 002 (Tables
// 6-8) on the motion library, its per-clip evaluation with reference-beside-tracked contact
// sheets, and the language-action dataset (engine/track). Presentation only: engine/track
// assembles the envs and PPO.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>

#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/progress.h"
#include "app/cli/track_media.h"
#include "engine/env/task_registry.h"
#include "engine/learn/trainer.h"
#include "engine/project/track_section.h"
#include "engine/track/dataset_writer.h"
#include "engine/track/track_env.h"
#include "engine/track/track_train.h"

namespace grove::cli {

namespace {

namespace fs = std::filesystem;

struct TrackArgs {
  std::string project;
  std::string out;
  std::string checkpoint;
  std::string library;
  double minutes = -1;
  int64_t iterations = -1;
  int clips = 0;          // 0 = all
  int rollouts = -1;
  bool zero = false;
  bool resume = false;
  bool no_sheets = false;
  bool quiet = false;
  std::string backend;  // "" = the default headless backend
};

track::TrackSetup load_setup(const TrackArgs& a) {
  project::TrackProject tp;
  try {
    tp = project::load_track_project(a.project);
  } catch (const std::exception& e) {
    throw CliError(kBadInput, e.what());
  }
  const project::Project& p = tp.project;
  try {
    auto spec = std::make_shared<model::ModelSpec>(
        robot::load_robot_model(env::resolve_model_path(p.resolve(p.model.path)), p.robot, p.model.strict));
    robot::ResolvedRobot rr = robot::resolve_robot(p.robot, *spec, p.sim.physics_hz);
    track::TrackConfig cfg = tp.track;
    if (a.minutes >= 0) cfg.budget_minutes = a.minutes;
    if (a.iterations >= 0) cfg.max_iterations = a.iterations;
    if (a.rollouts >= 0) cfg.dataset_rollouts = a.rollouts;
    const std::string lib = a.library.empty() ? p.resolve(cfg.library) : a.library;
    return track::make_setup(spec, rr, p.sim.solver_iterations, cfg, lib);
  } catch (const CliError&) {
    throw;
  } catch (const std::exception& e) {
    throw CliError(kBadInput, a.project + ": " + e.what());
  }
}

std::vector<int> clip_list(const track::TrackSetup& s, int limit) {
  std::vector<int> v;
  const int n = (int)s.library->size();
  if (limit <= 0 || limit >= n) {
    for (int i = 0; i < n; ++i) v.push_back(i);
    return v;
  }
  // An even spread over the library (it is sorted by source), not the first few.
  for (int i = 0; i < limit; ++i) v.push_back((int)((int64_t)i * n / limit));
  return v;
}

void run_train(const TrackArgs& a) {
  track::TrackSetup s = load_setup(a);
  const std::string out = a.out.empty() ? "runs/g1_track" : a.out;
  fs::create_directories(out);
  const auto& c = s.config;
  std::printf("tracking: %zu clips, %d envs x %d steps, PPO %d experts [%d..], budget %.1f min%s, action base %s\n",
              s.library->size(), c.num_envs, c.ppo.rollout_steps, c.experts, c.ppo.net.hidden.empty() ? 0 : c.ppo.net.hidden[0],
              c.budget_minutes, c.max_iterations ? (", " + std::to_string(c.max_iterations) + " iterations").c_str() : "",
              c.action_base.c_str());
  std::fflush(stdout);
  track::TrainSummary t;
  try {
    t = track::train_tracker(s, out, a.resume, [&](const learn::TrainerStats& st) {
      if (a.quiet) return;
      double kp = 0;
      for (const auto& kv : st.components)
        if (kv.first == "keypoint_pos") kp = kv.second;
      std::printf("iter %4lld  steps %8lld  return %8.2f  len %6.1f  keypoint_pos %.3f  %.0f steps/s  %.0f s\n",
                  (long long)st.iteration, (long long)st.env_steps, st.mean_episode_return, st.last.mean_episode_length, kp,
                  st.steps_per_second, st.elapsed_seconds);
      std::fflush(stdout);
    });
  } catch (const std::exception& e) {
    throw CliError(kFailure, e.what());
  }
  nlohmann::json j = {{"iterations", t.iterations}, {"env_steps", t.env_steps}, {"wall_seconds", t.wall_seconds},
                      {"mean_episode_return", t.mean_episode_return}, {"checkpoint", t.checkpoint},
                      {"clips", s.library->size()}, {"resumed", t.resumed}};
  std::ofstream(out + "/train_summary.json") << j.dump(2) << "\n";
  std::printf("trained %lld iterations, %lld env steps (%.2f h of motion) in %.1f min; checkpoint %s\n",
              (long long)t.iterations, (long long)t.env_steps, t.env_steps / 50.0 / 3600.0, t.wall_seconds / 60.0,
              t.checkpoint.c_str());
}

std::unique_ptr<learn::Algorithm> policy_for(const TrackArgs& a) {
  if (a.zero) return nullptr;
  if (a.checkpoint.empty()) throw CliError(kUsage, "--checkpoint FILE is required (or --zero for zero actions: the residual base alone)");
  try {
    return track::load_tracker(a.checkpoint);
  } catch (const std::exception& e) {
    throw CliError(kBadInput, e.what());
  }
}

void run_eval(const TrackArgs& a) {
  track::TrackSetup s = load_setup(a);
  auto policy = policy_for(a);
  const std::string out = a.out.empty() ? "runs/g1_track/eval" : a.out;
  fs::create_directories(out);
  const std::vector<int> clips = clip_list(s, a.clips);
  ProgressBar bar(!a.quiet);
  std::vector<track::RolloutTrace> traces;
  track::EvalSummary ev;
  try {
    ev = track::evaluate(s, policy.get(), clips, [&](int d, int n) { bar.update("clips", d, n); },
                         a.no_sheets ? nullptr : &traces);
  } catch (const std::exception& e) {
    throw CliError(kBadInput, e.what());
  }
  bar.finish();
  std::map<std::string, std::pair<int, int>> by_source;
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& c : ev.clips) {
    auto& bs = by_source[c.source];
    bs.first += c.success, bs.second += 1;
    rows.push_back({{"clip", c.name}, {"source", c.source}, {"success", c.success}, {"fell", c.fell},
                    {"frames", c.frames}, {"clip_frames", c.clip_frames}, {"ended", c.ended}, {"mean_keypoint_m", c.mean_keypoint_m},
                    {"max_keypoint_m", c.max_keypoint_m}, {"mean_dof_rms", c.mean_dof_rms}, {"mean_root_m", c.mean_root_m},
                    {"max_root_m", c.max_root_m}});
  }
  nlohmann::json src = nlohmann::json::object();
  for (const auto& kv : by_source) {
    src[kv.first] = {{"successes", kv.second.first}, {"clips", kv.second.second}};
    std::printf("  %-20s %3d / %3d clips tracked\n", kv.first.c_str(), kv.second.first, kv.second.second);
  }
  nlohmann::json j = {{"policy", a.zero ? "zero actions (PD on the action base " + s.config.action_base + " alone)" : a.checkpoint},
                      {"randomized", s.config.randomize}, {"success_keypoint_m", s.config.success_keypoint_m},
                      {"clips", ev.clips.size()}, {"successes", ev.successes}, {"success_rate", ev.success_rate},
                      {"mean_keypoint_m", ev.mean_keypoint_m}, {"by_source", src}, {"per_clip", rows}};
  std::ofstream(out + "/eval.json") << j.dump(2) << "\n";
  std::printf("success: %d of %zu clips (%.1f%%), mean keypoint error %.3f m (limit %.2f m, no fall); %s/eval.json\n",
              ev.successes, ev.clips.size(), 100.0 * ev.success_rate, ev.mean_keypoint_m, s.config.success_keypoint_m,
              out.c_str());
  if (!a.no_sheets) write_track_sheets(s, clips, ev, traces, out, a.backend, a.quiet);
}

void run_dataset(const TrackArgs& a) {
  track::TrackSetup s = load_setup(a);
  auto policy = policy_for(a);
  const std::string out = a.out.empty() ? "runs/g1_dataset" : a.out;
  const std::vector<int> clips = clip_list(s, a.clips);
  const int n = std::max(1, s.config.dataset_rollouts);
  track::TrackEnv env(s.spec, s.robot, s.solver_iterations, s.library, s.config, 0);
  env.set_action_noise(s.config.action_noise);
  track::DatasetWriter w(out, env, s.robot.physics_hz / s.robot.policy_every);
  ProgressBar bar(!a.quiet);
  int done = 0;
  for (int c : clips) {
    bool any = false;
    for (int r = 0; r < n; ++r) {
      const uint64_t seed = (uint64_t)s.config.seed * 1000003ull + (uint64_t)c * 101 + r;
      track::RolloutTrace t;
      track::ClipOutcome o = track::run_clip(env, policy.get(), c, seed, s.config.success_keypoint_m, &t, 1 << 30);
      w.add((*s.library)[c], r, seed, o, t);
      any |= o.success;
    }
    w.note_clip(any);
    bar.update("clips", ++done, (long)clips.size());
  }
  bar.finish();
  track::DatasetSummary sum = w.finish({{"policy", a.zero ? "zero" : a.checkpoint},
                                        {"rollouts_per_clip", std::to_string(n)},
                                        {"action_noise", std::to_string(s.config.action_noise)},
                                        {"success_keypoint_m", std::to_string(s.config.success_keypoint_m)}});
  std::printf("dataset: %d clips (%d with a kept rollout), %d rollouts, %d kept (%.1f%%), %.3f h of motion; %s/index.json\n",
              sum.clips, sum.clips_with_success, sum.rollouts, sum.successes, 100.0 * sum.success_rate, sum.kept_hours,
              out.c_str());
}

void common(CLI::App* c, TrackArgs* a) {
  c->add_option("PROJECT", a->project, "project with [robot] and [track] sections (projects/g1_track.toml)")->required();
  c->add_option("--out", a->out, "output folder");
  c->add_option("--library", a->library, "motion library folder (default: track.library of the project)");
  c->add_flag("--quiet", a->quiet, "no progress output");
}

}  // namespace

void add_track_command(CLI::App& app) {
  CLI::App* t = app.add_subcommand("track", "G1 whole-body tracking policy (seed 002 Tables 6-8) and the language-action dataset");
  t->require_subcommand(1);
  t->footer(
      "Motion library: grove robot library (walker) and grove track library (key poses, image poses, mirrors).\n"
      "Exit codes: 1 training failed, 2 usage, 3 bad project/library/clip/checkpoint, 4 no GL backend for sheets.");

  auto ta = std::make_shared<TrackArgs>();
  CLI::App* tr = t->add_subcommand("train", "Train the tracker by PPO on the library under Table 7 randomisation (run folder with metrics.csv and checkpoints)");
  common(tr, ta.get());
  tr->add_option("--minutes", ta->minutes, "wall-time budget (default track.budget_minutes)");
  tr->add_option("--iterations", ta->iterations, "PPO iterations (default track.max_iterations, 0 = budget only)");
  tr->add_flag("--resume", ta->resume, "continue from the run folder's newest checkpoint");
  tr->callback([ta] { run_train(*ta); });

  auto ea = std::make_shared<TrackArgs>();
  CLI::App* ev = t->add_subcommand("eval", "Track every clip once under randomisation: success per clip (no fall, keypoint error under the limit), contact sheets per source");
  common(ev, ea.get());
  ev->add_option("--checkpoint", ea->checkpoint, "tracker checkpoint (run folder checkpoints/latest.ckpt)");
  ev->add_flag("--zero", ea->zero, "no policy: zero actions, i.e. PD on the action base alone (track.action_base = target: the clip's recorded PD targets replayed open-loop; the baseline)");
  ev->add_option("--clips", ea->clips, "evaluate this many clips spread over the library (0 = all)");
  ev->add_flag("--no-sheets", ea->no_sheets, "skip the reference-beside-tracked contact sheets and videos");
  ev->add_option("--backend", ea->backend, "headless GL backend for the sheets");
  ev->callback([ea] { run_eval(*ea); });

  auto da = std::make_shared<TrackArgs>();
  CLI::App* ds = t->add_subcommand("dataset", "Language-action dataset: N rollouts per clip under randomisation + action noise, successes kept with descriptions, states and actions");
  common(ds, da.get());
  ds->add_option("--checkpoint", da->checkpoint, "tracker checkpoint");
  ds->add_flag("--zero", da->zero, "no policy (zero actions)");
  ds->add_option("--rollouts", da->rollouts, "rollouts per clip (default track.dataset_rollouts; the seed uses 20)");
  ds->add_option("--clips", da->clips, "use this many clips spread over the library (0 = all)");
  ds->callback([da] { run_dataset(*da); });

  add_track_library(t);
}

}  // namespace grove::cli
