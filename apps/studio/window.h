// StudioWindow: the studio's one window (GLFW, an OpenGL 3.3 core context) with Dear ImGui over it: made
// and torn down in one place, its frame begun and ended, its pixels read back for screenshots.
#pragma once

#include <functional>
#include <string>

#include <glm/vec2.hpp>

#include "airbrush/image/image.h"

struct GLFWwindow;

namespace airbrush::studio {

class StudioWindow {
 public:
  /// Opens a `width` x `height` window, synchronized to the display with `vsync`. Throws Error when there
  /// is no display or no OpenGL 3.3.
  StudioWindow(int width, int height, bool vsync);
  ~StudioWindow();
  StudioWindow(const StudioWindow&) = delete;
  StudioWindow& operator=(const StudioWindow&) = delete;

  /// Called with each file dropped on the window and where the pointer was (window pixels from the top
  /// left), and when the user closes the window (which stays open: the studio decides).
  std::function<void(const std::string& path, glm::vec2 at)> on_drop;
  std::function<void()> on_close;

  /// Takes the events and starts a Dear ImGui frame.
  void begin_frame();
  /// Draws Dear ImGui's windows over the frame.
  void end_frame();
  /// Shows the frame.
  void present();
  /// The framebuffer's size in pixels.
  glm::ivec2 size() const;
  /// Ends the session: the main loop stops at the end of this frame.
  void close();
  bool closing() const;
  /// The frame drawn so far (the back buffer), top row first.
  Image read_pixels() const;

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace airbrush::studio
