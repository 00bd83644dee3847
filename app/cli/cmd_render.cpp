// grove render: single frames, trajectories to MP4, contact sheets, style comparisons, batch
// rendering with a manifest, and (re)building the studio mannequin asset.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/cli/commands.h"
#include "app/cli/library_errors.h"
#include "app/cli/progress.h"
#include "engine/model/model_loader.h"
#include "engine/project/project_file.h"
#include "render/camera.h"
#include "render/contact_sheet.h"
#include "render/frame_source_gl.h"
#include "render/image_io.h"
#include "render/mannequin_builder.h"
#include "app/media/render_job.h"
#include "app/media/trajectory_video.h"
#include "render/video_writer.h"

namespace grove::cli {

namespace {

namespace fs = std::filesystem;
using namespace grove::render;

struct RenderArgs {
  std::string target;
  std::string pose = "zero";
  std::string states;
  std::string style = "both";
  std::string camera = "track";
  std::string size = "224";
  std::string out = "renders";
  std::string batch;
  std::string shard;
  int merge_shards = 0;
  std::string overlay;
  std::string backend;
  int every = 1;
  double fps = 30;
  bool build_mannequin = false;
};

std::string model_path_of(const std::string& target) {
  if (fs::path(target).extension() == ".toml") {
    const project::Project p = project::load_project(target);
    return p.resolve(p.model.path);
  }
  return target;
}


SceneOptions overlay_options(const std::string& list, size_t bodies) {
  SceneOptions o;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item == "skeleton") o.skeleton = true;
    else if (item == "com") o.com = true;
    else if (item.empty()) continue;
    else throw std::invalid_argument("unknown overlay '" + item + "' (valid: skeleton, com)");
  }
  return o;
}

void run_render(const RenderArgs& a) {
  if (!a.batch.empty()) {
    BatchSpec b = load_batch(a.batch);
    if (!a.out.empty() && a.out != "renders") b.out_dir = a.out;
    if (a.merge_shards > 0) {
      try {
        std::cout << merge_batch_shards(b.out_dir, a.merge_shards) << "\n";
      } catch (const std::runtime_error& e) {
        throw CliError(kFailure, e.what());
      }
      return;
    }
    Shard shard;
    if (!a.shard.empty()) {
      try {
        shard = parse_shard(a.shard);
      } catch (const std::invalid_argument& e) {
        throw CliError(kUsage, e.what());
      }
    }
    ProgressBar bar;
    BatchResult r = run_batch(b, [&](int done, int total) { bar.update("render", done, total); }, shard);
    bar.finish();
    std::cout << r.manifest << "\n";
    std::cerr << "rendered " << r.rendered << ", already done " << r.skipped << "\n";
    return;
  }
  if (a.build_mannequin) {
    const std::string model = a.target.empty() ? std::string(GROVE_SOURCE_DIR) + "/models/humanoid15.xml" : model_path_of(a.target);
    const model::ModelSpec spec = model::load_model(model);
    const MannequinMesh m = build_mannequin(spec);
    const std::string out = a.out == "renders" ? default_mannequin_path() : a.out;
    write_gltf(m, build_scene(spec, defined_pose_states(spec)).bones, out);
    load_mannequin(out);  // read back through assimp: what the renderer will see
    std::cout << out << " (" << m.vertex_count() << " vertices, " << m.indices.size() / 3 << " triangles)\n";
    return;
  }
  if (a.target.empty()) throw CliError(kUsage, "render needs a MODEL or PROJECT (or --batch FILE)");
  int w = 0, h = 0;
  parse_size(a.size, &w, &h);
  std::vector<Style> styles;
  if (a.style == "both") styles = {Style::Sim, Style::Studio};
  else styles = {parse_style(a.style)};
  const model::ModelSpec spec = model::load_model(model_path_of(a.target));
  const std::vector<CameraView> views = expand_cameras({a.camera}, spec);
  const SceneOptions overlays = overlay_options(a.overlay, spec.bodies.size());
  if (a.every < 1) throw std::invalid_argument("--every must be >= 1");
  GlFrameSource gl(a.backend);
  fs::create_directories(a.out);
  const std::string cam_tag = [&] {
    std::string s = a.camera;
    for (char& c : s) if (c == ':' || c == '/') c = '_';
    return s;
  }();

  if (!a.states.empty()) {
    // A trajectory: one MP4 per style and view (read back to check), plus a contact sheet.
    const Trajectory traj = read_states_csv(a.states, spec);
    const std::string stem = fs::path(a.states).stem().string();
    for (Style s : styles)
      for (const auto& v : views) {
        const std::string base = (fs::path(a.out) / (stem + "_" + to_string(s) + "_" + cam_tag +
                                                     (views.size() > 1 ? "_" + std::to_string(v.view) : ""))).string();
        TrajectoryVideoRequest rq;
        rq.style = s;
        rq.camera = v.camera;
        rq.view = v.view;
        rq.width = w, rq.height = h;
        rq.fps = a.fps;
        rq.every = a.every;
        rq.overlays = overlays;
        rq.video_path = base + ".mp4";
        rq.sheet_path = base + "_sheet.png";
        rq.sheet_title = stem + " - " + to_string(s) + " - " + v.label();
        rq.times = traj.times;
        ProgressBar bar;
        const TrajectoryVideo out = render_trajectory_video(
            gl, spec, traj.frames, rq, [&](int done, int total) { bar.update("video", done, total); });
        bar.finish();
        std::cout << out.video_path << " (" << out.codec << ", " << out.frames << " frames " << w << "x" << h << ")\n"
                  << out.sheet_path << "\n";
      }
    return;
  }

  // Single pose: one PNG per style and view, a ring sheet, and a side-by-side comparison.
  const std::vector<float> states = pose_states(spec, a.pose);
  const Scene scene = build_scene(spec, states, overlays);
  const std::string stem = a.pose == "zero" ? spec.name + "_zero" : fs::path(a.pose).stem().string();
  std::vector<std::vector<reward::Image>> frames(views.size());
  for (Style s : styles) {
    std::vector<SheetCell> ring;
    for (size_t i = 0; i < views.size(); ++i) {
      const auto& v = views[i];
      const reward::Image img = gl.renderer().render_image(scene, resolve_camera(v.camera, v.view, spec, scene, float(w) / float(h)), s, w, h);
      const std::string path = (fs::path(a.out) / (stem + "_" + to_string(s) + "_" + cam_tag +
                                                    (views.size() > 1 ? "_" + std::to_string(v.view) : "") + ".png")).string();
      write_png(path, img);
      std::cout << path << "\n";
      frames[i].push_back(img);
      ring.push_back({img, v.label()});
    }
    if (views.size() > 1) {
      const std::string path = (fs::path(a.out) / (stem + "_" + to_string(s) + "_" + cam_tag + "_sheet.png")).string();
      write_png(path, contact_sheet(ring, int(views.size())));
      std::cout << path << "\n";
    }
  }
  if (styles.size() > 1)
    for (size_t i = 0; i < views.size(); ++i) {
      std::vector<std::string> caps;
      for (Style s : styles) caps.push_back(to_string(s));
      const std::string path = (fs::path(a.out) / (stem + "_compare_" + cam_tag +
                                                    (views.size() > 1 ? "_" + std::to_string(views[i].view) : "") + ".png")).string();
      write_png(path, side_by_side(frames[i], caps));
      std::cout << path << "\n";
    }
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Render a model off-screen (OSMesa): frames, MP4s of trajectories, contact sheets, style comparisons");
  cmd->add_option("target", args->target, "model file (MJCF/URDF) or project (.toml)");
  cmd->add_option("--pose", args->pose, "pose JSON file, or 'zero' for the defined pose")->capture_default_str();
  cmd->add_option("--states", args->states, "trajectory CSV (grove sim --out): renders an MP4 and a contact sheet");
  cmd->add_option("--style", args->style, "sim | studio | both")->capture_default_str();
  cmd->add_option("--camera", args->camera, "free | track | ring:N | a camera of the model")->capture_default_str();
  cmd->add_option("--size", args->size, "frame size: N (square) or WxH, even, 2..8192")->capture_default_str();
  cmd->add_option("--out", args->out, "output folder (with --build-mannequin: the .gltf path)")->capture_default_str();
  cmd->add_option("--every", args->every, "trajectory: render every Nth frame")->capture_default_str();
  cmd->add_option("--fps", args->fps, "trajectory: video frame rate")->capture_default_str();
  cmd->add_option("--overlay", args->overlay, "comma list: skeleton, com");
  cmd->add_option("--backend", args->backend, "headless GL backend (default: $GROVE_GL_BACKEND or osmesa)");
  cmd->add_option("--batch", args->batch, "batch TOML: poses/trajectories x styles x cameras -> images + manifest.jsonl");
  cmd->add_option("--shard", args->shard,
                  "--batch: render shard I/N only (items I, I+N, ...; manifest.shard-I-of-N.jsonl; resumable)");
  cmd->add_option("--merge-shards", args->merge_shards,
                  "--batch: join the N shard manifests into manifest.jsonl (checks every image is there)")
      ->check(CLI::Range(1, 100000));
  cmd->add_flag("--build-mannequin", args->build_mannequin,
                "rebuild assets/mannequin/mannequin.gltf from the humanoid15 model (or TARGET)");
  cmd->callback([args] { guarded([&] { run_render(*args); }); });
}

}  // namespace grove::cli
