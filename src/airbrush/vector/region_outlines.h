// region_outlines: the regions of a label image (each pixel's region, 0 for none) as closed polygons that
// tile the image as the pixels do. Neighbouring regions share their boundaries point for point: each piece
// of boundary between two regions (from one junction of three or more regions to the next) is smoothed
// once, and both regions use that same polyline, one of them backwards. Filled side by side, the regions
// leave no gap and overlap nowhere.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

namespace airbrush {

struct RegionOutline {
  std::uint32_t label = 0;
  /// Closed rings in pixels (y down, the image's corners at (0, 0) and (width, height)), the region on
  /// the right of each as it is walked: its outer rings clockwise on screen, its holes anticlockwise, so
  /// that the non-zero fill rule fills the region and nothing else. The last point does not repeat the first.
  std::vector<std::vector<glm::vec2>> rings;
};

/// The outlines of the regions of `labels` (width x height, row-major, top row first), one for each label
/// other than 0 that some pixel has, in increasing label order. A region's pixels need not be connected:
/// each piece (4-connected) gets its ring, each hole in it another. Each boundary runs through the
/// midpoints of its pixel edges (which takes the pixel staircase off) and is then simplified to within
/// `tolerance` pixels; the points where three or more regions meet stay where the pixels put them.
std::vector<RegionOutline> region_outlines(const std::vector<std::uint32_t>& labels, int width, int height,
                                           float tolerance = 0.4f);

}  // namespace airbrush
