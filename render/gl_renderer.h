// GlRenderer: Scene + CameraPose -> pixels with OpenGL 3.3 core, in the `sim` or `studio` style.
// One code path for every target: it always draws into its own (multisampled) framebuffer
// object and then either blits into the framebuffer bound by the caller (the studio window)
// or reads the pixels back (off-screen frames, tests, scorers).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/reward/frame_source.h"
#include "render/camera.h"
#include "render/gl_context.h"
#include "render/scene.h"

namespace grove::render {

enum class Style { Sim, Studio };

const char* to_string(Style s);
// "sim" | "studio"; anything else -> std::invalid_argument listing both.
Style parse_style(const std::string& name);

// Checks a frame size: 2..8192 and even in both directions (video encoders need even sizes).
// Throws std::invalid_argument saying which rule failed.
void check_frame_size(int width, int height);
inline constexpr int kMaxFrameSize = 8192;

// How the studio style is drawn; changeable between frames (GlRenderer::set_quality). The
// studio viewport draws with interactive() while the view moves and in full when it stops.
struct RenderQuality {
  int msaa_samples = 4;          // studio style anti-aliasing (0 = off)
  int shadow_map_size = 2048;    // studio style key-light shadow map, upper bound (it follows the
                                 // frame size); 0 = no shadow pass (everything lit)
  bool soft_shadows = true;      // 3x3 filtered shadow taps; false: one filtered tap
  bool coarse_mannequin = false; // the mannequin simplified to a 2.5 cm grid (render/mannequin_lod.h)
  // No MSAA, a shadow map of at most 512, one shadow tap, the coarse mannequin: a fraction of
  // the full cost on a software rasteriser (`grove bench render --viewport`).
  static RenderQuality interactive() { return {0, 512, false, true}; }
};

struct RendererOptions {
  int msaa_samples = 4;          // RenderQuality::msaa_samples at start
  int shadow_map_size = 2048;    // RenderQuality::shadow_map_size at start
  std::string mannequin_path;    // "" = default_mannequin_path()
};

// Wall time of each part of a frame, filled when GlRenderer::set_timed(true): every part ends
// with glFinish so the time is the part's own (a few percent slower in total).
struct RenderTimings {
  double shadow_ms = 0;     // shadow-map depth pass
  double draw_ms = 0;       // backdrop, floor, bodies, overlays into the (multisampled) target
  double resolve_ms = 0;    // MSAA resolve
  double readback_ms = 0;   // glReadPixels into the image
  double total_ms = 0;
};

struct RenderStats {
  bool used_mannequin = false;   // the studio style drew the skinned mannequin
  RenderTimings timings;         // zeros unless timed
};

class GlRenderer {
 public:
  // The context must be current on this thread; it must outlive the renderer.
  explicit GlRenderer(GlContext& context, RendererOptions options = {});
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  // Draws into the framebuffer bound when called (e.g. the window's, 0), size width x height.
  RenderStats render_to_bound_framebuffer(const Scene& scene, const CameraPose& camera, Style style,
                                          int width, int height);
  // Draws off-screen and returns RGB pixels, top row first.
  reward::Image render_image(const Scene& scene, const CameraPose& camera, Style style, int width,
                             int height, RenderStats* stats = nullptr);

  // Many frames of one style and size: drawn as tiles of an atlas and read back together,
  // pixel-identical to rendering each alone. stats (if given) describes the first view.
  struct View {
    const Scene* scene = nullptr;
    CameraPose camera;
  };
  std::vector<reward::Image> render_images(const std::vector<View>& views, Style style, int width, int height,
                                           RenderStats* stats = nullptr);
  static constexpr int kAtlasSide = 2048;             // pixels per side of a batch atlas
  static constexpr int kAtlasSideMultisampled = 1024; // the same with MSAA (4 samples per pixel)

  // The studio style's quality from the next frame on (see RenderQuality).
  void set_quality(const RenderQuality& quality);
  RenderQuality quality() const;
  // Measure each part of the following frames into RenderStats::timings.
  void set_timed(bool timed);

  std::string gl_version() const;
  std::string gl_renderer_name() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace grove::render
