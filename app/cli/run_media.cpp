#include "app/cli/run_media.h"

#include <cmath>
#include <filesystem>
#include <map>

#include "engine/model/body_state.h"
#include "render/gl_context.h"
#include "render/image_io.h"
#include "render/line_plot.h"
#include "app/media/trajectory_video.h"

namespace grove::cli {

namespace fs = std::filesystem;
using namespace grove::render;  // plots, PNG, GL frames and trajectory videos

void write_run_plots(project::RunResult& r) {
  if (r.curve.empty()) return;
  fs::create_directories(fs::path(r.run_dir) / "plots");
  const bool rl = r.curve_x == "iteration";
  PlotSpec total;
  total.title = rl ? "mean episode return" : "reward of the executed state";
  total.x_label = rl ? "iteration" : "simulated time (s)";
  total.y_label = rl ? "return" : "reward";
  PlotSeries s{rl ? "return" : "reward"};
  // Components: one series each, in first-seen order.
  std::vector<std::string> names;
  std::map<std::string, PlotSeries> comp;
  PlotSeries expert{"expert reward"};
  for (const auto& p : r.curve) {
    s.x.push_back(p.x);
    s.y.push_back(p.value);
    for (const auto& [k, v] : p.components) {
      if (!comp.count(k)) names.push_back(k), comp[k].name = k;
      comp[k].x.push_back(p.x);
      comp[k].y.push_back(v);
    }
    if (p.has_expert) expert.x.push_back(p.x), expert.y.push_back(p.expert);
  }
  total.series.push_back(s);
  auto save = [&](const PlotSpec& spec, const std::string& file, const std::string& kind) {
    try {
      write_png((fs::path(r.run_dir) / "plots" / file).string(), line_plot(spec));
      r.media.emplace_back(kind, "plots/" + file);
    } catch (const std::invalid_argument& e) {
      r.messages.push_back(std::string("plot ") + file + " skipped: " + e.what());
    }
  };
  save(total, rl ? "return.png" : "reward.png", rl ? "plot: return" : "plot: reward");
  if (!names.empty()) {
    PlotSpec all;
    all.title = "reward components";
    all.x_label = total.x_label;
    all.y_label = "mean per step";
    for (const auto& n : names) all.series.push_back(comp[n]);
    save(all, "components.png", "plot: components");
    // One plot per component, so small terms are readable next to large ones.
    for (const auto& n : names) {
      PlotSpec one;
      one.title = n;
      one.x_label = total.x_label;
      one.width = 480, one.height = 300;
      one.series.push_back(comp[n]);
      std::string file = "component_";
      for (char c : n) file += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      save(one, file + ".png", "plot: " + n);
    }
  }
  if (!expert.x.empty()) {
    PlotSpec e;
    e.title = "expert reward (seed 000 C.2)";
    e.x_label = total.x_label;
    e.series.push_back(expert);
    save(e, "expert.png", "plot: expert reward");
  }
}

void write_run_media(const model::ModelSpec& spec, project::RunResult& r, const RunMediaOptions& o,
                     const std::function<void(const std::string&, int, int)>& progress) {
  write_run_plots(r);
  if (!o.video || r.frames == 0) return;
  const size_t stride = spec.bodies.size() * model::kBodyStateWidth;
  if (r.trajectory.size() < stride * static_cast<size_t>(r.frames)) {
    r.messages.push_back("videos skipped: the result trajectory does not match the model");
    return;
  }
  // Subsample long trajectories evenly; the video plays at the same speed.
  int every = std::max(1, (r.frames + o.max_video_frames - 1) / o.max_video_frames);
  std::vector<std::vector<float>> frames;
  std::vector<double> times;
  for (int f = 0; f < r.frames; f += every) {
    frames.emplace_back(r.trajectory.begin() + f * stride, r.trajectory.begin() + (f + 1) * stride);
    times.push_back(f * r.frame_dt);
  }
  int h = o.height - o.height % 2;
  int w = static_cast<int>(std::lround(h * 4.0 / 3.0));
  w -= w % 2;
  try {
    GlFrameSource gl(o.backend);
    fs::create_directories(fs::path(r.run_dir) / "result");
    for (const auto& style_name : o.styles) {
      TrajectoryVideoRequest rq;
      rq.style = parse_style(style_name);
      rq.camera = o.camera;
      rq.width = w, rq.height = h;
      rq.fps = 1.0 / (r.frame_dt * every);
      rq.video_path = (fs::path(r.run_dir) / "result" / ("video_" + style_name + ".mp4")).string();
      rq.sheet_path = (fs::path(r.run_dir) / "result" / ("sheet_" + style_name + ".png")).string();
      rq.sheet_title = r.project_name + " - " + style_name;
      rq.times = times;
      TrajectoryVideo v = render_trajectory_video(gl, spec, frames, rq, [&](int i, int n) {
        if (progress) progress("video " + style_name, i, n);
      });
      r.media.emplace_back("video (" + style_name + ", " + v.codec + ", " + std::to_string(v.frames) + " frames)",
                           "result/video_" + style_name + ".mp4");
      r.media.emplace_back("contact sheet (" + style_name + ")", "result/sheet_" + style_name + ".png");
    }
  } catch (const std::exception& e) {
    r.messages.push_back(std::string("videos not written: ") + e.what());
  }
}

}  // namespace grove::cli
