// extract_lines: silhouettes, boundaries, non-manifold edges and creases for one view, by brute force.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "airbrush/geometry/topology.h"
#include "airbrush/lines/edge_selection.h"
#include "airbrush/lines/feature_lines.h"
#include "airbrush/lines/view.h"

namespace airbrush {

struct LineParams {
  /// Direction towards the light, in mesh coordinates; silhouettes with dot(n1 + n2, light) > 0 are warm.
  glm::vec3 light{0.0f, 0.0f, 1.0f};
  /// Creases are manifold edges between two front faces whose normals meet at >= this angle (degrees).
  float crease_degrees = 60.0f;
  /// Run on one thread; the result is identical either way.
  bool serial = false;
};

/// The cosine that creases' dihedral cosines are compared with (<=): cos(crease_degrees).
float crease_cosine(float crease_degrees);

/// Scratch buffers reused across calls, so repeated extraction allocates nothing once warm.
struct LineScratch {
  std::vector<std::uint8_t> front;  ///< 1 where a face is front-facing
  std::vector<std::size_t> capacity;
  EdgeSelection selection;
};

/// Classifies every edge of `topology` for `view`:
///  - a face is front-facing when dot(n, eye - p) > 0 (perspective) or dot(n, -view_dir) > 0 (orthographic);
///  - silhouette: a manifold edge with exactly one front face; warm if dot(n1 + n2, light) > 0, else cool;
///  - boundary (one face) and non-manifold (three or more): view-independent;
///  - crease: a manifold edge with both faces front and an angle >= crease_degrees; a ridge when convex,
///    otherwise a valley.
/// Meshes of up to 2^29 edges. Writes into `out` (reusing its capacity). Runs in parallel unless
/// params.serial; the result does not depend on the thread count.
void extract_lines(const MeshTopology& topology, const View& view, const LineParams& params,
                   FeatureLines& out, LineScratch& scratch);

/// Convenience form that allocates.
FeatureLines extract_lines(const MeshTopology& topology, const View& view, const LineParams& params);

}  // namespace airbrush
