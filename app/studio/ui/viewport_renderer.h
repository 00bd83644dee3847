// ViewportRenderer: the viewport's scene through the shared render::GlRenderer, drawn on a
// worker thread with its own headless GL context (render::create_offscreen_context), so a
// slow frame (studio style on a software rasteriser: shadows, MSAA) never stalls the UI.
// The UI thread hands it the newest request (cheap) and uploads each finished image into
// a window texture the Viewport panel shows.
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

class ViewportRenderer {
 public:
  explicit ViewportRenderer(const render::GlApi& window_gl);
  ~ViewportRenderer();
  ViewportRenderer(const ViewportRenderer&) = delete;
  ViewportRenderer& operator=(const ViewportRenderer&) = delete;
  // UI thread, once a frame: queues a new picture when something visible changed, and
  // uploads the latest finished one. Updates ui.texture / tex size / render_status / render_ms.
  void render(const ViewportView& view, panels::ViewportUi& ui);
  // Copies the image into the bound window framebuffer at the rect the panel reserved
  // (call under the UI: Window::end_frame's underlay). fb_h flips to GL's bottom-up rows.
  void blit(const panels::ViewportUi& ui, int fb_h);

 private:
  struct Request;
  struct Result;
  void run();

  const render::GlApi& gl_;
  unsigned tex_ = 0;
  unsigned read_fbo_ = 0;  // tex_ as a read framebuffer, for blit()
  std::string last_key_;
  uint64_t uploaded_ = 0;
  uint64_t seen_version_ = 0;
  std::chrono::steady_clock::time_point last_motion_{};
  float motion_scale_ = 1.0f;  // internal resolution while moving (adapted to the render time)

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
