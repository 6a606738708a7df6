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
#include "airbrush/lines/camera.h"
#include "airbrush/lines/chains.h"
#include "airbrush/lines/curvature_lines.h"
#include "airbrush/lines/depth_raster.h"
#include "airbrush/lines/extract_lines.h"
#include "airbrush/lines/line_hierarchy.h"
#include "airbrush/lines/line_search.h"
#include "airbrush/lines/mesh_data.h"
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
  /// Closed contour and silhouette loops whose whole loop spans less than this on screen (the larger side of
  /// its bounding box, hidden parts included) are dropped: the specks and rings scan noise leaves on a dense
  /// mesh, which flicker as it turns. 0 keeps every loop.
  float min_loop_pixels = 8.0f;
  /// The warm weight goes from 0 to 1 as dot(normal, light) goes from -warm_blend to +warm_blend.
  float warm_blend = 0.15f;
  /// How far behind the depth raster a stroke point may lie and still count as visible, as a fraction of
  /// the framed radius (smooth contours lie slightly inside the polygonal surface).
  float depth_tolerance = 0.015f;
  /// Keep the hidden parts too, as strokes with visible = false.
  bool keep_hidden = false;
  /// Keep where each point lies on the mesh (Stroke::surface), which tracking strokes through a mesh
  /// sequence needs (StrokeTracker).
  bool surface_points = false;
  /// Intersection lines where a part crosses itself too, not only where parts cross each other.
  bool self_intersections = false;

  bool operator==(const StrokeSettings&) const = default;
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

/// The camera as stroke extraction takes it, with the key light `light_eye` (towards it, eye space).
StrokeCamera stroke_camera(const Camera& camera, const glm::vec3& light_eye);

/// How many strokes of each kind came out, and what the chaining and splitting did.
struct StrokeStats {
  std::array<std::size_t, kStrokeKindCount> chains{};   ///< chains before visibility and length
  std::array<std::size_t, kStrokeKindCount> strokes{};  ///< visible strokes written
  std::size_t dropped_short = 0;                        ///< visible pieces under min_length_pixels
  std::size_t dropped_loops = 0;                        ///< closed contour loops under min_loop_pixels
  double depth_raster_ms = 0.0;  ///< find_view_strokes: rasterizing the depth on the CPU (0: given one)
  double strokes_ms = 0.0;       ///< find_view_strokes: finding the strokes
};

/// Buffers reused across calls (a renderer keeps one), so that a warm call allocates little.
struct ViewStrokeScratch {
  HierarchyScratch hierarchy;
  FeatureLines feature_lines;
  std::vector<ContourSegment> segments;
  std::vector<ContourChain> contour_chains;
  ChainScratch chain;
  std::vector<EdgeChain> edge_chains;
  std::vector<FadedSegment> faded;
  DepthRaster depth;  ///< find_view_strokes: the CPU's depth of the view
};

/// Whether `settings` asks for a kind found from the mesh's curvature (suggestive contours, curvature
/// ridges and valleys).
bool needs_curvature(const StrokeSettings& settings);

/// The strokes of `camera`'s view of the mesh `search` searches, visible ones against `depth` (nullptr:
/// every point counts as visible; points behind the eye never do). `curvature` (of the mesh) serves the
/// suggestive contours and curvature lines; when null and they are asked for it is estimated here. Order: the
/// contour and polygonal kinds, then suggestive contours and curvature lines; chain by chain. Deterministic.
/// `raster_parts`, when the depth raster keeps parts (DepthRaster::part) of a larger figure than this
/// mesh, gives the raster's number of each of this mesh's parts; null: the same numbers.
void build_view_strokes(const LineSearch& search, const StrokeCamera& camera, const StrokeSettings& settings,
                        const DepthRaster* depth, const MeshCurvature* curvature, std::vector<Stroke>& out,
                        StrokeStats* stats = nullptr, ViewStrokeScratch* scratch = nullptr,
                        const std::vector<std::uint32_t>* raster_parts = nullptr);

/// The strokes of the view `camera` of `mesh` under the key light `light_eye` (towards it, eye space): the
/// one stroke pipeline of the renderer, `lines --strokes` and Python. Lines are found by `method`, the
/// curvature taken from `mesh` (built there once), and visibility tested against `depth`, the renderer's
/// depth of this very view, or, where `depth` is null, against the mesh rasterized here on the CPU.
void find_view_strokes(const MeshData& mesh, const Camera& camera, const glm::vec3& light_eye,
                       const StrokeSettings& settings, const DepthRaster* depth, SearchMethod method,
                       std::vector<Stroke>& out, StrokeStats* stats = nullptr,
                       ViewStrokeScratch* scratch = nullptr,
                       const std::vector<std::uint32_t>* raster_parts = nullptr);

}  // namespace airbrush
