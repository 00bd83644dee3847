// ViewportRenderer: draws the viewport's scene through the shared render::GlRenderer into a
// texture the Viewport panel shows. Runs on the UI thread (it owns the window's GL context)
// and re-renders only when the picture would change (new body states, camera, style, size).
#pragma once

#include <memory>
#include <string>

#include "app/panels/panels.h"
#include "app/studio/studio_state.h"

namespace grove::render { class GlRenderer; class GlContext; struct GlApi; struct Scene; struct CameraPose; }

namespace grove::studio {

class ViewportRenderer {
 public:
  ViewportRenderer(render::GlContext& context, const render::GlApi& gl);
  ~ViewportRenderer();
  // Updates ui.texture / tex size / render_status / render_ms.
  void render(const ViewportView& view, panels::ViewportUi& ui);
  std::string status() const { return status_; }

 private:
  bool ensure_target(int w, int h);
  render::GlContext& context_;
  const render::GlApi& gl_;
  std::unique_ptr<render::GlRenderer> renderer_;
  std::string status_;       // the renderer could not start
  std::string frame_error_;  // the last frame failed (bad states, missing asset)
  unsigned fbo_ = 0, tex_ = 0;
  int w_ = 0, h_ = 0;
  std::string last_key_;
};

}  // namespace grove::studio
