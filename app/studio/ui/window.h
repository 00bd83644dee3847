// Window: the GLFW window with an OpenGL 3.3 core context, Dear ImGui on top of it, and the
// render::GlContext implementation the shared renderer draws through.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "render/gl_context.h"

struct GLFWwindow;

namespace grove::studio {

// The GLFW window's context, for render::GlRenderer (window and off-screen frames share
// one renderer code path; this is the window side).
class GlfwContext : public render::GlContext {
 public:
  explicit GlfwContext(GLFWwindow* window) : window_(window) {}
  void make_current() override;
  render::GlProc get_proc(const char* name) const override;
  std::string backend() const override { return "glfw"; }

 private:
  GLFWwindow* window_;
};

struct WindowOptions {
  int width = 1280;
  int height = 720;
  bool vsync = false;   // off: frame times measure the UI, not the display
  bool visible = true;
  std::string title = "Grove Studio";
};

class Window {
 public:
  explicit Window(const WindowOptions& options);  // throws std::runtime_error with the reason
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  bool should_close() const;
  void cancel_close();
  void begin_frame();   // poll events, new ImGui frame
  // ImGui render into the back buffer (does not swap). `underlay` draws first (after the
  // clear), under the UI: the viewport image is blitted there (a copy, no shading).
  void end_frame(const std::function<void()>& underlay = {});
  void swap();
  // Framebuffer size in pixels.
  int width() const;
  int height() const;
  // RGB pixels of the back buffer, top row first (call between end_frame and swap).
  std::vector<unsigned char> read_back_buffer(int* w, int* h) const;

  GlfwContext& context() { return *context_; }
  const render::GlApi& gl() const { return gl_; }
  std::string gl_renderer() const;
  GLFWwindow* handle() const { return window_; }

 private:
  GLFWwindow* window_ = nullptr;
  std::unique_ptr<GlfwContext> context_;
  render::GlApi gl_;
};

}  // namespace grove::studio
