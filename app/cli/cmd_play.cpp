// grove play RUN|CHECKPOINT [--video] [--episodes N] [--out DIR]: evaluation
// episodes of a trained policy with deterministic actions.
//
//   RUN         a run folder: its project.toml, checkpoints/best.ckpt (else latest,
//               else latest.prev) and, for skill tasks, its newest reward program
//               (reward/program_vN.py).
//   CHECKPOINT  a .ckpt file; the project is found next to it (its folder, then the
//               folder above: RUN/checkpoints/x.ckpt -> RUN/project.toml). When it is
//               corrupt the run's other checkpoints are tried.
// A rejected checkpoint is reported (file and reason) and the next good one is used.
// --video writes videos, plots and a report into RUN/play-<date>/ (or --out DIR).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/run_common.h"
#include "engine/env/task_registry.h"
#include "engine/learn/metrics_log.h"
#include "engine/model/model_loader.h"
#include "engine/project/policy_player.h"
#include "engine/project/reward_setup.h"
#include "engine/project/run_folder.h"
#include "engine/project/run_pipeline.h"
#include "engine/project/solvers.h"

namespace grove::cli {

namespace {

namespace fs = std::filesystem;

struct PlayArgs {
  std::string target;
  std::string out;
  int episodes = 0;
  bool video = false;
  bool quiet = false;
};

// The model path in a run folder's project copy is relative to the original
// project file; find it from the run folder, then as the task registry does.
std::string find_model(const project::Project& p) {
  std::error_code ec;
  std::string direct = p.resolve(p.model.path);
  if (fs::exists(direct, ec)) return direct;
  std::string rel = p.model.path;
  while (rel.rfind("../", 0) == 0) rel = rel.substr(3);
  for (const std::string& c : {p.model.path, rel}) {
    std::string r = env::resolve_model_path(c);
    if (fs::exists(r, ec)) return fs::absolute(r).string();
  }
  throw CliError(kBadInput, p.file + ": model.path: cannot find " + p.model.path +
                                " (from the run folder or the source tree)");
}

// The run's curves from metrics.jsonl, so the play report plots training too.
void load_curve(const std::string& run_dir, project::RunResult& r) {
  std::error_code ec;
  std::string path = project::RunFolder(run_dir).metrics_jsonl();
  if (!fs::exists(path, ec)) return;
  r.curve_x = "iteration";
  for (const auto& row : learn::MetricsLog::read_jsonl(path)) {
    project::CurvePoint c;
    c.x = static_cast<double>(row.iteration);
    c.env_steps = row.env_steps;
    for (const auto& [k, v] : row.values) {
      if (k == "episode_return") c.value = v;
      else if (k == "expert_reward") c.has_expert = true, c.expert = v;
      else if (k.rfind("reward/", 0) == 0) c.components.emplace_back(k.substr(7), v);
    }
    r.curve.push_back(std::move(c));
  }
}

std::string utc_stamp() {
  std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char s[32];
  std::strftime(s, sizeof s, "%Y%m%d-%H%M%S", &tm);
  return s;
}

int play(const PlayArgs& a) {
  std::error_code ec;
  fs::path target(a.target);
  if (!fs::exists(target, ec)) throw CliError(kBadInput, a.target + ": no such run folder or checkpoint");
  // Where the project is and which checkpoints to try, in order.
  fs::path run_dir;
  std::vector<std::string> candidates;
  if (fs::is_directory(target, ec)) {
    run_dir = target;
    candidates = project::RunFolder(run_dir.string()).play_candidates();
  } else {
    fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    run_dir = fs::exists(dir / "project.toml", ec) ? dir : dir.parent_path();
    candidates.push_back(target.string());
    for (const char* n : {"latest.ckpt", "latest.prev.ckpt", "best.ckpt"}) {
      fs::path c = dir / n;
      if (!fs::equivalent(c, target, ec)) candidates.push_back(c.string());
    }
  }
  const project::RunFolder folder(run_dir.string());
  fs::path project_path = folder.project_file();
  if (!fs::exists(project_path, ec))
    throw CliError(kBadInput, a.target + ": no project.toml found (looked in " + run_dir.string() + ")");
  project::Project p = load_project_or_fail(project_path.string());
  p.model.path = find_model(p);

  // The newest good checkpoint; every rejected file is named with its reason.
  project::LoadedPolicy policy = project::load_policy(candidates);
  std::vector<std::string> notes = policy.rejected;
  for (const auto& n : notes) std::cerr << "grove: warning: " << n << "\n";
  if (!policy.algorithm)
    throw CliError(kBadInput, a.target + ": no usable checkpoint (tried " + std::to_string(candidates.size()) + " file(s))");
  const std::string used = policy.path, meta_text = policy.meta;
  if (!notes.empty()) std::cerr << "grove: using " << used << " instead\n";

  auto spec = std::make_shared<const model::ModelSpec>(model::load_model(p.model.path));
  project::RunReward reward;
  bool has_reward = p.task.name == "skill";
  CliRunObserver observer(a.quiet);
  project::RunResult r;
  try {
    if (has_reward) {
      std::string program = folder.latest_reward_program();
      if (!program.empty()) p.reward.program = fs::absolute(program).string();
      reward = project::setup_reward(p, *spec, "", &observer);
      project::attach_expert_reward(p, *spec, reward);
      r.reward_author = reward.author;
      r.reward_source = reward.source;
      r.reward_provenance = reward.provenance;
    }
    r.project_name = p.name;
    r.instruction = p.task.instruction;
    r.task = p.task.name;
    r.solver = p.solver.name;
    r.model_path = p.model.path;
    project::evaluate_policy(p, spec, has_reward ? &reward : nullptr, *policy.algorithm, a.episodes, r, &observer);
    project::evaluate_naturalness(p, *spec, r);
  } catch (const project::ProjectError& e) {
    observer.bar().finish();
    throw CliError(kBadInput, e.what());
  }
  r.messages = notes;
  r.messages.push_back("policy from " + used);
  try {
    auto meta = nlohmann::json::parse(meta_text);
    if (meta.contains("iteration")) r.solver_stats.emplace_back("checkpoint_iteration", meta["iteration"].get<double>());
    if (meta.contains("env_steps")) r.env_steps = meta["env_steps"].get<int64_t>();
  } catch (const std::exception&) {
  }

  if (a.video) {
    fs::path out = a.out.empty() ? run_dir / ("play-" + utc_stamp()) : fs::path(a.out);
    fs::create_directories(out, ec);
    if (ec) throw CliError(kBadInput, out.string() + ": cannot create (" + ec.message() + ")");
    r.run_dir = out.string();
    load_curve(run_dir.string(), r);
    return finish_run(p, r, observer, true);
  }
  observer.bar().finish();
  std::printf("\n%s: %s policy (%s) from %s\n", p.name.c_str(), p.solver.name.c_str(), p.task.name.c_str(), used.c_str());
  for (const auto& [k, v] : r.solver_stats) std::printf("  %-28s %.4f\n", k.c_str(), v);
  for (const auto& [k, v] : r.final_components) std::printf("  final %-22s %.4f\n", k.c_str(), v);
  bool all = true;
  for (const auto& c : r.checks) {
    std::printf("  check:    %-18s %s  %s\n", c.name.c_str(), c.passed ? "PASS" : "FAIL", c.detail.c_str());
    all = all && c.passed;
  }
  if (r.has_naturalness) {
    std::printf("  figures: ");
    for (const auto& [k, v] : eval::naturalness_values(r.naturalness)) std::printf(" %s %.3g", k.c_str(), v);
    std::printf("\n");
  }
  for (const auto& m : notes) std::printf("  note:     %s\n", m.c_str());
  return all ? kOk : kFailure;
}

}  // namespace

void add_play_command(CLI::App& app) {
  auto a = std::make_shared<PlayArgs>();
  auto* cmd = app.add_subcommand("play", "Evaluate a trained policy (run folder or checkpoint) with deterministic actions");
  cmd->add_option("TARGET", a->target, "run folder (runs/NAME-DATE) or a checkpoint file (.ckpt)")->required();
  cmd->add_option("--episodes", a->episodes, "evaluation episodes (default: the project's solver.eval_episodes)");
  cmd->add_flag("--video", a->video, "write videos, plots and a report into RUN/play-<date>/ (or --out)");
  cmd->add_option("--out", a->out, "folder for --video output");
  cmd->add_flag("-q,--quiet", a->quiet, "no progress bar");
  cmd->footer("Exit code 1 when a skill check failed, 3 when no usable checkpoint or project was found.");
  cmd->callback([a] {
    int rc = play(*a);
    if (rc != kOk) throw CliError(rc, "a skill check failed (see the summary above)");
  });
}

}  // namespace grove::cli
