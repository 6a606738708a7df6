#include "window.h"

#include <epoxy/gl.h>
// epoxy provides the GL declarations; GLFW must not include its own.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <iostream>
#include <vector>

#include "airbrush/core/error.h"
#include "airbrush/image/color.h"

namespace airbrush::studio {
namespace {

StudioWindow* window_of(GLFWwindow* w) {
  return static_cast<StudioWindow*>(glfwGetWindowUserPointer(w));
}

// GLFW's last complaint: before the window is open, said in the one line of the error that follows it;
// afterwards printed as it comes.
std::string last_glfw_error;
bool window_open = false;

}  // namespace

StudioWindow::StudioWindow(int width, int height, bool vsync) {
  glfwSetErrorCallback([](int, const char* what) {
    last_glfw_error = what ? what : "";
    if (window_open) std::cerr << "airbrush-studio: GLFW: " << last_glfw_error << "\n";
  });
  if (!glfwInit())
    throw Error("display",
                "cannot open a window (" + last_glfw_error + "; without a display, run it under xvfb-run)",
                Error::Kind::internal);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  window_ = glfwCreateWindow(width, height, "airbrush studio", nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw Error("display", "cannot create an OpenGL 3.3 window (" + last_glfw_error + ")",
                Error::Kind::internal);
  }
  window_open = true;
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(vsync ? 1 : 0);
  glfwSetWindowUserPointer(window_, this);
  glfwSetDropCallback(window_, [](GLFWwindow* w, int count, const char** paths) {
    StudioWindow* self = window_of(w);
    double x = 0, y = 0;
    glfwGetCursorPos(w, &x, &y);
    for (int i = 0; i < count; ++i)
      if (self->on_drop) self->on_drop(paths[i], glm::vec2(x, y));
  });
  glfwSetWindowCloseCallback(window_, [](GLFWwindow* w) {
    glfwSetWindowShouldClose(w, GLFW_FALSE);
    if (window_of(w)->on_close) window_of(w)->on_close();
  });

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // a fixed layout: scripts and screenshots see the same UI every time
  ImGui::StyleColorsLight();
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

StudioWindow::~StudioWindow() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window_);
  glfwTerminate();
}

void StudioWindow::begin_frame() {
  glfwPollEvents();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void StudioWindow::end_frame() {
  ImGui::Render();
  const glm::ivec2 s = size();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, s.x, s.y);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void StudioWindow::present() {
  glfwSwapBuffers(window_);
}

glm::ivec2 StudioWindow::size() const {
  glm::ivec2 s(1);
  glfwGetFramebufferSize(window_, &s.x, &s.y);
  return glm::max(s, glm::ivec2(1));
}

void StudioWindow::close() {
  glfwSetWindowShouldClose(window_, GLFW_TRUE);
}

bool StudioWindow::closing() const {
  return glfwWindowShouldClose(window_);
}

Image StudioWindow::read_pixels() const {
  const glm::ivec2 s = size();
  std::vector<std::uint8_t> px(std::size_t(s.x) * s.y * 4);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, s.x, s.y, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  Image img(s.x, s.y);
  for (int y = 0; y < s.y; ++y)
    for (int x = 0; x < s.x; ++x) {
      const std::uint8_t* p = &px[(std::size_t(s.y - 1 - y) * s.x + x) * 4];
      img.at(x, y) = {srgb_to_linear(p[0] / 255.0f), srgb_to_linear(p[1] / 255.0f),
                      srgb_to_linear(p[2] / 255.0f), 1.0f};
    }
  return img;
}

}  // namespace airbrush::studio
