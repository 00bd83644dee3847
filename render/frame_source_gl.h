// GlFrameSource: the engine's FrameSource (engine/reward/frame_source.h) over an owned
// headless GL context, so scorers (CLIP, chat) get frames without knowing about OpenGL.
// One instance per thread; render() makes its context current.
#pragma once

#include <memory>
#include <string>

#include "engine/reward/frame_source.h"
#include "render/gl_renderer.h"

namespace grove::render {

class GlFrameSource : public reward::FrameSource {
 public:
  // backend "" = default headless backend. Throws GlUnavailable.
  explicit GlFrameSource(const std::string& backend = "", RendererOptions options = {});
  ~GlFrameSource() override;
  // Throws std::invalid_argument for bad sizes, styles, cameras or states; AssetError when the
  // studio mannequin is missing.
  reward::Image render(const model::ModelSpec& spec, const std::vector<float>& body_states,
                       const reward::FrameRequest& request) override;
  // Consecutive jobs of one style and size go through GlRenderer::render_images (one atlas).
  std::vector<reward::Image> render_batch(const model::ModelSpec& spec,
                                          const std::vector<reward::FrameJob>& jobs) override;
  GlRenderer& renderer() { return *renderer_; }

 private:
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<GlRenderer> renderer_;
};

}  // namespace grove::render
