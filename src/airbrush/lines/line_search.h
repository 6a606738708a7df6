// LineSearch: how a view's polygonal lines and smooth contour are found, chosen once. Through a
// LineHierarchy (output-sensitive; it hands a mesh it can skip little of to brute force itself), or by brute
// force over every edge and face. Both give the same lines, edge for edge and in the same order; the choice
// is only about speed (and `lines --search brute`, for comparing them).
#pragma once

#include <vector>

#include "airbrush/core/check.h"
#include "airbrush/core/enum_names.h"
#include "airbrush/geometry/topology.h"
#include "airbrush/lines/chains.h"
#include "airbrush/lines/extract_lines.h"
#include "airbrush/lines/line_hierarchy.h"
#include "airbrush/lines/smooth_contours.h"

namespace airbrush {

enum class SearchMethod { hierarchy, brute };
inline constexpr EnumNames<SearchMethod, 2> kSearchMethodNames{"line search", {"hierarchy", "brute"}};

class LineSearch {
 public:
  /// Searches `topology` through `hierarchy` (built over it), or by brute force where it is null. Both
  /// must outlive the search.
  LineSearch(const MeshTopology& topology, const LineHierarchy* hierarchy)
      : topology_(topology), hierarchy_(hierarchy) {
    AIRBRUSH_DCHECK(!hierarchy || hierarchy->built_for(topology));
  }

  /// The polygonal lines of `view` (extract_lines). `stats`, when given, says how much was visited.
  void lines(const View& view, const LineParams& params, FeatureLines& out, HierarchyScratch& scratch,
             SearchStats* stats = nullptr) const;
  /// The smooth contour's segments of `view` (extract_contours).
  void contours(const View& view, std::vector<ContourSegment>& out, HierarchyScratch& scratch,
                bool serial = false, SearchStats* stats = nullptr) const;
  /// The directed chains of contour segments found by `contours` (chain_contours): across the faces'
  /// adjacency where the hierarchy keeps it, else through a table of start edges; the same chains.
  void chain(const std::vector<ContourSegment>& segments, std::vector<ContourChain>& out,
             ChainScratch& scratch) const;

  const MeshTopology& topology() const { return topology_; }
  /// The hierarchy searched, or null for brute force.
  const LineHierarchy* hierarchy() const { return hierarchy_; }

 private:
  const MeshTopology& topology_;
  const LineHierarchy* hierarchy_;
};

}  // namespace airbrush
