#include "render/frame_source_gl.h"

namespace grove::render {

GlFrameSource::GlFrameSource(const std::string& backend, RendererOptions options)
    : context_(create_offscreen_context(backend)),
      renderer_(std::make_unique<GlRenderer>(*context_, std::move(options))) {}

GlFrameSource::~GlFrameSource() {
  renderer_.reset();
  context_.reset();
}

reward::Image GlFrameSource::render(const model::ModelSpec& spec, const std::vector<float>& body_states,
                                    const reward::FrameRequest& request) {
  const Style style = parse_style(request.style);
  check_frame_size(request.width, request.height);
  const Scene scene = build_scene(spec, body_states);
  const CameraPose cam = resolve_camera(request.camera, request.view, spec, scene);
  return renderer_->render_image(scene, cam, style, request.width, request.height);
}

}  // namespace grove::render
