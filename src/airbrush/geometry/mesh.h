// Mesh: an indexed triangle mesh as loaded, before any welding or cleaning, made of named parts.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace airbrush {

/// A named part of a mesh (an OBJ group or object, a glTF primitive, a whole PLY file): a run of its
/// triangles, with the name and material its file gives it.
struct MeshPart {
  std::string name;      ///< "body", "Armature/Body", "eyes/L_eye"; for a file of one unnamed part its stem
  std::string material;  ///< the material the file names for it ("" for none)
  std::uint32_t first_face = 0;  ///< its triangles are [first_face, first_face + face_count)
  std::uint32_t face_count = 0;
  /// Its material's base color (glTF's baseColorFactor; linear RGBA) and base color texture (an index into
  /// Mesh::textures, -1 for none), for a look whose color is "texture".
  glm::vec4 base_color{1.0f};
  int base_color_texture = -1;

  std::uint32_t end_face() const { return first_face + face_count; }
  bool operator==(const MeshPart&) const = default;
};

/// An image a mesh file brings: its encoded bytes (a PNG or JPEG embedded in a GLB), or the path of the file
/// it names (resolved against the mesh's folder). Decoded by the renderer, which has the image readers.
struct MeshTexture {
  std::string bytes;
  std::string path;
  bool operator==(const MeshTexture&) const = default;
};

struct Mesh {
  /// #V positions.
  std::vector<glm::vec3> positions;
  /// #F triangles, counter-clockwise seen from outside, indexing positions; sorted by part.
  std::vector<glm::uvec3> triangles;
  /// The parts, whose face ranges tile `triangles` in order; a loaded mesh has at least one. Empty for a
  /// mesh made in code: it is then one part, named by `source` (see mesh_parts.h).
  std::vector<MeshPart> parts;
  /// Per vertex, where the file gives them (else empty): its color (linear RGBA; PLY and OBJ colors are
  /// read as sRGB, glTF's COLOR_0 as linear, as the formats define them) and texture coordinates (u right,
  /// v down from the image's top-left, glTF's convention).
  std::vector<glm::vec4> colors;
  std::vector<glm::vec2> uvs;
  /// The images the parts' base_color_texture index.
  std::vector<MeshTexture> textures;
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
