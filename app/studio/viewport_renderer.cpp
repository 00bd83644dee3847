#include "app/studio/viewport_renderer.h"

#include <chrono>
#include <cstdio>

#include "render/camera.h"
#include "render/gl_renderer.h"
#include "render/scene.h"

namespace grove::studio {

ViewportRenderer::ViewportRenderer(render::GlContext& context, const render::GlApi& gl)
    : context_(context), gl_(gl) {
  try {
    renderer_ = std::make_unique<render::GlRenderer>(context_);
  } catch (const std::exception& e) {
    status_ = std::string("viewport unavailable: ") + e.what();
  }
}

ViewportRenderer::~ViewportRenderer() {
  if (tex_) gl_.DeleteTextures(1, &tex_);
  if (fbo_) gl_.DeleteFramebuffers(1, &fbo_);
}

bool ViewportRenderer::ensure_target(int w, int h) {
  if (fbo_ && w == w_ && h == h_) return true;
  if (!tex_) gl_.GenTextures(1, &tex_);
  if (!fbo_) gl_.GenFramebuffers(1, &fbo_);
  gl_.BindTexture(GL_TEXTURE_2D, tex_);
  gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex_, 0);
  bool ok = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  if (!ok) {
    status_ = "viewport unavailable: the window's GL cannot render into a texture";
    return false;
  }
  w_ = w;
  h_ = h;
  last_key_.clear();
  return true;
}

void ViewportRenderer::render(const ViewportView& view, panels::ViewportUi& ui) {
  ui.render_status = status_.empty() ? frame_error_ : status_;
  if (!renderer_ || !view.spec || view.body_states.empty()) return;
  int w = ui.want_width, h = ui.want_height;
  if (w < 16 || h < 16) return;
  // Skip the frame when nothing visible changed.
  char key[512];
  std::snprintf(key, sizeof key, "%llu|%d|%d|%s|%d%d%d|%s|%.3f|%.3f|%.3f|%.3f|%.3f|%.3f",
                static_cast<unsigned long long>(view.version), w, h, ui.style.c_str(), ui.skeleton,
                ui.contacts, ui.com, ui.camera.c_str(), ui.yaw_deg, ui.pitch_deg, ui.distance,
                ui.target[0], ui.target[1], ui.target[2]);
  if (key == last_key_ && ui.texture) return;
  if (!ensure_target(w, h)) {
    ui.render_status = status_;
    return;
  }
  auto t0 = std::chrono::steady_clock::now();
  try {
    render::SceneOptions so;
    so.skeleton = ui.skeleton;
    so.com = ui.com;
    if (ui.contacts) so.contacts = view.contacts;
    render::Scene scene = render::build_scene(*view.spec, view.body_states, so);
    render::CameraPose cam;
    if (ui.camera == "free") {
      render::OrbitCamera orbit = render::framing_orbit(scene, ui.yaw_deg, ui.pitch_deg);
      if (ui.distance > 0) orbit.distance = ui.distance;
      else ui.distance = orbit.distance;
      if (ui.target_set) orbit.target = render::Vec3f(ui.target[0], ui.target[1], ui.target[2]);
      else {
        ui.target[0] = orbit.target.x();
        ui.target[1] = orbit.target.y();
        ui.target[2] = orbit.target.z();
      }
      cam = orbit.pose();
    } else {
      cam = render::resolve_camera(ui.camera, 0, *view.spec, scene);
    }
    gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
    renderer_->render_to_bound_framebuffer(scene, cam, render::parse_style(ui.style), w, h);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    ui.texture = tex_;
    ui.tex_width = w;
    ui.tex_height = h;
    frame_error_.clear();
    ui.render_status.clear();
    last_key_ = key;
  } catch (const std::exception& e) {
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    frame_error_ = std::string("viewport: ") + e.what();
    ui.render_status = frame_error_;
    last_key_ = key;  // do not retry the same failing frame every frame
  }
  ui.render_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace grove::studio
