#include "app/studio/ui/viewport_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "render/camera.h"
#include "render/gl_context.h"
#include "render/gl_renderer.h"
#include "render/scene.h"

namespace grove::studio {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// How long after the last change the view counts as still (then one full-quality image).
constexpr double kStillAfterSeconds = 0.4;
// The render time the internal resolution aims at while moving: 30 images per second with
// some room for the UI and the planner.
constexpr double kTargetMs = 25.0;

}  // namespace

struct ViewportRenderer::Request {
  uint64_t id = 0;
  std::shared_ptr<const model::ModelSpec> spec;
  std::vector<float> states;
  std::vector<uint8_t> contacts;
  std::vector<sim::ContactPoint> contact_points;
  panels::ViewportUi ui;  // style, overlays, camera, size (a copy)
  bool interactive = false;
};

struct ViewportRenderer::Result {
  uint64_t id = 0;
  reward::Image image;
  double ms = 0.0;
  panels::ViewportUi::Parts parts;
  bool interactive = false;
  std::string error;
  // The framing the worker chose for an unset orbit (the UI adopts it).
  float distance = 0.0f;
  float target[3] = {0, 0, 0};
};

ViewportRenderer::ViewportRenderer(const render::GlApi& window_gl) : gl_(window_gl) {
  worker_ = std::thread([this] { run(); });
}

ViewportRenderer::~ViewportRenderer() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  if (worker_.joinable()) worker_.join();
  if (read_fbo_) gl_.DeleteFramebuffers(1, &read_fbo_);
  if (tex_) gl_.DeleteTextures(1, &tex_);
}

void ViewportRenderer::blit(const panels::ViewportUi& ui, int fb_h) {
  if (!tex_ || ui.image_w <= 0 || ui.texture != tex_) return;
  if (!read_fbo_) gl_.GenFramebuffers(1, &read_fbo_);
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, read_fbo_);
  gl_.FramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex_, 0);
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  int x0 = static_cast<int>(ui.image_x), y_top = static_cast<int>(ui.image_y);
  const int w = static_cast<int>(ui.image_w), h = static_cast<int>(ui.image_h);
  // Texture row 0 is the image's top: map it to the rect's top (GL y grows upward). A
  // texture rendered below the display size (while moving) is scaled up here.
  const bool scaled = ui.tex_width != w || ui.tex_height != h;
  gl_.BlitFramebuffer(0, 0, ui.tex_width, ui.tex_height, x0, fb_h - y_top, x0 + w, fb_h - y_top - h,
                      GL_COLOR_BUFFER_BIT, scaled ? GL_LINEAR : GL_NEAREST);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
}

void ViewportRenderer::run() {
  std::unique_ptr<render::GlContext> ctx;
  std::unique_ptr<render::GlRenderer> renderer;
  try {
    ctx = render::create_offscreen_context();
    renderer = std::make_unique<render::GlRenderer>(*ctx);
    renderer->set_timed(true);  // the overlay shows each part
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(mu_);
    status_ = std::string("viewport unavailable: ") + e.what();
    return;
  }
  const render::RenderQuality full = renderer->quality();
  while (true) {
    std::unique_ptr<Request> rq;
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait(lock, [&] { return stop_ || pending_; });
      if (stop_) return;
      rq = std::move(pending_);
    }
    auto res = std::make_unique<Result>();
    res->id = rq->id;
    res->interactive = rq->interactive;
    const auto t0 = Clock::now();
    try {
      const auto& ui = rq->ui;
      render::SceneOptions so;
      so.skeleton = ui.skeleton;
      so.com = ui.com;
      if (ui.contacts) so.contacts = rq->contacts;
      so.contact_forces = ui.forces;
      so.support_polygon = ui.support;
      if (ui.forces || ui.support) so.contact_points = rq->contact_points;
      render::Scene scene = render::build_scene(*rq->spec, rq->states, so);
      render::CameraPose cam;
      const float aspect = float(ui.want_width) / float(ui.want_height);
      if (ui.camera == "free") {
        render::OrbitCamera orbit = render::framing_orbit(scene, ui.yaw_deg, ui.pitch_deg, 45.0f, aspect);
        if (ui.distance > 0) orbit.distance = ui.distance;
        if (ui.target_set) orbit.target = render::Vec3f(ui.target[0], ui.target[1], ui.target[2]);
        res->distance = orbit.distance;
        for (int i = 0; i < 3; ++i) res->target[i] = orbit.target[i];
        cam = orbit.pose();
      } else {
        cam = render::resolve_camera(ui.camera, 0, *rq->spec, scene, aspect);
      }
      res->parts.scene = ms_since(t0);
      renderer->set_quality(rq->interactive ? render::RenderQuality::interactive() : full);
      render::RenderStats stats;
      res->image = renderer->render_image(scene, cam, render::parse_style(ui.style), ui.want_width,
                                          ui.want_height, &stats);
      res->parts.shadow = stats.timings.shadow_ms;
      res->parts.draw = stats.timings.draw_ms;
      res->parts.resolve = stats.timings.resolve_ms;
      res->parts.read_back = stats.timings.readback_ms;
    } catch (const std::exception& e) {
      res->error = std::string("viewport: ") + e.what();
    }
    res->ms = ms_since(t0);
    std::lock_guard<std::mutex> lock(mu_);
    done_ = std::move(res);
  }
}

void ViewportRenderer::upload(const Result& res, panels::ViewportUi& ui) {
  const auto t0 = Clock::now();
  if (!tex_) gl_.GenTextures(1, &tex_);
  gl_.BindTexture(GL_TEXTURE_2D, tex_);
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (tex_w_ != res.image.width || tex_h_ != res.image.height) {
    gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, res.image.width, res.image.height, 0, GL_RGB, GL_UNSIGNED_BYTE,
                   res.image.rgb.data());
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    tex_w_ = res.image.width;
    tex_h_ = res.image.height;
  } else {
    // Same size: replace the pixels, keep the storage.
    gl_.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, res.image.width, res.image.height, GL_RGB, GL_UNSIGNED_BYTE,
                      res.image.rgb.data());
  }
  ui.texture = tex_;
  ui.tex_width = res.image.width;
  ui.tex_height = res.image.height;
  ui.flip_v = false;  // rows arrive top first
  ui.parts.upload = ms_since(t0);
}

ViewportStats ViewportRenderer::stats() const {
  ViewportStats s = sum_;
  s.seconds = std::chrono::duration<double>(Clock::now() - stats_start_).count();
  if (s.images > 0) {
    s.images_per_second = s.seconds > 0 ? s.images / s.seconds : 0.0;
    const double n = s.images;
    s.mean_ms /= n;
    s.mean_pixels /= n;
    auto& p = s.mean_parts;
    p.scene /= n, p.shadow /= n, p.draw /= n, p.resolve /= n, p.read_back /= n, p.upload /= n;
  }
  return s;
}

void ViewportRenderer::reset_stats() {
  sum_ = ViewportStats{};
  stats_start_ = Clock::now();
}

void ViewportRenderer::render(const ViewportView& view, panels::ViewportUi& ui) {
  // ---- collect the newest finished image ----
  std::unique_ptr<Result> res;
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (!status_.empty()) {
      ui.render_status = status_;
      return;
    }
    res = std::move(done_);
  }
  const auto now = Clock::now();
  if (res) {
    ui.render_ms = res->ms;
    ui.interactive = res->interactive;
    // Internal resolution while moving: aim at kTargetMs per image (software GL pays per
    // pixel), between 50% and 100% of the display size.
    if (res->error.empty() && res->ms > 0 && res->interactive)
      motion_scale_ = std::clamp(motion_scale_ * static_cast<float>(std::pow(kTargetMs / res->ms, 0.3)), 0.5f, 1.0f);
    ui.render_status = res->error;
    if (ui.distance <= 0) ui.distance = res->distance;
    if (!ui.target_set)
      for (int i = 0; i < 3; ++i) ui.target[i] = res->target[i];
    if (res->error.empty() && res->image.width > 0) {
      upload(*res, ui);
      ui.parts.scene = res->parts.scene;
      ui.parts.shadow = res->parts.shadow;
      ui.parts.draw = res->parts.draw;
      ui.parts.resolve = res->parts.resolve;
      ui.parts.read_back = res->parts.read_back;
      // Images per second, smoothed over about ten images.
      if (last_image_.time_since_epoch().count() > 0) {
        const double dt = std::chrono::duration<double>(now - last_image_).count();
        if (dt > 0) ui.images_per_second = ui.images_per_second > 0 ? 0.9 * ui.images_per_second + 0.1 / dt : 1.0 / dt;
      }
      last_image_ = now;
      ++sum_.images;
      if (res->interactive) ++sum_.interactive_images;
      sum_.mean_ms += res->ms;
      sum_.mean_pixels += double(res->image.width) * res->image.height;
      auto& p = sum_.mean_parts;
      p.scene += ui.parts.scene, p.shadow += ui.parts.shadow, p.draw += ui.parts.draw;
      p.resolve += ui.parts.resolve, p.read_back += ui.parts.read_back, p.upload += ui.parts.upload;
    }
  }
  // ---- ask for a new one when something visible changed ----
  if (!view.spec || view.body_states.empty() || ui.want_width < 16 || ui.want_height < 16) return;
  char scene_key[512];
  std::snprintf(scene_key, sizeof scene_key, "%llu|%s|%d%d%d%d%d|%s|%.3f|%.3f|%.3f|%.3f|%.3f|%.3f|%d",
                static_cast<unsigned long long>(view.version), ui.style.c_str(), ui.skeleton, ui.contacts, ui.com,
                ui.forces, ui.support, ui.camera.c_str(), ui.yaw_deg, ui.pitch_deg, ui.distance, ui.target[0],
                ui.target[1], ui.target[2], ui.target_set);
  // Moving: the state or the camera changed within kStillAfterSeconds. Still: full quality.
  if (scene_key != last_scene_key_) {
    last_scene_key_ = scene_key;
    last_motion_ = now;
  }
  // A running preview counts as moving between its states too (a slow planner publishes less
  // often than kStillAfterSeconds; a full-quality image per state would stall the viewport).
  const bool moving = view.live || std::chrono::duration<double>(now - last_motion_).count() < kStillAfterSeconds;
  const float scale = moving ? motion_scale_ : 1.0f;
  const int rw = std::max(16, static_cast<int>(ui.want_width * scale) & ~1);
  const int rh = std::max(16, static_cast<int>(ui.want_height * scale) & ~1);
  ui.render_width = rw;
  ui.render_height = rh;
  const std::string key = std::string(scene_key) + "|" + std::to_string(rw) + "x" + std::to_string(rh) +
                          (moving ? "|interactive" : "|full");
  if (key == last_key_) return;
  last_key_ = key;
  auto rq = std::make_unique<Request>();
  rq->id = ++next_id_;
  rq->spec = view.spec;
  rq->states = view.body_states;
  rq->contacts = view.contacts;
  rq->contact_points = view.contact_points;
  rq->ui = ui;
  rq->ui.want_width = rw;
  rq->ui.want_height = rh;
  rq->interactive = moving;
  {
    std::lock_guard<std::mutex> lock(mu_);
    pending_ = std::move(rq);  // an older, not yet started request is simply replaced
  }
  cv_.notify_one();
}

}  // namespace grove::studio
