#include "render/gl_api.h"

#include <string>

#include "render/gl_context.h"

namespace grove::render {

void GlApi::load(const GlProcLoader& get_proc) {
#define GROVE_GL_LOAD(type, fn)                                                    \
  fn = reinterpret_cast<type>(get_proc("gl" #fn));                                 \
  if (!fn) throw GlUnavailable("OpenGL function gl" #fn " is not provided by the context");
  GROVE_GL_FUNCTIONS(GROVE_GL_LOAD)
#undef GROVE_GL_LOAD
}

}  // namespace grove::render
