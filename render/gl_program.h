// GLSL programs: compile a vertex and a fragment shader and link them, with the driver's
// log in the error (GlUnavailable) when either step fails.
#pragma once

#include "render/gl_api.h"

namespace grove::render {

GLuint link_program(GlApi& gl, const char* vertex_source, const char* fragment_source);

}  // namespace grove::render
