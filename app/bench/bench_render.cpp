// grove bench render: frames/s per style at 224x224 and 640x480: single (one scene
// re-rendered, read back each time), sequential (32 distinct poses x 5 ring views, one
// FrameSource::render call each, scene building included) and batch (the same 160 frames
// through FrameSource::render_batch, 32 per call: atlas tiles, one read-back per atlas). Peer in the same run: MuJoCo's `mujoco-record`
// (Debian libmujoco-samples, under xvfb-run) rendering its humanoid off-screen at the same
// size. `--viewport`: the studio viewport's studio-style image at the size it has in a
// 1280x720 window, per part (shadow pass, draw, MSAA resolve, read-back) for the full and the
// interactive quality, the internal resolutions the viewport uses while moving, and without
// the floor; the full quality is the peer. Prints one JSON document; a measurement, not a test.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <thread>
#include <sys/resource.h>
#include <unistd.h>

#include "app/cli/commands.h"
#include "engine/model/kinematics.h"
#include "engine/model/model_loader.h"
#include "render/camera.h"
#include "render/frame_source_gl.h"
#include "render/gl_context.h"
#include "render/gl_renderer.h"
#include "render/mannequin.h"
#include "render/mannequin_lod.h"

namespace grove::cli {

namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// CPU seconds of every thread of this process so far (the rasteriser's threads included).
double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Poses for the batch: the defined pose with every dof swung by a deterministic pattern.
std::vector<std::vector<float>> bench_poses(const model::ModelSpec& spec, int n) {
  const auto layout = model::dof_layout(spec);
  const auto base = model::default_dof_positions(spec);
  std::vector<std::vector<float>> out;
  for (int i = 0; i < n; ++i) {
    std::vector<double> q = base;
    for (size_t d = 0; d < q.size(); ++d) {
      double t = 0.5 + 0.5 * std::sin(0.7 * double(i) + 1.3 * double(d));
      if (layout[d].limited) q[d] = layout[d].lo + t * (layout[d].hi - layout[d].lo);
    }
    out.push_back(model::forward_kinematics(spec, q));
  }
  return out;
}

// mujoco-record writes raw RGB at the model's offscreen size, so the peer gets a copy of the
// model with <global offwidth/offheight> set to the size under test. Frames/s excludes start-up
// (measured by a near-empty run).
nlohmann::json mujoco_peer(int w, int h, double seconds) {
  const std::string src = "/usr/share/mujoco/model/humanoid/humanoid.xml";
  if (!fs::exists(src)) return {{"skipped", "no " + src + " (install libmujoco-samples)"}};
  if (std::system("command -v mujoco-record >/dev/null 2>&1 && command -v xvfb-run >/dev/null 2>&1") != 0)
    return {{"skipped", "mujoco-record or xvfb-run not installed"}};
  std::ifstream in(src);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string xml = std::regex_replace(ss.str(), std::regex("offwidth=\"[0-9]+\""), "offwidth=\"" + std::to_string(w) + "\"");
  xml = std::regex_replace(xml, std::regex("offheight=\"[0-9]+\""), "offheight=\"" + std::to_string(h) + "\"");
  const fs::path dir = fs::temp_directory_path() / ("grove_bench_render_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path model = dir / "humanoid.xml";
  std::ofstream(model) << xml;
  auto run = [&](double duration, int fps) {
    std::ostringstream dur;
    dur << duration;  // "2", "0.1": mujoco-record rejects some fixed-point spellings
    const std::string cmd = "xvfb-run -a mujoco-record " + model.string() + " " + dur.str() + " " +
                            std::to_string(fps) + " " + (dir / "out.rgb").string() + " >/dev/null 2>&1";
    auto t0 = Clock::now();
    int rc = std::system(cmd.c_str());
    double t = seconds_since(t0);
    std::error_code ec;
    auto bytes = fs::file_size(dir / "out.rgb", ec);
    return std::make_tuple(rc, t, ec ? 0.0 : double(bytes) / (3.0 * w * h));
  };
  // mujoco-record fails for durations under one frame; 0.1 s is its start-up run.
  const int fps = 30;
  auto [rc0, t0, f0] = run(0.1, fps);
  auto [rc1, t1, f1] = run(seconds, fps);
  fs::remove_all(dir);
  // mujoco-record sometimes exits 1 after writing every frame: judge it by the frames written.
  if (f1 <= f0) return {{"skipped", "mujoco-record wrote no frames (exit " + std::to_string(rc1) + ")"}};
  return {{"tool", "mujoco-record"}, {"model", src}, {"frames", f1 - f0}, {"seconds", t1 - t0},
          {"fps", (f1 - f0) / std::max(t1 - t0, 1e-6)},
          {"exit_codes", {rc0, rc1}},
          {"note", "includes simulation; GLX llvmpipe under Xvfb; start-up subtracted"}};
}

void run_bench(double seconds, bool peer) {
  const model::ModelSpec spec = model::load_model(std::string(GROVE_SOURCE_DIR) + "/models/humanoid15.xml");
  render::GlFrameSource gl;
  const auto poses = bench_poses(spec, 32);
  nlohmann::json j;
  j["benchmark"] = "render";
  j["model"] = spec.name;
  j["gl"] = gl.renderer().gl_renderer_name() + " / " + gl.renderer().gl_version();
  j["hardware_threads"] = std::thread::hardware_concurrency();
  const char* lp = std::getenv("LP_NUM_THREADS");
  j["LP_NUM_THREADS"] = lp ? lp : "default";
  for (auto [w, h] : {std::pair{224, 224}, std::pair{640, 480}}) {
    const std::string size = std::to_string(w) + "x" + std::to_string(h);
    for (const char* style : {"sim", "studio"}) {
      reward::FrameRequest req;
      req.style = style;
      req.width = w;
      req.height = h;
      req.camera = "track";
      gl.render(spec, poses[0], req);  // warm-up: shaders, targets, mannequin upload
      int n = 0;
      auto t0 = Clock::now();
      while (seconds_since(t0) < seconds || n < 3) gl.render(spec, poses[0], req), ++n;
      const double single = n / seconds_since(t0);
      req.camera = "ring:5";
      n = 0;
      t0 = Clock::now();
      while (seconds_since(t0) < seconds || n < 5) {
        req.view = n % 5;
        gl.render(spec, poses[size_t(n / 5) % poses.size()], req);
        ++n;
      }
      const double sequential = n / seconds_since(t0);
      // The same frames through FrameSource::render_batch (atlas tiles, one read-back each).
      std::vector<reward::FrameJob> jobs;
      for (const auto& pose : poses)
        for (int v = 0; v < 5; ++v) {
          reward::FrameJob job;
          job.body_states = &pose;
          job.request = req;
          job.request.view = v;
          jobs.push_back(job);
        }
      // Calls of 32 frames, a CLIP encoder batch (the clip scorer's default): one call for all
      // 160 would mostly measure the kernel zeroing fresh pages for the images it returns.
      const size_t per_call = 32;
      auto batch_pass = [&] {
        int frames = 0;
        for (size_t a = 0; a < jobs.size(); a += per_call) {
          std::vector<reward::FrameJob> part(jobs.begin() + a, jobs.begin() + std::min(jobs.size(), a + per_call));
          frames += int(gl.render_batch(spec, part).size());
        }
        return frames;
      };
      batch_pass();  // warm-up: atlas target
      n = 0;
      t0 = Clock::now();
      while (seconds_since(t0) < seconds || n == 0) n += batch_pass();
      const double batch = n / seconds_since(t0);
      j["grove"][size][style] = {{"single_fps", single}, {"sequential_fps", sequential}, {"batch_fps", batch},
                                 {"batch_frames_per_call", per_call}};
    }
    if (peer) {
      nlohmann::json p = mujoco_peer(w, h, 2.0);
      if (p.contains("fps"))
        for (const char* style : {"sim", "studio"})
          p["ratio_grove_" + std::string(style) + "_single"] = j["grove"][size][style]["single_fps"].get<double>() / p["fps"].get<double>();
      j["peer"][size] = p;
    }
  }
  j["targets"] = {{"sim_224_fps", 300}, {"studio_224_fps", 30}};
  j["targets_note"] = "batch_fps is what scorers and batch jobs get; single_fps is one frame per call";
  std::cout << j.dump(2) << std::endl;
}

// The studio viewport's image (see the file comment). The size is the Viewport panel's image
// in a 1280x720 window (552x484: app/studio/ui/studio_app.cpp, 358-px side columns, the log and the toolbar).
void run_viewport_bench(double seconds, int width, int height) {
  const model::ModelSpec spec = model::load_model(std::string(GROVE_SOURCE_DIR) + "/models/humanoid15.xml");
  auto ctx = render::create_offscreen_context();
  render::GlRenderer renderer(*ctx);
  renderer.set_timed(true);
  const auto poses = bench_poses(spec, 32);
  nlohmann::json j;
  j["benchmark"] = "render-viewport";
  j["model"] = spec.name;
  j["gl"] = renderer.gl_renderer_name() + " / " + renderer.gl_version();
  j["hardware_threads"] = std::thread::hardware_concurrency();
  const char* lp = std::getenv("LP_NUM_THREADS");
  j["LP_NUM_THREADS"] = lp ? lp : "default";
  j["display_size"] = std::to_string(width) + "x" + std::to_string(height);
  {
    const render::MannequinMesh m = render::load_mannequin(render::default_mannequin_path());
    const render::MannequinMesh c = render::simplified_mannequin(m, 0.025f);
    j["mannequin_vertices"] = {{"full", m.vertex_count()}, {"coarse", c.vertex_count()}};
    j["mannequin_triangles"] = {{"full", m.indices.size() / 3}, {"coarse", c.indices.size() / 3}};
  }
  struct Case {
    const char* name;
    render::RenderQuality quality;
    float scale;
    bool floor;
  };
  const render::RenderQuality full;
  render::RenderQuality no_msaa = full, no_shadow = full, one_tap = full, coarse = full;
  no_msaa.msaa_samples = 0;
  no_shadow.shadow_map_size = 0;
  one_tap.soft_shadows = false;
  coarse.coarse_mannequin = true;
  const auto inter = render::RenderQuality::interactive();
  auto inter_full_mesh = inter;
  inter_full_mesh.coarse_mannequin = false;
  const std::vector<Case> cases{{"full", full, 1.0f, true},
                                {"full_no_floor", full, 1.0f, false},
                                {"no_msaa", no_msaa, 1.0f, true},
                                {"no_shadow_pass", no_shadow, 1.0f, true},
                                {"one_shadow_tap", one_tap, 1.0f, true},
                                {"coarse_mannequin", coarse, 1.0f, true},
                                {"interactive_full_mannequin", inter_full_mesh, 1.0f, true},
                                {"interactive", inter, 1.0f, true},
                                {"interactive_75", inter, 0.75f, true},
                                {"interactive_50", inter, 0.5f, true}};
  double full_ms = 0;
  for (const Case& c : cases) {
    renderer.set_quality(c.quality);
    const int w = std::max(16, int(width * c.scale) & ~1), h = std::max(16, int(height * c.scale) & ~1);
    render::RenderTimings sum;
    double scene_ms = 0;
    int n = 0;
    auto frame = [&](int i) {
      const auto t0 = Clock::now();
      render::Scene scene = render::build_scene(spec, poses[size_t(i) % poses.size()]);
      scene.has_floor = c.floor;
      const render::CameraPose cam = render::track_camera(scene, float(w) / float(h));
      scene_ms += 1e3 * seconds_since(t0);
      render::RenderStats st;
      renderer.render_image(scene, cam, render::Style::Studio, w, h, &st);
      return st.timings;
    };
    frame(0);  // warm-up: targets, shadow map, mannequin
    scene_ms = 0;
    const auto t0 = Clock::now();
    const double cpu0 = process_cpu_seconds();
    while (seconds_since(t0) < seconds || n < 3) {
      const render::RenderTimings t = frame(n++);
      sum.shadow_ms += t.shadow_ms, sum.draw_ms += t.draw_ms, sum.resolve_ms += t.resolve_ms;
      sum.readback_ms += t.readback_ms, sum.total_ms += t.total_ms;
    }
    const double wall = seconds_since(t0);
    const double cpu_per = 1e3 * (process_cpu_seconds() - cpu0) / n;
    const double per = 1e3 * wall / n;
    if (std::string(c.name) == "full") full_ms = per;
    j["cases"][c.name] = {{"size", std::to_string(w) + "x" + std::to_string(h)},
                          {"msaa_samples", c.quality.msaa_samples},
                          {"shadow_map_size", c.quality.shadow_map_size},
                          {"soft_shadows", c.quality.soft_shadows},
                          {"coarse_mannequin", c.quality.coarse_mannequin},
                          {"floor", c.floor},
                          {"frames", n},
                          {"ms_per_image", per},
                          {"images_per_second", n / wall},
                          // What an image costs in CPU (every thread): on an idle machine with
                          // this many cores the wall time is about cpu / cores.
                          {"cpu_ms_per_image", cpu_per},
                          {"speedup_vs_full", full_ms > 0 ? full_ms / per : 1.0},
                          {"parts_ms",
                           {{"scene_and_camera", scene_ms / n},
                            {"shadow_pass", sum.shadow_ms / n},
                            {"draw", sum.draw_ms / n},
                            {"msaa_resolve", sum.resolve_ms / n},
                            {"read_back", sum.readback_ms / n}}}};
  }
  j["note"] = "parts are timed with glFinish after each; under load the wall times include waiting for a core, "
              "cpu_ms_per_image does not";
  j["load_average_1min"] = [] {
    double l[1] = {0};
    return getloadavg(l, 1) == 1 ? l[0] : -1.0;
  }();
  std::cout << j.dump(2) << std::endl;
}

}  // namespace

void add_bench_render(CLI::App& bench) {
  auto seconds = std::make_shared<double>(2.0);
  auto no_peer = std::make_shared<bool>(false);
  auto viewport = std::make_shared<bool>(false);
  auto size = std::make_shared<std::vector<int>>(std::vector<int>{552, 484});
  CLI::App* cmd = bench.add_subcommand("render", "Render frames/s per style (224x224, 640x480; single and batch) vs mujoco-record");
  cmd->add_option("--seconds", *seconds, "time per measurement")->capture_default_str();
  cmd->add_flag("--no-peer", *no_peer, "skip the mujoco-record peer");
  cmd->add_flag("--viewport", *viewport,
                "instead: the studio viewport's studio-style image per part, full vs interactive quality");
  cmd->add_option("--viewport-size", *size, "W H of the viewport image (default: its size in a 1280x720 window)")
      ->expected(2)
      ->check(CLI::Range(16, 8192));
  cmd->callback([seconds, no_peer, viewport, size] {
    try {
      if (*viewport)
        run_viewport_bench(*seconds, (*size)[0], (*size)[1]);
      else
        run_bench(*seconds, !*no_peer);
    } catch (const render::GlUnavailable& e) {
      throw CliError(kUnavailable, e.what());
    } catch (const render::AssetError& e) {
      throw CliError(kUnavailable, e.what());
    }
  });
}

}  // namespace grove::cli
