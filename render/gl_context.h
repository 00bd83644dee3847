// GlContext: where an OpenGL 3.3 core context comes from, kept behind one interface so the
// renderer has a single code path for the studio window (GLFW, added by the app) and for
// headless frames (OSMesa here; EGL surfaceless can be added as another backend, since
// Mesa dropped OSMesa in 25.1).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/gl_api.h"

namespace grove::render {

// No usable GL backend (library missing, context creation failed, GL < 3.3, unknown backend).
struct GlUnavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  // Makes the context current on the calling thread (it must stay on one thread at a time).
  virtual void make_current() = 0;
  // Address of a GL function for this context, or nullptr.
  virtual GlProc get_proc(const char* name) const = 0;
  virtual std::string backend() const = 0;
};

// Headless OSMesa context (software llvmpipe), 3.3+ core profile. Needs no X server.
// The renderer draws into its own framebuffer objects; OSMesa's buffer is a tiny dummy.
class OsmesaContext : public GlContext {
 public:
  OsmesaContext();  // throws GlUnavailable
  ~OsmesaContext() override;
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;
  void make_current() override;
  GlProc get_proc(const char* name) const override;
  std::string backend() const override { return "osmesa"; }

 private:
  void* ctx_ = nullptr;
  std::vector<unsigned char> buffer_;
};

// The headless backends this build knows, default first.
std::vector<std::string> offscreen_backends();
// Creates (and makes current) a headless context. backend "" means $GROVE_GL_BACKEND if set,
// else "osmesa". Unknown backend or failure -> GlUnavailable with a message saying what to do.
std::unique_ptr<GlContext> create_offscreen_context(const std::string& backend = "");

}  // namespace grove::render
