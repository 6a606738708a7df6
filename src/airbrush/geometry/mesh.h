// Mesh: an indexed triangle mesh as loaded, before any welding or cleaning, made of named parts.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace airbrush {

/// A named part of a mesh (an OBJ group or object, a glTF primitive, a whole PLY file): a run of its
/// triangles, with the name and material its file gives it.
struct MeshPart {
  std::string name;      ///< "body", "Armature/Body", "eyes/L_eye"; for a file of one unnamed part its stem
  std::string material;  ///< the material the file names for it ("" for none)
  std::uint32_t first_face = 0;  ///< its triangles are [first_face, first_face + face_count)
  std::uint32_t face_count = 0;

  std::uint32_t end_face() const { return first_face + face_count; }
  bool operator==(const MeshPart&) const = default;
};

struct Mesh {
  /// #V positions.
  std::vector<glm::vec3> positions;
  /// #F triangles, counter-clockwise seen from outside, indexing positions; sorted by part.
  std::vector<glm::uvec3> triangles;
  /// The parts, whose face ranges tile `triangles` in order; a loaded mesh has at least one. Empty for a
  /// mesh made in code: it is then one part, named by `source` (see mesh_parts.h).
  std::vector<MeshPart> parts;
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
