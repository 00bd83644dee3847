// GlApi: the OpenGL 3.3 core functions the renderer uses, loaded through a context's
// get-proc function (OSMesaGetProcAddress, glfwGetProcAddress, eglGetProcAddress).
// No GLEW/glad: the list below is the whole surface the renderer touches.
#pragma once

#include <GL/glcorearb.h>

#include <functional>

namespace grove::render {

using GlProc = void (*)();
using GlProcLoader = std::function<GlProc(const char*)>;

#define GROVE_GL_FUNCTIONS(X)                                                   \
  X(PFNGLGETSTRINGPROC, GetString)                                              \
  X(PFNGLGETERRORPROC, GetError)                                                \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                                          \
  X(PFNGLVIEWPORTPROC, Viewport)                                                \
  X(PFNGLSCISSORPROC, Scissor)                                                  \
  X(PFNGLCLEARPROC, Clear)                                                      \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                            \
  X(PFNGLENABLEPROC, Enable)                                                    \
  X(PFNGLDISABLEPROC, Disable)                                                  \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                              \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                              \
  X(PFNGLCULLFACEPROC, CullFace)                                                \
  X(PFNGLBLENDFUNCPROC, BlendFunc)                                              \
  X(PFNGLPOLYGONOFFSETPROC, PolygonOffset)                                      \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                            \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                          \
  X(PFNGLFINISHPROC, Finish)                                                    \
  X(PFNGLDRAWBUFFERPROC, DrawBuffer)                                            \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                                            \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                                  \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                                  \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                            \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                            \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                            \
  X(PFNGLBUFFERDATAPROC, BufferData)                                            \
  X(PFNGLBUFFERSUBDATAPROC, BufferSubData)                                      \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                      \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                          \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)                  \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                                            \
  X(PFNGLDRAWELEMENTSPROC, DrawElements)                                        \
  X(PFNGLCREATESHADERPROC, CreateShader)                                        \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                        \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                                      \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                          \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                                \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                        \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                      \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                        \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                          \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                        \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                              \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                      \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                            \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                            \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                              \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                              \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                                              \
  X(PFNGLUNIFORM3FVPROC, Uniform3fv)                                            \
  X(PFNGLUNIFORM4FVPROC, Uniform4fv)                                            \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                                \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                                  \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                                  \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                            \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)                        \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)                  \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                    \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                                \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                                \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                          \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)                          \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample)    \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                                  \
  X(PFNGLGENTEXTURESPROC, GenTextures)                                          \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                                          \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                                    \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                            \
  X(PFNGLTEXSUBIMAGE2DPROC, TexSubImage2D)                                      \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                                      \
  X(PFNGLTEXPARAMETERFVPROC, TexParameterfv)                                    \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)

// One table per context. Members are the GL names without the "gl" prefix: gl.Clear(...).
struct GlApi {
#define GROVE_GL_DECLARE(type, name) type name = nullptr;
  GROVE_GL_FUNCTIONS(GROVE_GL_DECLARE)
#undef GROVE_GL_DECLARE

  // Loads every function; throws GlUnavailable naming the first one the context lacks.
  void load(const GlProcLoader& get_proc);
};

}  // namespace grove::render
