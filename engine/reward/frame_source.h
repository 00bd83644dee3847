// FrameSource: how the engine asks for a picture without knowing about OpenGL.
// render/ implements it; scorers (CLIP, chat) call it; tests may pass a fake.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/model/body_state.h"
#include "engine/model/model_spec.h"

namespace grove::reward {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;  // row-major, top row first, 3 bytes per pixel
};

struct FrameRequest {
  std::string style = "studio";  // "sim" | "studio"
  std::string camera = "ring:5"; // "track", "free", a model camera name, or "ring:N" (then view picks one)
  int view = 0;                  // index into a ring
  int width = 224;
  int height = 224;
};

// One frame of a batch: a pose (not owned; must outlive the call) and how to draw it.
struct FrameJob {
  const std::vector<float>* body_states = nullptr;
  FrameRequest request;
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // body_states: [bodies x kBodyStateWidth] in model order (engine/model/body_state.h).
  virtual Image render(const model::ModelSpec& spec, const std::vector<float>& body_states,
                       const FrameRequest& request) = 0;
  // Many frames at once, in order; scorers ask this way so a renderer can amortise its
  // per-frame costs (the GL source draws them as tiles of one atlas). Same pixels as render().
  virtual std::vector<Image> render_batch(const model::ModelSpec& spec, const std::vector<FrameJob>& jobs) {
    std::vector<Image> out;
    out.reserve(jobs.size());
    for (const FrameJob& j : jobs) out.push_back(render(spec, *j.body_states, j.request));
    return out;
  }
};

}  // namespace grove::reward
