#include "airbrush/geometry/face_adjacency.h"

#include "airbrush/core/parallel.h"

namespace airbrush {

FaceAdjacency face_adjacency(const MeshTopology& t) {
  FaceAdjacency adjacency;
  adjacency.across.assign(3 * t.face_count(), kBoundaryEdge);
  std::uint32_t* across = adjacency.across.data();
  // Each entry belongs to exactly one edge, so the edges fill them in parallel without sharing any.
  parallel_for_ranges(std::size_t{0}, t.edge_count(), std::size_t{1} << 14,
                      [&](std::size_t lo, std::size_t hi) {
                        for (std::size_t e = lo; e < hi; ++e) {
                          const glm::uvec2 edge = t.edge_vertices[e], faces = t.edge_faces[e];
                          auto entry = [&](std::uint32_t f) -> std::uint32_t* {
                            const int k = edge_of_triangle(t.triangles[f], edge);
                            return k < 3 ? across + 3 * std::size_t(f) + k : nullptr;
                          };
                          if (faces.y == kBoundaryEdge) continue;
                          if (faces.y == kNonmanifoldEdge) {
                            for (std::uint32_t i = t.incident_offsets[e]; i < t.incident_offsets[e + 1]; ++i)
                              if (std::uint32_t* slot = entry(t.incident_faces[i]))
                                *slot = FaceAdjacency::kNonmanifoldBit | static_cast<std::uint32_t>(e);
                            continue;
                          }
                          if (std::uint32_t* slot = entry(faces.x)) *slot = faces.y;
                          if (std::uint32_t* slot = entry(faces.y)) *slot = faces.x;
                        }
                      });
  return adjacency;
}

}  // namespace airbrush
