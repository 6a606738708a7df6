// view_strokes: the strokes of one view. Feature lines are found (smooth contours, polygonal silhouettes,
// boundaries, non-manifold edges, creases with hysteresis), chained into polylines, given warm weights from
// the key light, projected, split where their visibility against a depth raster changes, and the short ones
// dropped.
#pragma once

#include <array>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "airbrush/geometry/curvature.h"
#include "airbrush/geometry/topology.h"
#include "airbrush/lines/chains.h"
#include "airbrush/lines/curvature_lines.h"
#include "airbrush/lines/depth_raster.h"
#include "airbrush/lines/extract_lines.h"
#include "airbrush/lines/line_hierarchy.h"
#include "airbrush/lines/stroke.h"
#include "airbrush/lines/view.h"

namespace airbrush {

struct StrokeSettings {
  /// Which kinds to find, by StrokeKind. The default draws smooth contours rather than polygonal
  /// silhouettes.
  std::array<bool, kStrokeKindCount> kinds{true, false, true, true, true, true};
  /// Creases: a stroke starts on an edge whose faces meet at >= crease_degrees and goes on along edges of
  /// >= crease_low_degrees (hysteresis), so a noisy crease stays one stroke. low <= high.
  float crease_degrees = 50.0f;
  float crease_low_degrees = 35.0f;
  /// Suggestive contours where D_w kr / (n . v), in units of the bounding radius, is at least this; faded in
  /// up to twice it.
  float suggestive_threshold = 20.0f;
  /// Curvature lines: a stroke starts where |k| times the bounding radius reaches curvature_threshold and
  /// goes on while it stays at least curvature_low_threshold (<= it).
  float curvature_threshold = 12.0f;
  float curvature_low_threshold = 8.0f;
  /// Visible strokes shorter than this on screen are dropped.
  float min_length_pixels = 4.0f;
  /// The warm weight goes from 0 to 1 as dot(normal, light) goes from -warm_blend to +warm_blend.
  float warm_blend = 0.15f;
  /// How far behind the depth raster a stroke point may lie and still count as visible, as a fraction of
  /// the framed radius (smooth contours lie slightly inside the polygonal surface).
  float depth_tolerance = 0.015f;
  /// Keep the hidden parts too, as strokes with visible = false.
  bool keep_hidden = false;
};

/// The camera and light of the view.
struct StrokeCamera {
  glm::mat4 view{1.0f};               ///< mesh to eye space (the viewer looks down -z)
  glm::mat4 projection{1.0f};         ///< eye to clip space
  int width = 1, height = 1;          ///< pixels
  View line_view;                     ///< the same view, for the line tests
  glm::vec3 light{0.0f, 0.0f, 1.0f};  ///< towards the key light, mesh coordinates, unit
  float radius = 1.0f;                ///< the framed bounding radius, for depth tolerances
};

/// How many strokes of each kind came out, and what the chaining and splitting did.
struct StrokeStats {
  std::array<std::size_t, kStrokeKindCount> chains{};   ///< chains before visibility and length
  std::array<std::size_t, kStrokeKindCount> strokes{};  ///< visible strokes written
  std::size_t dropped_short = 0;                        ///< visible pieces under min_length_pixels
};

/// Buffers reused across calls (a renderer keeps one), so that a warm call allocates little.
struct ViewStrokeScratch {
  HierarchyScratch hierarchy;
  ContourScratch contour;
  LineScratch lines;
  FeatureLines feature_lines;
  std::vector<ContourSegment> segments;
  std::vector<ContourChain> contour_chains;
  ChainScratch chain;
  std::vector<EdgeChain> edge_chains;
  std::vector<FadedSegment> faded;
};

/// The strokes of `camera`'s view of `topology`, visible ones against `depth` (nullptr: every point counts
/// as visible; points behind the eye never do). `hierarchy`, when given, finds the lines output-sensitively
/// (the result is the same). `curvature` (of the topology) serves the suggestive contours and curvature
/// lines; when null and they are asked for it is estimated here. Order: the polygonal and contour kinds,
/// then suggestive contours and curvature lines; chain by chain. Deterministic.
void build_view_strokes(const MeshTopology& topology, const StrokeCamera& camera,
                        const StrokeSettings& settings, const DepthRaster* depth,
                        const LineHierarchy* hierarchy, const MeshCurvature* curvature,
                        std::vector<Stroke>& out, StrokeStats* stats = nullptr,
                        ViewStrokeScratch* scratch = nullptr);

}  // namespace airbrush
