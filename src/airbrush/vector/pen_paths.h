// pen_paths: polylines made ready for a pen plotter. Paths that meet end to end are joined, and their order
// is chosen to keep the pen's travel between them (pen up) short.
#pragma once

#include <vector>

#include <glm/vec2.hpp>

#include "airbrush/vector/vector_drawing.h"

namespace airbrush {

/// Joins the open paths of `paths` whose ends lie within `tolerance` pixels of each other, end to end and
/// either way round, nearest ends first; a chain whose two ends meet becomes one closed path. A joined path
/// keeps the style of its first piece (callers merge paths of one style). Order is not kept.
void merge_paths(std::vector<VectorPath>& paths, float tolerance);

/// Makes polylines fit for a pen: no point within 0.1 px of the one before it (they print as one point),
/// and no reversal (a turn of more than 150 degrees, where the pen would go back over what it drew): a
/// spur of up to 4 px at a reversal is cut off (at an end of an open path, the end itself), and a longer
/// doubling back splits the path there, a closed one opening at that point. Paths left with fewer than two
/// points are dropped; styles are kept.
void clean_polylines(std::vector<VectorPath>& paths);

/// Whether a, b, c turn back at b by more than `degrees` (both legs longer than zero).
bool turns_back(glm::vec2 a, glm::vec2 b, glm::vec2 c, float degrees = 150.0f);

/// Orders `paths`, turning open ones round where that helps, so that the pen-up travel from `start`
/// through all of them is short: the nearest-neighbour tour (the nearest free end next), then 2-opt moves
/// (reversing a run of paths) for as long as they shorten it. Never longer than the nearest-neighbour tour.
void order_paths(std::vector<VectorPath>& paths, glm::vec2 start = glm::vec2(0.0f));

/// The pen-up travel from `start` through `paths` in their order (entering each at its first point).
double pen_up_travel(const std::vector<VectorPath>& paths, glm::vec2 start = glm::vec2(0.0f));

/// The length of a path (a closed one back to its start).
double path_length(const VectorPath& path);

}  // namespace airbrush
