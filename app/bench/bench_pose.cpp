// grove bench pose: MoveNet lightning through Grove's TFJS runner (LibTorch) beside
// @tensorflow/tfjs in Node (pure JS CPU backend) on the same image, in the same run.
#include <CLI/CLI.hpp>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <thread>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "engine/pose/detector.h"
#include "engine/pose/image_load.h"
#include "engine/pose/movenet_detector.h"
#include "engine/pose/tfjs_graph.h"

namespace grove::cli {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct BenchPoseArgs {
  std::string model = "movenet-lightning";
  std::string image = std::string(GROVE_SOURCE_DIR) + "/tests/testdata/pose/render_192.png";
  std::string models_dir;
  std::string reference_dir = std::string(GROVE_SOURCE_DIR) + "/tests/testdata/pose/tfjs_reference";
  int runs = 30;
  int threads = 1;
  bool peer = true;
};

// The Node peer: make_reference.js --bench (needs `npm ci` in the reference folder).
double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

nlohmann::json run_peer(const BenchPoseArgs& a, const std::string& models_dir, const std::string& image) {
  const fs::path script = fs::path(a.reference_dir) / "make_reference.js";
  if (!fs::exists(fs::path(a.reference_dir) / "node_modules" / "@tensorflow" / "tfjs"))
    return {{"error", "tfjs not installed in " + a.reference_dir + " (scripts/setup.sh runs npm ci there)"}};
  const std::string cmd = "node '" + script.string() + "' --bench '" + models_dir + "' '" + a.model + "' '" + image +
                          "' " + std::to_string(a.runs) + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {{"error", "cannot run node"}};
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int rc = pclose(p);
  try {
    const size_t brace = out.rfind("{\"model\"");
    if (rc == 0 && brace != std::string::npos) return nlohmann::json::parse(out.substr(brace));
  } catch (const std::exception&) {
  }
  return {{"error", "node exited " + std::to_string(rc) + ": " + out.substr(0, 400)}};
}

void bench_pose(const BenchPoseArgs& a) {
  using namespace grove::pose;
  if (a.model != "movenet-lightning" && a.model != "movenet-thunder")
    throw CliError(kUsage, "bench pose: --model must be movenet-lightning or movenet-thunder");
  if (a.runs < 1) throw CliError(kUsage, "bench pose: --runs must be >= 1");
  const std::string dir = a.models_dir.empty() ? human_models_dir() : a.models_dir;
  cv::Mat img;
  std::unique_ptr<MoveNetDetector> det;
  try {
    img = load_image(a.image);
    det = std::make_unique<MoveNetDetector>(a.model.substr(8), dir + "/" + a.model + ".json");
  } catch (const ImageError& e) {
    throw CliError(kBadInput, e.what());
  } catch (const TfjsError& e) {
    throw CliError(kUnavailable, std::string(e.what()) + " (grove models install movenet)");
  }
  set_torch_threads(a.threads);
  const int size = a.model == "movenet-lightning" ? 192 : 256;
  Letterbox lb;
  const NdArray input = letterbox_input(img, size, size, false, &lb);
  const std::string key = det->graph().inputs().at(0).key;
  for (int i = 0; i < 3; ++i) det->graph().run({{key, input}});
  // Wall time per run (mean and best) and this thread's CPU time: with one intra-op thread
  // LibTorch computes on the calling thread, so CPU ms is the one-core cost even when the
  // machine is shared (wall time then includes waiting for the core).
  double best = 1e30;
  const double cpu0 = thread_cpu_ms();
  auto t0 = Clock::now();
  for (int i = 0; i < a.runs; ++i) {
    const auto r0 = Clock::now();
    det->graph().run({{key, input}});
    best = std::min(best, std::chrono::duration<double, std::milli>(Clock::now() - r0).count());
  }
  const double graph_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count() / a.runs;
  const double graph_cpu_ms = (thread_cpu_ms() - cpu0) / a.runs;
  std::map<std::string, double> op_ms;
  det->graph().run({{key, input}}, {}, &op_ms);
  t0 = Clock::now();
  for (int i = 0; i < a.runs; ++i) det->detect(img);
  const double detect_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count() / a.runs;
  nlohmann::json j;
  j["bench"] = "pose";
  j["model"] = a.model;
  j["image"] = a.image;
  j["image_size"] = {img.cols, img.rows};
  j["runs"] = a.runs;
  j["grove"] = {{"runner", "TfjsGraph on LibTorch (CPU)"}, {"threads", a.threads}, {"graph_ms_per_image", graph_ms},
                {"graph_best_ms", best}, {"graph_cpu_ms_per_image", graph_cpu_ms}, {"detect_ms_per_image", detect_ms},
                {"op_ms_one_run", op_ms}};
  j["load_average"] = load_average();
  j["cores"] = std::thread::hardware_concurrency();
  j["target_ms_per_image"] = 30;
  // The target is for one core: judged on this thread's CPU time (wall time is shared).
  j["meets_target"] = graph_cpu_ms <= 30;
  if (a.peer) {
    nlohmann::json peer = run_peer(a, dir, a.image);
    j["tfjs_node"] = peer;
    if (peer.contains("ms_per_image")) j["speedup_vs_tfjs"] = peer["ms_per_image"].get<double>() / graph_ms;
    if (peer.contains("cpu_ms_per_image"))
      j["cpu_speedup_vs_tfjs"] = peer["cpu_ms_per_image"].get<double>() / graph_cpu_ms;
  }
  std::cout << j.dump(2) << "\n";
}

}  // namespace

void add_bench_pose(CLI::App& bench) {
  auto a = std::make_shared<BenchPoseArgs>();
  CLI::App* c = bench.add_subcommand(
      "pose", "MoveNet ms/image: Grove's TFJS runner (LibTorch, one thread) beside @tensorflow/tfjs in Node");
  c->add_option("--model", a->model, "movenet-lightning | movenet-thunder");
  c->add_option("--image", a->image, "image (PNG/JPEG) to run on");
  c->add_option("--runs", a->runs, "timed runs (after 3 warm-up runs)");
  c->add_option("--threads", a->threads, "LibTorch intra-op threads (the target is for one)");
  c->add_option("--models-dir", a->models_dir, "TFJS model folder (default: the model store's human-models-3.0.4)");
  c->add_option("--reference-dir", a->reference_dir, "folder of make_reference.js with node_modules (the peer)");
  c->add_flag("!--no-peer", a->peer, "skip the tfjs-in-Node peer");
  c->callback([a] { bench_pose(*a); });
}

}  // namespace grove::cli
