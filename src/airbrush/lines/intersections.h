// intersections: the curves where a figure's parts cross each other (and, on request, where a part crosses
// itself), found in object space: a bounding-volume hierarchy over the triangles (TriangleBvh) gives the
// pairs whose boxes overlap, each crossing pair of triangles a segment (Möller's interval overlap), and the
// segments are chained through the edges they end on into curves. The curves do not depend on the view, so
// a MeshData finds them once; each view projects them and tests their visibility like any stroke.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "airbrush/geometry/topology.h"

namespace airbrush {

/// A curve on the mesh, in mesh coordinates, with the normal of the surface it lies on at each point.
struct SpaceCurve {
  std::vector<glm::vec3> points, normals;
  bool closed = false;
  std::uint32_t part = 0, other_part = 0;  ///< the two parts that cross there (the same for a part itself)
};

/// What finding the curves took.
struct IntersectionStats {
  double bvh_ms = 0.0, pairs_ms = 0.0, chain_ms = 0.0;
  std::size_t bvh_bytes = 0, triangles = 0, pairs_tested = 0, segments = 0;
};

/// The curves where the parts of `topology` cross one another, and with `self` where a part crosses itself
/// (triangles that share a vertex are never taken to cross). In a fixed order whatever the thread count.
std::vector<SpaceCurve> intersection_curves(const MeshTopology& topology, bool self,
                                            IntersectionStats* stats = nullptr);

}  // namespace airbrush
