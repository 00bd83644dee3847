#include "app/media/trajectory_video.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "render/camera.h"
#include "render/contact_sheet.h"
#include "render/image_io.h"
#include "render/video_writer.h"

namespace grove::render {

SheetFrames sheet_frames(const std::vector<std::vector<float>>& frames, size_t every) {
  SheetFrames out;
  const size_t n = frames.size();
  if (n == 0 || every == 0) return out;
  const size_t sheet_every = std::max<size_t>(1, (n + 11) / 12);
  for (size_t f = 0; f < n; f += every)
    if (f % sheet_every == 0) out.frames.push_back(f);
  const size_t z = model::body_index(0, model::body_state::kPos + 2);
  if (frames[0].size() <= z) return out;
  size_t peak = 0;
  for (size_t f = 0; f < n; f += every)
    if (frames[f].size() > z && frames[f][z] > frames[peak][z]) peak = f;
  constexpr float kAirborne = 0.05f;  // m above the first frame: a jump (0.09 m in the gallery), not a step
  if (frames[peak][z] - frames[0][z] < kAirborne) return out;
  if (std::find(out.frames.begin(), out.frames.end(), peak) == out.frames.end()) {
    auto dist = [&](size_t f) { return f > peak ? f - peak : peak - f; };
    size_t nearest = 0;
    for (size_t i = 1; i < out.frames.size(); ++i)
      if (dist(out.frames[i]) < dist(out.frames[nearest])) nearest = i;
    out.frames[nearest] = peak;
  }
  out.peak = peak;
  return out;
}

TrajectoryVideo render_trajectory_video(GlFrameSource& gl, const model::ModelSpec& spec,
                                        const std::vector<std::vector<float>>& frames,
                                        const TrajectoryVideoRequest& rq,
                                        const std::function<void(int, int)>& progress) {
  if (frames.empty()) throw std::invalid_argument(rq.video_path + ": no frames to render");
  if (rq.every < 1) throw std::invalid_argument("every must be >= 1");
  check_frame_size(rq.width, rq.height);
  VideoWriter video(rq.video_path, rq.width, rq.height, rq.fps);
  std::vector<SheetCell> sheet;
  const size_t n = frames.size();
  const size_t every = static_cast<size_t>(rq.every);
  const SheetFrames cells = rq.sheet_path.empty() ? SheetFrames{} : sheet_frames(frames, every);
  const int total = static_cast<int>((n + every - 1) / every);
  for (size_t f = 0; f < n; f += every) {
    const Scene scene = build_scene(spec, frames[f], rq.overlays);
    const reward::Image img =
        gl.renderer().render_image(scene, resolve_camera(rq.camera, rq.view, spec, scene, float(rq.width) / float(rq.height)), rq.style,
                                   rq.width, rq.height);
    video.write(img);
    if (std::find(cells.frames.begin(), cells.frames.end(), f) != cells.frames.end()) {
      char caption[40];
      const char* peak = f == cells.peak ? " peak" : "";
      if (f < rq.times.size()) std::snprintf(caption, sizeof caption, "t=%.2fs%s", rq.times[f], peak);
      else std::snprintf(caption, sizeof caption, "#%zu%s", f, peak);
      sheet.push_back({img, caption});
    }
    if (progress) progress(static_cast<int>(f / every) + 1, total);
  }
  video.close();
  const VideoInfo info = probe_video(rq.video_path);
  if (info.frames != video.frames() || info.width != rq.width || info.height != rq.height)
    throw std::runtime_error(rq.video_path + " reads back as " + std::to_string(info.frames) + " frames of " +
                             std::to_string(info.width) + "x" + std::to_string(info.height) + ", wrote " +
                             std::to_string(video.frames()) + " of " + std::to_string(rq.width) + "x" +
                             std::to_string(rq.height));
  TrajectoryVideo out{rq.video_path, "", video.codec(), info.frames, info.width, info.height};
  if (!rq.sheet_path.empty()) {
    write_png(rq.sheet_path, contact_sheet(sheet, 0, rq.sheet_title));
    out.sheet_path = rq.sheet_path;
  }
  return out;
}

}  // namespace grove::render
