// TriangleBvh: a bounding-volume hierarchy over a mesh's triangles (axis-aligned boxes, split at the median
// of the longest axis), for finding the pairs of triangles whose boxes overlap: where two parts of a figure
// may cross. Written here: Debian's geometry packages that have one (CGAL, Embree) are large dependencies
// for this one query, and a median-split tree over boxes is short.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "airbrush/geometry/topology.h"

namespace airbrush {

struct Box {
  glm::vec3 lo{1e30f}, hi{-1e30f};
  void grow(const glm::vec3& p);
  void grow(const Box& b);
  bool overlaps(const Box& b) const;
};

class TriangleBvh {
 public:
  TriangleBvh() = default;
  /// A tree over the triangles `faces` of `topology` (indices into its triangles).
  TriangleBvh(const MeshTopology& topology, std::vector<std::uint32_t> faces);

  /// Calls visit(face) for every triangle of the tree whose box overlaps `box`.
  template <class Visit>
  void overlapping(const Box& box, Visit&& visit) const {
    if (nodes_.empty()) return;
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes_[stack[--top]];
      if (!n.box.overlaps(box)) continue;
      if (n.count > 0) {
        for (std::uint32_t i = n.first; i < n.first + n.count; ++i)
          if (boxes_[i].overlaps(box)) visit(faces_[i]);
      } else if (top + 2 <= 64) {
        stack[top++] = n.first;
        stack[top++] = n.first + 1;
      }
    }
  }

  /// The box of face `f` of the topology the tree was built over.
  static Box box_of(const MeshTopology& topology, std::uint32_t f);

  std::size_t memory_bytes() const;
  std::size_t face_count() const { return faces_.size(); }

 private:
  struct Node {
    Box box;
    std::uint32_t first = 0;  ///< leaf: its first face; inner: its left child (the right one follows)
    std::uint32_t count = 0;  ///< leaf: how many faces; 0: an inner node
  };
  void build(std::uint32_t node, std::uint32_t begin, std::uint32_t end, int depth);

  std::vector<Node> nodes_;
  std::vector<std::uint32_t> faces_;  ///< in leaf order
  std::vector<Box> boxes_;            ///< of faces_, in the same order
  // While building: the faces' centres and boxes, and the order the tree splits them in.
  std::vector<glm::vec3> centres_;
  std::vector<std::uint32_t> order_;
  const std::vector<Box>* box_scratch_ = nullptr;
};

}  // namespace airbrush
