// FaceAdjacency: each face's neighbour across each of its edges, for passes that step over the surface from
// face to face (chaining contour segments) without looking edges up.
#pragma once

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
  for (int k = 0; k < 3; ++k) {
    const std::uint32_t a = triangle[k], b = triangle[(k + 1) % 3];
    if ((a == edge.x && b == edge.y) || (a == edge.y && b == edge.x)) return k;
  }
  return 3;
}

}  // namespace airbrush
