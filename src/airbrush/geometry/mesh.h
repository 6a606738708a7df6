// Mesh: an indexed triangle mesh as loaded, before any welding or cleaning.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace airbrush {

struct Mesh {
  /// #V positions.
  std::vector<glm::vec3> positions;
  /// #F triangles, counter-clockwise seen from outside, indexing positions.
  std::vector<glm::uvec3> triangles;
  /// Faces the loader could not use (points, lines), counted, not kept.
  std::size_t skipped_primitives = 0;
  /// Where it came from (a path or builtin:NAME), for messages.
  std::string source;
};

/// Axis-aligned bounds of a set of points.
struct Bounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
  glm::vec3 center() const { return 0.5f * (min + max); }
};

/// Bounds of the positions (all zero for no positions).
Bounds compute_bounds(const std::vector<glm::vec3>& positions);

}  // namespace airbrush
