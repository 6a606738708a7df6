// Lines from the surface's curvature (geometry/curvature.h), as segments across faces like the smooth
// contour's, each end with a strength for fading and thresholds:
//  - suggestive contours (DeCarlo, Finkelstein, Rusinkiewicz, Santella 2003): on front faces, the zero set
//    of the radial curvature kr (the normal curvature along the view direction projected onto the tangent
//    plane) where its derivative along that direction is positive; the strength is that derivative over
//    n . v, in units of the bounding radius, as rtsc measures it;
//  - curvature ridges and valleys (Ohtake, Belyaev, Seidel 2004): where the larger principal curvature has
//    a maximum along its own direction (ridges) or the smaller one a minimum (valleys), and dominates the
//    other; the strength is |k| times the bounding radius. View-independent; only front faces are kept.
#pragma once

#include <vector>

#include "airbrush/geometry/curvature.h"
#include "airbrush/geometry/topology.h"
#include "airbrush/lines/smooth_contours.h"
#include "airbrush/lines/view.h"

namespace airbrush {

/// A segment and the strength at its two ends (from, to).
struct FadedSegment {
  ContourSegment segment;
  float strength_from = 0.0f, strength_to = 0.0f;
};

/// The suggestive contour segments of `view` whose strength is at least `threshold` at both ends.
/// `radius` is the mesh's bounding radius (the unit of the strength). Segments have no consistent
/// orientation: chain them undirected. In face order; parallel; deterministic.
void extract_suggestive_contours(const MeshTopology& topology, const MeshCurvature& curvature,
                                 const View& view, float threshold, float radius,
                                 std::vector<FadedSegment>& out);

/// The curvature ridges (`ridges`) or valleys on the faces that face `view`, of strength >= threshold at
/// both ends. As above.
void extract_curvature_lines(const MeshTopology& topology, const MeshCurvature& curvature, const View& view,
                             bool ridges, float threshold, float radius, std::vector<FadedSegment>& out);

}  // namespace airbrush
