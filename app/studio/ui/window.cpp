#include "app/studio/ui/window.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace grove::studio {
namespace {
// GLFW reports errors through a C callback without a user pointer: the one place a
// file-scope variable is unavoidable; it is only read right after a failed GLFW call.
std::string g_glfw_error;
void on_glfw_error(int code, const char* what) { g_glfw_error = std::to_string(code) + ": " + what; }
}  // namespace

void GlfwContext::make_current() { glfwMakeContextCurrent(window_); }
render::GlProc GlfwContext::get_proc(const char* name) const {
  return reinterpret_cast<render::GlProc>(glfwGetProcAddress(name));
}

Window::Window(const WindowOptions& o) {
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit())
    throw std::runtime_error("GLFW could not start (no display? set DISPLAY or use xvfb-run): " +
                             g_glfw_error);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, o.visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_SAMPLES, 0);
  window_ = glfwCreateWindow(o.width, o.height, o.title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw std::runtime_error("could not create an OpenGL 3.3 core window: " + g_glfw_error);
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(o.vsync ? 1 : 0);
  context_ = std::make_unique<GlfwContext>(window_);
  gl_.load([this](const char* n) { return context_->get_proc(n); });

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is code: every session (and screenshot) starts the same
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 3.0f;
  ImGui::GetStyle().FrameRounding = 2.0f;
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

Window::~Window() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

bool Window::should_close() const { return glfwWindowShouldClose(window_); }
void Window::cancel_close() { glfwSetWindowShouldClose(window_, GLFW_FALSE); }

void Window::begin_frame() {
  glfwPollEvents();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void Window::end_frame(const std::function<void()>& underlay) {
  ImGui::Render();
  int w = width(), h = height();
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl_.Viewport(0, 0, w, h);
  gl_.ClearColor(0.11f, 0.12f, 0.14f, 1.0f);
  gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (underlay) underlay();
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void Window::swap() { glfwSwapBuffers(window_); }

int Window::width() const {
  int w, h;
  glfwGetFramebufferSize(window_, &w, &h);
  return w;
}
int Window::height() const {
  int w, h;
  glfwGetFramebufferSize(window_, &w, &h);
  return h;
}

std::vector<unsigned char> Window::read_back_buffer(int* w, int* h) const {
  *w = width();
  *h = height();
  std::vector<unsigned char> rgba(static_cast<size_t>(*w) * *h * 4);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl_.ReadBuffer(GL_BACK);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.ReadPixels(0, 0, *w, *h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  std::vector<unsigned char> rgb(static_cast<size_t>(*w) * *h * 3);
  for (int y = 0; y < *h; ++y) {
    const unsigned char* src = &rgba[static_cast<size_t>(*h - 1 - y) * *w * 4];
    unsigned char* dst = &rgb[static_cast<size_t>(y) * *w * 3];
    for (int x = 0; x < *w; ++x) {
      dst[3 * x] = src[4 * x];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
  return rgb;
}

std::string Window::gl_renderer() const {
  const GLubyte* r = gl_.GetString(GL_RENDERER);
  const GLubyte* v = gl_.GetString(GL_VERSION);
  return std::string(r ? reinterpret_cast<const char*>(r) : "?") + " | " +
         (v ? reinterpret_cast<const char*>(v) : "?");
}

}  // namespace grove::studio
