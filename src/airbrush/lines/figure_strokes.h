// figure_strokes: the strokes of a figure made of parts. Each part is drawn with the stroke settings its
// look gives it (find_view_strokes over the parts of one settings alone), visible against the whole
// figure's depth; where the settings ask, the curves where parts cross (intersection lines, from the
// MeshData) and the edges where parts meet on screen (part boundaries, from the depth raster's parts) are
// strokes too. The renderer, `lines --strokes` and Python find a figure's strokes through this.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "airbrush/lines/camera.h"
#include "airbrush/lines/depth_raster.h"
#include "airbrush/lines/mesh_data.h"
#include "airbrush/lines/view_strokes.h"

namespace airbrush {

/// The strokes of the view `camera` of `mesh` under the key light `light_eye` (eye space): for each of
/// `settings`, the strokes of the parts `settings_of_part` gives it (one entry per part; none: all 0), found
/// over those parts alone and visible against the whole figure's `depth` (null: rasterized here on the CPU,
/// with each pixel's part). Each stroke's part is an index into the figure's parts; an intersection line's
/// part is the first of the two that cross. With one settings and one part this is find_view_strokes.
void find_figure_strokes(const MeshData& mesh, const Camera& camera, const glm::vec3& light_eye,
                         const std::vector<StrokeSettings>& settings,
                         const std::vector<std::uint32_t>& settings_of_part, const DepthRaster* depth,
                         SearchMethod method, std::vector<Stroke>& out, StrokeStats* stats = nullptr,
                         ViewStrokeScratch* scratch = nullptr);

/// find_figure_strokes in two steps, for a caller with something else to do until the depth is ready (the
/// renderer searches while the surface pass is drawn): search() finds the view's chains on the mesh, which
/// needs no depth, and strokes() projects them and splits them where their visibility against the depth
/// changes. The strokes are find_figure_strokes'. Keeps its buffers from view to view.
class FigureStrokeSearch {
 public:
  FigureStrokeSearch();
  ~FigureStrokeSearch();
  FigureStrokeSearch(const FigureStrokeSearch&) = delete;
  FigureStrokeSearch& operator=(const FigureStrokeSearch&) = delete;

  /// Finds the chains of the view, as find_figure_strokes takes it; `mesh` must outlive the strokes() that
  /// follows.
  void search(const MeshData& mesh, const Camera& camera, const glm::vec3& light_eye,
              const std::vector<StrokeSettings>& settings, const std::vector<std::uint32_t>& settings_of_part,
              SearchMethod method, ViewStrokeScratch* scratch = nullptr);
  /// The strokes of the chains the last search() found, visible against `depth` (null: rasterized here on
  /// the CPU); once per search() (an internal error otherwise). `stats` times both steps.
  void strokes(const DepthRaster* depth, std::vector<Stroke>& out, StrokeStats* stats = nullptr,
               ViewStrokeScratch* scratch = nullptr);

 private:
  struct Group;
  struct State;
  std::unique_ptr<State> state_;
};

/// The edges on screen between pixels of two different parts whose depths there are within `tolerance`
/// (they meet rather than one hiding the other), chained and smoothed into strokes of kind part_boundary,
/// each of the nearer part. Needs `depth`'s parts (none without them).
void part_boundary_strokes(const DepthRaster& depth, float tolerance, float min_length_pixels,
                           std::vector<Stroke>& out);

}  // namespace airbrush
