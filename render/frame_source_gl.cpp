#include "render/frame_source_gl.h"

#include <map>
#include <stdexcept>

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
  const CameraPose cam = resolve_camera(request.camera, request.view, spec, scene,
                                        float(request.width) / float(request.height));
  return renderer_->render_image(scene, cam, style, request.width, request.height);
}

std::vector<reward::Image> GlFrameSource::render_batch(const model::ModelSpec& spec,
                                                       const std::vector<reward::FrameJob>& jobs) {
  // Validate everything first so a bad job fails the batch before any drawing.
  std::vector<Style> styles;
  styles.reserve(jobs.size());
  for (const reward::FrameJob& j : jobs) {
    if (!j.body_states) throw std::invalid_argument("frame batch: a job without body states");
    styles.push_back(parse_style(j.request.style));
    check_frame_size(j.request.width, j.request.height);
  }
  // One scene per distinct pose (the views of one pose share it).
  std::map<const std::vector<float>*, Scene> scenes;
  for (const reward::FrameJob& j : jobs)
    if (!scenes.count(j.body_states)) scenes.emplace(j.body_states, build_scene(spec, *j.body_states));
  std::vector<reward::Image> out;
  out.reserve(jobs.size());
  for (size_t a = 0; a < jobs.size();) {
    size_t b = a;
    std::vector<GlRenderer::View> views;
    const reward::FrameRequest& first = jobs[a].request;
    while (b < jobs.size() && styles[b] == styles[a] && jobs[b].request.width == first.width &&
           jobs[b].request.height == first.height) {
      const Scene& scene = scenes.at(jobs[b].body_states);
      views.push_back({&scene, resolve_camera(jobs[b].request.camera, jobs[b].request.view, spec, scene,
                                                   float(first.width) / float(first.height))});
      ++b;
    }
    for (reward::Image& img : renderer_->render_images(views, styles[a], first.width, first.height))
      out.push_back(std::move(img));
    a = b;
  }
  return out;
}

}  // namespace grove::render
