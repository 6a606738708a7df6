#include "airbrush/geometry/mesh.h"

#include <glm/common.hpp>

namespace airbrush {

Bounds compute_bounds(const std::vector<glm::vec3>& positions) {
  Bounds b;
  if (positions.empty()) return b;
  b.min = b.max = positions.front();
  for (const glm::vec3& p : positions) {
    b.min = glm::min(b.min, p);
    b.max = glm::max(b.max, p);
  }
  return b;
}

}  // namespace airbrush
