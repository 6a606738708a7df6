// View: where the mesh is seen from, for the per-view line pass, in mesh coordinates.
#pragma once

#include <glm/vec3.hpp>

namespace airbrush {

struct View {
  /// Perspective: the eye point. Orthographic: unused.
  glm::vec3 eye{0.0f, 0.0f, 5.0f};
  /// Orthographic: the direction the viewer looks along (need not be unit). Perspective: unused.
  glm::vec3 view_dir{0.0f, 0.0f, -1.0f};
  bool orthographic = false;

  static View perspective(const glm::vec3& eye_point) { return View{eye_point, {0, 0, -1}, false}; }
  static View ortho(const glm::vec3& direction) { return View{{0, 0, 0}, direction, true}; }
};

}  // namespace airbrush
