// Stroke: a line of the drawing as one screen-space polyline with its kind, its visibility and a warm weight
// at every point. What the renderer draws, the CLI prints and the exporters write.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include <glm/vec4.hpp>

namespace airbrush {

enum class StrokeKind : std::uint8_t {
  contour,      ///< smooth contour: the zero set of the interpolated n . (eye - p)
  silhouette,   ///< polygonal silhouette edges (one face front, one back)
  boundary,     ///< edges with one face
  nonmanifold,  ///< edges with three or more faces
  ridge,        ///< convex dihedral creases between front faces
  valley,       ///< concave dihedral creases between front faces
};
inline constexpr std::size_t kStrokeKindCount = 6;

/// The JSON and CLI name of a kind: "contour", "silhouette", "boundary", "nonmanifold", "ridge", "valley".
std::string_view stroke_kind_name(StrokeKind kind);
/// The kind named `name`, if any.
std::optional<StrokeKind> parse_stroke_kind(std::string_view name);

struct Stroke {
  StrokeKind kind = StrokeKind::contour;
  bool closed = false;  ///< the last point joins the first
  bool visible = true;  ///< false for a hidden part (only kept on request)
  /// (x, y, depth, warm): pixels with y down (pixel centres at +0.5), eye-space depth in mesh units, and the
  /// warm weight 0 (cool) .. 1 (warm).
  std::vector<glm::vec4> points;

  /// The length on screen, in pixels (closing segment included when closed).
  float screen_length() const;
};

}  // namespace airbrush
