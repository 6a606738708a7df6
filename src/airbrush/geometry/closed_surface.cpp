#include "airbrush/geometry/closed_surface.h"

#include <vector>

#include <glm/geometric.hpp>

namespace airbrush {
namespace {

// +1 where face `f` walks its edge a -> b, -1 where b -> a, 0 where it has no such edge.
int direction(const glm::uvec3& f, std::uint32_t a, std::uint32_t b) {
  for (int k = 0; k < 3; ++k) {
    if (f[k] == a && f[(k + 1) % 3] == b) return 1;
    if (f[k] == b && f[(k + 1) % 3] == a) return -1;
  }
  return 0;
}

}  // namespace

bool is_closed_and_outward(const MeshTopology& t) {
  if (t.face_count() == 0 || t.boundary_edges > 0 || t.nonmanifold_edges > 0) return false;
  for (std::size_t e = 0; e < t.edge_count(); ++e) {
    const glm::uvec2 faces = t.edge_faces[e], ends = t.edge_vertices[e];
    if (faces.y == kBoundaryEdge || faces.y == kNonmanifoldEdge) return false;
    const int d0 = direction(t.triangles[faces.x], ends.x, ends.y),
              d1 = direction(t.triangles[faces.y], ends.x, ends.y);
    if (d0 == 0 || d0 + d1 != 0) return false;
  }
  // Six times each component's signed volume: the sum over its faces of the triple products of their
  // corners (relative to the mesh's first vertex, for precision).
  std::vector<double> volume(t.component_count > 0 ? t.component_count : 1, 0.0);
  const glm::dvec3 origin(t.positions[0]);
  for (std::size_t f = 0; f < t.face_count(); ++f) {
    const glm::uvec3 v = t.triangles[f];
    const glm::dvec3 a = glm::dvec3(t.positions[v.x]) - origin, b = glm::dvec3(t.positions[v.y]) - origin,
                     c = glm::dvec3(t.positions[v.z]) - origin;
    const std::size_t component = f < t.face_component.size() ? t.face_component[f] : 0;
    if (component >= volume.size()) return false;
    volume[component] += glm::dot(a, glm::cross(b, c));
  }
  for (double v : volume)
    if (!(v > 0.0)) return false;
  return true;
}

}  // namespace airbrush
