// ViewportRenderer: the viewport's scene through the shared render::GlRenderer, drawn on a
// worker thread with its own headless GL context (render::create_offscreen_context), so a
// slow frame (studio style on a software rasteriser) never stalls the UI: the UI redraws at
// its own rate with the newest finished image. The UI thread hands it the newest request
// (cheap) and uploads each finished image into a window texture the Viewport panel shows.
//
// While the scene or the camera moves, images are drawn in RenderQuality::interactive() (no
// MSAA, a smaller shadow map, one shadow tap) at an internal resolution adapted to the render
// time (50-100% of the display size, scaled up by the blit); 0.4 s after the last change (and
// once the preview stops or pauses) one full-quality image at the display size follows.
#pragma once

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "app/panels/panels.h"
#include "app/studio/core/studio_state.h"

namespace grove::render { struct GlApi; }

namespace grove::studio {

// Finished viewport images since the last reset_stats(), for `--report`.
struct ViewportStats {
  int images = 0;
  int interactive_images = 0;   // drawn in the interactive quality
  double seconds = 0;           // wall time since the reset
  double images_per_second = 0;
  double mean_ms = 0;           // per image on the viewport's thread (scene to read-back)
  panels::ViewportUi::Parts mean_parts;
  double mean_pixels = 0;       // internal resolution, pixels per image
};

class ViewportRenderer {
 public:
  explicit ViewportRenderer(const render::GlApi& window_gl);
  ~ViewportRenderer();
  ViewportRenderer(const ViewportRenderer&) = delete;
  ViewportRenderer& operator=(const ViewportRenderer&) = delete;
  // UI thread, once a frame: uploads the latest finished image and queues a new picture when
  // something visible changed. Updates ui.texture / tex size / render_status / timings.
  void render(const ViewportView& view, panels::ViewportUi& ui);
  // Copies the image into the bound window framebuffer at the rect the panel reserved
  // (call under the UI: Window::end_frame's underlay). fb_h flips to GL's bottom-up rows.
  void blit(const panels::ViewportUi& ui, int fb_h);

  ViewportStats stats() const;
  void reset_stats();

 private:
  struct Request;
  struct Result;
  void run();
  void upload(const Result& res, panels::ViewportUi& ui);

  const render::GlApi& gl_;
  unsigned tex_ = 0;
  int tex_w_ = 0, tex_h_ = 0;  // the texture's storage size
  unsigned read_fbo_ = 0;  // tex_ as a read framebuffer, for blit()
  std::string last_key_;
  std::string last_scene_key_;  // the key without size and quality: what counts as motion
  std::chrono::steady_clock::time_point last_motion_{};
  float motion_scale_ = 1.0f;  // internal resolution while moving (adapted to the render time)

  // Statistics (UI thread).
  std::chrono::steady_clock::time_point stats_start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_image_{};
  ViewportStats sum_;

  std::mutex mu_;
  std::condition_variable cv_;
  std::unique_ptr<Request> pending_;   // newest request, replaced by newer ones
  std::unique_ptr<Result> done_;       // newest finished image
  uint64_t next_id_ = 0;
  bool stop_ = false;
  std::string status_;                 // the worker could not start
  std::thread worker_;
};

}  // namespace grove::studio
