#include "app/cli/run_common.h"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "app/cli/commands.h"
#include "engine/model/model_loader.h"
#include "engine/project/run_report.h"
#include "app/cli/run_media.h"

namespace grove::cli {

void CliRunObserver::message(const std::string& text) {
  bar_.finish();
  if (!quiet_) std::cerr << text << "\n";
}

project::Project load_project_or_fail(const std::string& path) {
  try {
    return project::load_project(path);
  } catch (const project::ProjectError& e) {
    throw CliError(kBadInput, e.what());
  }
}

int finish_run(const project::Project& p, project::RunResult& r, CliRunObserver& obs, bool video) {
  model::ModelSpec spec = model::load_model(r.model_path);
  RunMediaOptions mo;
  mo.styles = p.output.styles;
  mo.video = video && p.output.video;
  mo.height = p.output.video_size;
  write_run_media(spec, r, mo, [&](const std::string& stage, int i, int n) {
    obs.progress(stage, double(i) / std::max(1, n), std::to_string(i) + "/" + std::to_string(n) + " frames");
  });
  project::write_report(p, r);
  obs.bar().finish();

  // The summary: what was asked, what came out, where it is.
  std::printf("\n%s: %s", r.project_name.c_str(), r.solver.c_str());
  if (r.task == "skill") std::printf(" on \"%s\"", r.instruction.c_str());
  std::printf(" (%s)\n", r.task.c_str());
  if (!r.reward_author.empty()) {
    std::printf("  reward:   %s author", r.reward_author.c_str());
    if (!r.reward_rewrites.empty()) std::printf(", %zu normalisation rewrite(s)", r.reward_rewrites.size());
    std::printf("\n");
  }
  std::printf("  time:     %.1f s wall, %.1f s simulated (%.2fx real time), %lld env steps\n", r.wall_seconds,
              r.sim_seconds, r.realtime_factor, static_cast<long long>(r.env_steps));
  for (const auto& [k, v] : r.final_components) std::printf("  final %-28s %.4f\n", k.c_str(), v);
  if (r.has_expert) std::printf("  expert:   final %.3f, reward distance %.3f\n", r.expert_final, r.expert_distance);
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
  for (const auto& m : r.messages) std::printf("  note:     %s\n", m.c_str());
  std::printf("  run:      %s (report.md, report.json", r.run_dir.c_str());
  for (const auto& [kind, path] : r.media)
    if (kind.rfind("video", 0) == 0) std::printf(", %s", path.c_str());
  std::printf(")\n");
  return all ? kOk : kFailure;
}

}  // namespace grove::cli
