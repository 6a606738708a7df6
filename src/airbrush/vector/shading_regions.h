// shading_regions: the shaded picture as flat regions for a vector drawing, so that an illustrator can
// recolor the skin or move a shadow. The figure's visible area is split by its visible contours,
// silhouettes and boundaries and by its part boundaries into regions; each region is one filled path of its
// mean color ("fills"), or is split again into tone bands of its shading, each band a path of its own
// color ("tones"). The paths tile the figure: neighbours share their boundaries exactly (region_outlines).
#pragma once

#include <cstdint>
#include <vector>

#include "airbrush/image/image.h"
#include "airbrush/lines/stroke.h"
#include "airbrush/vector/vector_drawing.h"

namespace airbrush {

/// The figure's regions in `picture`'s pixels: 0 where no surface is, 1.. for the regions, each
/// 4-connected, within one part (`part_ids`: each pixel's part plus one, 0 for none, as
/// Renderer::part_ids gives; empty: one part). The figure is where the picture's alpha is at least 1/2,
/// or, where the picture is opaque (a background), where `part_ids` has a part. Regions do not go
/// across a visible contour, silhouette or boundary of `strokes` (in the picture's pixels). The pixels
/// under those lines go to the region beside them; a region under `min_area` pixels joins the neighbour it
/// shares most boundary with in its part.
std::vector<std::uint32_t> figure_regions(const Image& picture, const std::vector<std::uint32_t>& part_ids,
                                          const std::vector<Stroke>& strokes, std::size_t min_area = 24);

/// `regions` (as figure_regions gives) split into bands of `levels` tones each (1 to 64), 1.. for the
/// bands, each 4-connected and within one region. The tones are chosen per region in OKLab lightness (the
/// space of the palettes' presets) so that they fit its shading closely (Lloyd's 1-D k-means); bands of
/// under `min_area` pixels join their neighbour in the region.
std::vector<std::uint32_t> tone_bands(const Image& picture, const std::vector<std::uint32_t>& regions,
                                      int levels, std::size_t min_area = 8);

/// The layer of closed, filled paths, one for each label of `labels` (picture's size), each filled with
/// the mean color of its pixels in `picture` (averaged as displayed, in sRGB) and edged with a hairline
/// of the same color that hides antialiasing seams between neighbours in viewers, the layer clipped to
/// the outline of all the labels together so that no hairline spills out. Labelled "0 `name`".
VectorLayer shading_region_layer(const Image& picture, const std::vector<std::uint32_t>& labels,
                                 const std::string& name);

}  // namespace airbrush
