#include "airbrush/lines/line_search.h"

namespace airbrush {

void LineSearch::lines(const View& view, const LineParams& params, FeatureLines& out,
                       HierarchyScratch& scratch, SearchStats* stats) const {
  if (hierarchy_) {
    hierarchy_->extract(topology_, view, params, out, scratch, stats);
    return;
  }
  extract_lines(topology_, view, params, out, scratch.brute);
  if (stats) stats->faces_visited = 1.0, stats->brute_force = true;
}

void LineSearch::contours(const View& view, std::vector<ContourSegment>& out, HierarchyScratch& scratch,
                          bool serial, SearchStats* stats) const {
  if (hierarchy_) {
    hierarchy_->extract_contours(topology_, view, out, scratch, serial, stats);
    return;
  }
  extract_contours(topology_, view, out, scratch.brute_contour, serial);
  if (stats) stats->contour_faces_visited = 1.0, stats->contour_brute_force = true;
}

void LineSearch::chain(const std::vector<ContourSegment>& segments, std::vector<ContourChain>& out,
                       ChainScratch& scratch) const {
  if (hierarchy_)
    chain_contours(segments, ContourSurface{topology_, hierarchy_->face_adjacency()}, out, &scratch);
  else
    chain_contours(segments, out, true, &scratch);
}

}  // namespace airbrush
