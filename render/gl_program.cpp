#include "render/gl_program.h"

#include <string>

#include "render/gl_context.h"

namespace grove::render {
namespace {

GLuint compile(GlApi& gl, GLenum type, const char* src) {
  GLuint s = gl.CreateShader(type);
  gl.ShaderSource(s, 1, &src, nullptr);
  gl.CompileShader(s);
  GLint ok = 0;
  gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    gl.GetShaderInfoLog(s, sizeof log, nullptr, log);
    gl.DeleteShader(s);
    throw GlUnavailable(std::string("shader compile failed: ") + log);
  }
  return s;
}

}  // namespace

GLuint link_program(GlApi& gl, const char* vertex_source, const char* fragment_source) {
  GLuint a = compile(gl, GL_VERTEX_SHADER, vertex_source);
  GLuint b = 0;
  try {
    b = compile(gl, GL_FRAGMENT_SHADER, fragment_source);
  } catch (...) {
    gl.DeleteShader(a);
    throw;
  }
  GLuint id = gl.CreateProgram();
  gl.AttachShader(id, a);
  gl.AttachShader(id, b);
  gl.LinkProgram(id);
  gl.DeleteShader(a);
  gl.DeleteShader(b);
  GLint ok = 0;
  gl.GetProgramiv(id, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    gl.GetProgramInfoLog(id, sizeof log, nullptr, log);
    gl.DeleteProgram(id);
    throw GlUnavailable(std::string("shader link failed: ") + log);
  }
  return id;
}

}  // namespace grove::render
