// Stroke: a line of the drawing as one screen-space polyline with its kind, its visibility and a warm weight
// at every point. What the renderer draws, the CLI prints and the exporters write.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "airbrush/core/enum_names.h"

namespace airbrush {

enum class StrokeKind : std::uint8_t {
  contour,           ///< smooth contour: the zero set of the interpolated n . (eye - p)
  silhouette,        ///< polygonal silhouette edges (one face front, one back)
  boundary,          ///< edges with one face
  nonmanifold,       ///< edges with three or more faces
  ridge,             ///< convex dihedral creases between front faces
  valley,            ///< concave dihedral creases between front faces
  suggestive,        ///< suggestive contours: zeros of the radial curvature, where it grows towards the eye
  curvature_ridge,   ///< maxima of the larger principal curvature along its direction (view-independent)
  curvature_valley,  ///< minima of the smaller principal curvature along its direction
  intersection,   ///< where two parts of a figure cross (or a part crosses itself): their curve of crossing
  part_boundary,  ///< where two parts meet on screen without crossing (an eye in its socket)
};
/// One more than the last kind: a kind added after part_boundary must move this (the names' table and
/// kStrokeDrawOrder are sized by it, and static_asserts in look_strokes.h check the draw order lists each
/// kind once).
inline constexpr std::size_t kStrokeKindCount = static_cast<std::size_t>(StrokeKind::part_boundary) + 1;

/// The JSON and CLI names of the kinds.
inline constexpr EnumNames<StrokeKind, kStrokeKindCount> kStrokeKindNames{
    "stroke kind",
    {"contour", "silhouette", "boundary", "nonmanifold", "ridge", "valley", "suggestive", "curvature_ridge",
     "curvature_valley", "intersection", "part_boundary"}};
/// The JSON and CLI name of a kind: "contour", "silhouette", ..., "curvature_valley".
inline std::string_view stroke_kind_name(StrokeKind kind) {
  return kStrokeKindNames.name(kind);
}
/// The kind named `name`, if any.
inline std::optional<StrokeKind> parse_stroke_kind(std::string_view name) {
  return kStrokeKindNames.find(name);
}

/// Where a stroke point lies on the mesh: the mix of up to four of its vertices (MeshTopology's numbering;
/// the weights sum to 1, unused ones weigh 0), so that the point follows the mesh when its vertices move.
struct SurfacePoint {
  std::array<std::uint32_t, 4> vertex{};
  std::array<float, 4> weight{};

  /// The point on a mesh of the same topology whose vertices are at `positions`.
  glm::vec3 on(const std::vector<glm::vec3>& positions) const {
    glm::vec3 p(0.0f);
    for (std::size_t i = 0; i < 4; ++i)
      if (weight[i] != 0.0f) p += weight[i] * positions[vertex[i]];
    return p;
  }
};

struct Stroke {
  StrokeKind kind = StrokeKind::contour;
  bool closed = false;  ///< the last point joins the first
  bool visible = true;  ///< false for a hidden part (only kept on request)
  /// Whether the first / last point is where visibility changes (the stroke goes behind something there),
  /// rather than where the line itself ends: such ends are not tapered.
  bool cut_start = false, cut_end = false;
  /// Contours and silhouettes: the side the surface lies on, seen along the stroke on screen (y down): +1
  /// left, -1 right, 0 unknown (no depth to tell, or another kind). For one-sided profiles.
  int inside = 0;
  /// (x, y, depth, warm): pixels with y down (pixel centres at +0.5), eye-space depth in mesh units, and the
  /// warm weight 0 (cool) .. 1 (warm).
  std::vector<glm::vec4> points;
  /// Per point, 0..1: how strongly the stroke shows there (suggestive contours and curvature lines fade by
  /// their strength); empty for full strength everywhere.
  std::vector<float> fade;
  /// The part of the mesh it lies on (an index into MeshTopology::parts; a stroke never crosses parts).
  std::uint32_t part = 0;
  /// With StrokeSettings::surface_points, per point: where it lies on the mesh (every kind found on mesh
  /// edges; empty for intersections and part boundaries, and otherwise).
  std::vector<SurfacePoint> surface;
  /// In a tracked sequence (StrokeTracker): the stroke's identity, kept from frame to frame while the same
  /// stroke persists (0: not tracked), and per point the brush parameter u, in pixels along the stroke
  /// (increasing along its points; empty when not tracked).
  std::uint32_t id = 0;
  std::vector<float> u;

  /// The length on screen, in pixels (closing segment included when closed).
  float screen_length() const;
};

}  // namespace airbrush
