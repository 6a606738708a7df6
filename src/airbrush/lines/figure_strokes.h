// figure_strokes: the strokes of a figure made of parts. Each part is drawn with the stroke settings its
// look gives it (find_view_strokes over the parts of one settings alone), visible against the whole
// figure's depth; where the settings ask, the curves where parts cross (intersection lines, from the
// MeshData) and the edges where parts meet on screen (part boundaries, from the depth raster's parts) are
// strokes too. The renderer, `lines --strokes` and Python find a figure's strokes through this.
#pragma once

#include <cstdint>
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

/// The edges on screen between pixels of two different parts whose depths there are within `tolerance`
/// (they meet rather than one hiding the other), chained and smoothed into strokes of kind part_boundary,
/// each of the nearer part. Needs `depth`'s parts (none without them).
void part_boundary_strokes(const DepthRaster& depth, float tolerance, float min_length_pixels,
                           std::vector<Stroke>& out);

}  // namespace airbrush
