// grove pose-check: the closed loop without photos. humanoid15 drawn in the studio style in
// known poses from varied cameras -> detector -> retarget -> recovered vs drawn joint values.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/library_errors.h"
#include "app/cli/score_common.h"
#include "engine/model/model_loader.h"
#include "engine/pose/closed_loop.h"
#include "engine/pose/detector.h"
#include "engine/pose/tfjs_graph.h"
#include "render/frame_source_gl.h"

namespace grove::cli {

namespace {

struct PoseCheckArgs {
  std::string detector = "movenet-lightning";
  std::string model = "humanoid15";
  std::string out_dir;
  std::string report;
  std::string models_dir;
  std::string style = "studio";
  std::string backend;
  int size = 384;
  double target = 15;
  bool strict = false;
};

void do_pose_check(const PoseCheckArgs& a) {
  using namespace grove::pose;
  const model::ModelSpec spec = model::load_model(score_cli::model_path(a.model));
  std::vector<LoopCase> cases;
  try {
    cases = loop_cases_for(spec);
  } catch (const std::invalid_argument& e) {
    throw CliError(kUsage, std::string("pose-check: ") + e.what());
  }
  std::unique_ptr<PoseDetector> det;
  try {
    DetectorOptions d;
    d.models_dir = a.models_dir;
    det = make_detector(a.detector, d);
  } catch (const DetectorUnavailable& e) {
    throw CliError(kUnavailable, e.what());
  } catch (const std::invalid_argument& e) {
    throw CliError(kUsage, e.what());
  }
  std::unique_ptr<render::GlFrameSource> frames;
  try {
    frames = std::make_unique<render::GlFrameSource>(a.backend);
  } catch (const std::exception& e) {
    throw CliError(kUnavailable, std::string("pose-check needs an off-screen renderer: ") + e.what());
  }
  LoopOptions o;
  o.size = a.size;
  o.style = a.style;
  o.out_dir = a.out_dir;
  o.mirror_tolerant = !a.strict;
  o.progress = [](int done, int total) {
    if (done == total) std::cerr << "pose-check: " << total << " cases rendered and detected\n";
  };
  const LoopReport r = run_closed_loop(spec, cases, *frames, *det, o);
  const std::string json = loop_report_json(r);
  if (!a.report.empty()) std::ofstream(a.report) << json << "\n";
  std::printf("closed loop: %zu cases (%s style, %dx%d), detector %s, %d comparisons, %d cases failed\n",
              r.cases.size(), a.style.c_str(), a.size, a.size, r.detector.c_str(), r.comparisons, r.failed_cases);
  std::printf("  %-21s %-21s %6s %7s %8s %8s\n", "joint", "model joint", "scored", "missing", "mean deg", "max deg");
  bool ok = r.comparisons > 0;
  for (const JointError& e : r.joints) {
    std::printf("  %-21s %-21s %6d %7d %8.1f %8.1f%s\n", e.logical.c_str(), e.model_joint.c_str(), e.scored, e.missing,
                e.mean_abs_deg, e.max_abs_deg, e.mean_abs_deg > a.target ? "  over target" : "");
    ok = ok && e.mean_abs_deg <= a.target;
  }
  std::printf("  mean over all comparisons: %.1f deg (target <= %.0f per joint); %d of %zu cases scored mirrored "
              "(left/right labels swapped: the mannequin has no face); labels as detected: %.1f deg\n",
              r.mean_abs_deg, a.target, r.mirrored_cases, r.cases.size(),
              r.strict_comparisons ? r.strict_sum_deg / r.strict_comparisons : 0.0);
  if (!a.out_dir.empty()) std::printf("debug images in %s\n", a.out_dir.c_str());
  if (!ok) throw CliError(kFailure, "a joint's mean error is over the target (or nothing was compared)");
}

}  // namespace

void add_pose_check_command(CLI::App& app) {
  auto a = std::make_shared<PoseCheckArgs>();
  CLI::App* c = app.add_subcommand(
      "pose-check", "Closed loop: render humanoid15 (or walker16) in 24 known poses, detect, retarget, report the error per joint");
  c->add_option("--detector", a->detector, "detector name (see grove pose --help)");
  c->add_option("--model", a->model, "humanoid15 or walker16 (or a model with the seed's joint names)");
  c->add_option("--out", a->out_dir, "folder for the annotated renders");
  c->add_option("--report", a->report, "write the JSON report here");
  c->add_option("--models-dir", a->models_dir, "TFJS model folder");
  c->add_option("--style", a->style, "render style: studio | sim");
  c->add_option("--size", a->size, "render size in pixels (square)");
  c->add_option("--backend", a->backend, "GL backend (default headless)");
  c->add_flag("--strict", a->strict, "score the labels as detected (no left/right mirroring)");
  c->add_option("--target", a->target, "mean error per joint, degrees, above which the check fails (15)");
  c->footer("Scored: near-side hip/knee/shoulder/elbow pitch in side views; hip and shoulder abduction in front/back views.\n"
            "Exit 1 when a scored joint's mean error is over --target.");
  c->callback([a] {
    guarded([&] { do_pose_check(*a); });
  });
}

}  // namespace grove::cli
