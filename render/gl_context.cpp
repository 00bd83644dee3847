#include "render/gl_context.h"

#include <GL/osmesa.h>

#include <cstdlib>

namespace grove::render {

OsmesaContext::OsmesaContext() {
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext c = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!c)
    throw GlUnavailable(
        "OSMesa could not create an OpenGL 3.3 core context (install libosmesa6 with a Gallium "
        "driver such as llvmpipe, or choose another backend with GROVE_GL_BACKEND)");
  ctx_ = c;
  buffer_.assign(16 * 16 * 4, 0);
  make_current();
}

OsmesaContext::~OsmesaContext() {
  if (ctx_) OSMesaDestroyContext(static_cast<OSMesaContext>(ctx_));
}

void OsmesaContext::make_current() {
  // Re-binding is not free in OSMesa (it revalidates the framebuffer): skip when current.
  if (OSMesaGetCurrentContext() == static_cast<OSMesaContext>(ctx_)) return;
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(ctx_), buffer_.data(), GL_UNSIGNED_BYTE, 16, 16))
    throw GlUnavailable("OSMesaMakeCurrent failed");
}

GlProc OsmesaContext::get_proc(const char* name) const {
  return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name));
}

std::vector<std::string> offscreen_backends() { return {"osmesa"}; }

std::unique_ptr<GlContext> create_offscreen_context(const std::string& backend) {
  std::string name = backend;
  if (name.empty()) {
    const char* env = std::getenv("GROVE_GL_BACKEND");
    name = env && *env ? env : "osmesa";
  }
  if (name == "osmesa") return std::make_unique<OsmesaContext>();
  std::string valid;
  for (const auto& b : offscreen_backends()) valid += (valid.empty() ? "" : ", ") + b;
  throw GlUnavailable("no usable GL backend: unknown backend '" + name + "' (valid: " + valid + ")");
}

}  // namespace grove::render
