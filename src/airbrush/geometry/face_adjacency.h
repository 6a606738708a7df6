// FaceAdjacency: each face's neighbour across each of its edges, for passes that step over the surface from
// face to face (chaining contour segments) without looking edges up.
#pragma once

#include <bit>
#include <cstdint>
#include <vector>

#include "airbrush/geometry/topology.h"

namespace airbrush {

struct FaceAdjacency {
  /// Set in an entry of `across` for an edge of three or more faces; the rest of the entry is the edge's
  /// index, whose faces are the topology's incident_faces.
  static constexpr std::uint32_t kNonmanifoldBit = 0x80000000u;
  /// Three a face: across[3f + k] is the face on the other side of the edge from triangles[f][k] to
  /// triangles[f][(k + 1) % 3]; kBoundaryEdge where there is none; kNonmanifoldBit | e for edge e of three
  /// or more faces (kBoundaryEdge has that bit too: test for it first).
  std::vector<std::uint32_t> across;

  std::size_t memory_bytes() const { return across.capacity() * sizeof(std::uint32_t); }
};

/// The adjacency of `topology`'s faces, from its edges' faces. Parallel; linear in the edges.
FaceAdjacency face_adjacency(const MeshTopology& topology);

/// Which edge of `triangle` (k: from vertex k to vertex (k + 1) % 3) joins the vertices of `edge`, in either
/// order; 3 if none does.
inline int edge_of_triangle(const glm::uvec3& triangle, const glm::uvec2& edge) {
  // Without branches: which edge it is, is as good as random from one call to the next.
  const auto joins = [&edge](std::uint32_t a, std::uint32_t b) {
    return unsigned((a == edge.x) & (b == edge.y)) | unsigned((a == edge.y) & (b == edge.x));
  };
  const unsigned found =
      joins(triangle.x, triangle.y) | joins(triangle.y, triangle.z) << 1 | joins(triangle.z, triangle.x) << 2;
  return std::countr_zero(found | 8u);  // the first that does, 3 for none
}

}  // namespace airbrush
