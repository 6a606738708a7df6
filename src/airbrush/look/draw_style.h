// DrawStyle: what a look draws with, apart from its map: the line styles, how lines become strokes, the
// crease threshold, the image blur and the background. The renderer and the vector exporters take this
// part of a look alone.
#pragma once

#include <array>
#include <optional>
#include <string>

#include <glm/vec3.hpp>

#include "airbrush/lines/feature_lines.h"

namespace airbrush {

struct LineStyle {
  bool enabled = true;
  glm::vec3 color{0.1f};  ///< linear RGB
  float width = 2.0f;     ///< pixels
  float opacity = 0.8f;   ///< 0..1 at the centre of the line
  float softness = 0.6f;  ///< 0: a hard edge (antialiased) .. 1: fades from the centre out

  bool operator==(const LineStyle&) const = default;
};

/// How lines become strokes (look version 2; a version 1 look reads as polygonal silhouettes, no hysteresis,
/// no taper and no minimum length, as it drew before strokes).
struct StrokeLook {
  /// Contours as the smooth zero set of the interpolated normals (drawn with the silhouette styles), or as
  /// the polygonal silhouette edges.
  bool smooth_contours = true;
  /// Creases go on along edges of at least this angle once an edge reached crease_degrees (<= it).
  float crease_low_degrees = 35.0f;
  float min_length_pixels = 4.0f;   ///< visible strokes shorter than this are not drawn
  float min_loop_pixels = 8.0f;     ///< closed contour loops spanning less than this are not drawn
  float taper_pixels = 10.0f;       ///< width and opacity ramp up over this length from each open end
  float warm_blend = 0.15f;         ///< warm to cool over dot(normal, light) in [-warm_blend, warm_blend]
  float width_by_depth = 0.0f;      ///< 0..2: strokes nearer than the mesh's centre wider (see StrokeStyle)
  float width_by_curvature = 0.0f;  ///< 0..4: strokes thinner where they turn tightly (see StrokeStyle)
  /// Contour strokes darkest on the contour and fading into the surface (the paper's Fig. 1b), rather than
  /// centred on it.
  bool one_sided_contours = false;
  /// Suggestive contours (warm to cool like contours) and curvature ridges and valleys, with their
  /// thresholds (see StrokeSettings); off in version 1 looks.
  LineStyle suggestive{false, glm::vec3(0.1f), 2.0f, 0.5f, 0.8f};
  LineStyle curvature_ridge{false, glm::vec3(0.1f), 2.0f, 0.5f, 0.8f};
  LineStyle curvature_valley{false, glm::vec3(0.1f), 2.0f, 0.5f, 0.8f};
  float suggestive_threshold = 20.0f;
  /// Hidden parts of strokes drawn at this fraction of their opacity (0: not drawn, the default).
  float hidden_opacity = 0.0f;
  /// Hidden parts dashed with this period in pixels (0: solid, faint).
  float hidden_dash_pixels = 0.0f;
  /// Visible strokes drawn through a texture (stroke_texture.h), its x along the stroke by the stroke's
  /// parameter u, repeating every texture_period_pixels: "" (none, the default), a built-in pattern
  /// ("dashes", "dots", "dry_brush", "grain") or an image file's path.
  std::string texture;
  float texture_period_pixels = 16.0f;
  /// In a sequence, a visible stroke that vanishes is kept on this many frames, fading, where it stays
  /// visible (TrackingSettings::persist_frames): a stroke that crosses a threshold for a frame does not
  /// blink. 0 (the default): each frame draws what it finds, as a picture alone would.
  int persist_frames = 0;
  float curvature_threshold = 12.0f;
  float curvature_low_threshold = 8.0f;
  /// Where parts cross (their curve of crossing, in object space) and where they meet on screen (the edge
  /// between their pixels); off by default, and in looks before version 3.
  LineStyle intersection{false, glm::vec3(0.1f), 2.0f, 0.8f, 0.6f};
  LineStyle part_boundary{false, glm::vec3(0.1f), 1.6f, 0.7f, 0.7f};
  bool self_intersections = false;  ///< intersection lines also where a part crosses itself

  bool operator==(const StrokeLook&) const = default;
};

/// A second lookup axis after X-Toon (Barla, Thollot, Markosian 2006): by the eye depth of each pixel across
/// the figure (aerial perspective) or by its distance in depth from a focus, the shading fades toward the
/// background (the map's mean color over a transparent one) and softens (read from a blurrier level of the
/// map). Depths are fractions of the figure's depth: 0 its nearest point (the front of its bounding sphere),
/// 1 its farthest. The cue is 0 up to `near` and full (`strength`) from `far` on, smoothly between.
struct DepthCue {
  enum class By { depth, focus };
  By by = By::depth;
  float strength = 0.0f;  ///< 0 (off: the picture as without a cue) .. 1
  float near = 0.3f, far = 1.0f;
  float focus = 0.0f;  ///< By::focus: the depth in focus; near and far then measure distance from it

  bool enabled() const { return strength > 0.0f; }
  bool operator==(const DepthCue&) const = default;
};

struct DrawStyle {
  float crease_degrees = 50.0f;
  std::array<LineStyle, kLineKindCount> lines;  ///< indexed by LineKind
  StrokeLook strokes;
  float blur_pixels = 0.7f;             ///< image-space Gaussian blur of the render
  std::optional<glm::vec3> background;  ///< linear RGB; nullopt for transparent
  DepthCue depth_cue;

  LineStyle& line(LineKind k) { return lines[static_cast<std::size_t>(k)]; }
  const LineStyle& line(LineKind k) const { return lines[static_cast<std::size_t>(k)]; }

  bool operator==(const DrawStyle&) const = default;
};

}  // namespace airbrush
