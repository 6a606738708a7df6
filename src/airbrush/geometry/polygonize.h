// polygonize: a closed triangle mesh of the zero set of a scalar field, by marching tetrahedra.
#pragma once

#include <functional>

#include "airbrush/geometry/mesh.h"

namespace airbrush {

/// Samples `field` (negative inside) on a regular grid over `box` with cells of size `cell`, splits each cell
/// into six tetrahedra (Kuhn), and returns the zero set as an indexed mesh oriented outwards (towards
/// positive values). Shared grid edges give shared vertices, so the result is watertight where the field is
/// negative only strictly inside the box. `field` is called from several threads at once.
Mesh polygonize(const std::function<float(const glm::vec3&)>& field, const Bounds& box, float cell);

/// Evens out the triangles of a polygonised surface: each pass moves every vertex to the average of its
/// neighbours, then back onto the zero set of `field` by a Newton step along its gradient. Marching
/// tetrahedra leave slivers and noisy normals; a few passes give shading and silhouettes a clean mesh.
void relax_onto_surface(Mesh& mesh, const std::function<float(const glm::vec3&)>& field, float cell,
                        int passes);

}  // namespace airbrush
