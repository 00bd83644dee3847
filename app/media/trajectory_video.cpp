#include "app/media/trajectory_video.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "render/camera.h"
#include "render/contact_sheet.h"
#include "render/image_io.h"
#include "render/video_writer.h"

namespace grove::render {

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
  const size_t sheet_every = std::max<size_t>(1, (n + 11) / 12);
  const int total = static_cast<int>((n + every - 1) / every);
  for (size_t f = 0; f < n; f += every) {
    const Scene scene = build_scene(spec, frames[f], rq.overlays);
    const reward::Image img =
        gl.renderer().render_image(scene, resolve_camera(rq.camera, rq.view, spec, scene, float(rq.width) / float(rq.height)), rq.style,
                                   rq.width, rq.height);
    video.write(img);
    if (!rq.sheet_path.empty() && f % sheet_every == 0) {
      char caption[32];
      if (f < rq.times.size()) std::snprintf(caption, sizeof caption, "t=%.2fs", rq.times[f]);
      else std::snprintf(caption, sizeof caption, "#%zu", f);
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
