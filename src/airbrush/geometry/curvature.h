// Curvature: per-vertex principal curvatures and directions, and the derivative of the curvature tensor, by
// Rusinkiewicz's per-face fitting ("Estimating curvatures and their derivatives on triangle meshes", 2004):
// each face's second fundamental form is fitted to the change of the vertex normals along its edges, its
// third-order derivative tensor to the change of the vertices' curvature tensors, and both are averaged into
// each vertex's tangent frame, weighted by the vertex's Voronoi area in the face.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "airbrush/geometry/topology.h"

namespace airbrush {

struct MeshCurvature {
  /// #V principal curvatures, k1 >= k2 (1 / mesh units; positive where the surface bends away from its
  /// normal, as on a sphere with outward normals).
  std::vector<float> k1, k2;
  /// #V unit principal directions, tangent to the vertex normal: dir1 of k1, dir2 = normal x dir1 of k2.
  std::vector<glm::vec3> dir1, dir2;
  /// #V derivative of the curvature tensor in the (dir1, dir2) frame: C(1,1,1), C(1,1,2), C(1,2,2), C(2,2,2).
  std::vector<glm::vec4> dcurv;

  std::size_t vertex_count() const { return k1.size(); }
  /// Bytes held by the arrays.
  std::size_t memory_bytes() const;
};

/// Estimates the curvature of `topology` (its positions, triangles and angle-weighted vertex normals).
/// Vertices of no face get zeros. Parallel; deterministic.
MeshCurvature estimate_curvature(const MeshTopology& topology);

}  // namespace airbrush
