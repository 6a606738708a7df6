// TriangleBvh: a bounding-volume hierarchy over a mesh's triangles (axis-aligned boxes), for finding the
// pairs of triangles whose boxes overlap: where two parts of a figure may cross. Built in Morton order of the
// triangles' centres (one sort, each range split where its codes first differ, boxes merged bottom-up), so
// the build is a sort and a linear pass; two trees are searched against each other by descending both at once
// (only node pairs whose boxes overlap are visited). Written here: Debian's geometry packages that have one
// (CGAL, Embree) are large dependencies for this one query, and a tree over boxes is short.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "airbrush/core/check.h"
#include "airbrush/geometry/topology.h"

namespace airbrush {

struct Box {
  glm::vec3 lo{1e30f}, hi{-1e30f};
  void grow(const glm::vec3& p);
  void grow(const Box& b);
  bool overlaps(const Box& b) const {  // inline: the searches' inner loops
    return lo.x <= b.hi.x && b.lo.x <= hi.x && lo.y <= b.hi.y && b.lo.y <= hi.y && lo.z <= b.hi.z &&
           b.lo.z <= hi.z;
  }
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
    std::vector<std::uint32_t> stack{0};
    while (!stack.empty()) {
      const Node& n = nodes_[stack.back()];
      stack.pop_back();
      if (!n.box.overlaps(box)) continue;
      if (n.count > 0) {
        for (std::uint32_t i = n.first; i < n.first + n.count; ++i)
          if (boxes_[i].overlaps(box)) visit(faces_[i]);
      } else {
        stack.push_back(n.first + 1), stack.push_back(n.first);
      }
    }
  }

  /// Calls visit(f, g) for every triangle f under node `node` of this tree and g of `other` whose boxes
  /// overlap, in a fixed order.
  template <class Visit>
  void overlapping_pairs(std::uint32_t node, const TriangleBvh& other, Visit&& visit) const {
    if (nodes_.empty() || other.nodes_.empty()) return;
    AIRBRUSH_DCHECK(node < nodes_.size());
    std::vector<std::pair<std::uint32_t, std::uint32_t>> stack{{node, 0}};
    while (!stack.empty()) {
      const auto [a, b] = stack.back();
      stack.pop_back();
      const Node &na = nodes_[a], &nb = other.nodes_[b];
      if (!na.box.overlaps(nb.box)) continue;
      if (na.count > 0 && nb.count > 0) {
        for (std::uint32_t i = na.first; i < na.first + na.count; ++i)
          for (std::uint32_t j = nb.first; j < nb.first + nb.count; ++j)
            if (boxes_[i].overlaps(other.boxes_[j])) visit(faces_[i], other.faces_[j]);
      } else if (nb.count > 0 || (na.count == 0 && volume(na.box) >= volume(nb.box))) {
        stack.push_back({na.first + 1, b}), stack.push_back({na.first, b});  // the larger one descends
      } else {
        stack.push_back({a, nb.first + 1}), stack.push_back({a, nb.first});
      }
    }
  }

  /// Calls visit(f, g) once for every two different triangles of the tree whose boxes overlap, in a fixed
  /// order.
  template <class Visit>
  void overlapping_pairs_within(Visit&& visit) const {
    if (nodes_.empty()) return;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> stack{{0, 0}};
    while (!stack.empty()) {
      const auto [a, b] = stack.back();
      stack.pop_back();
      const Node &na = nodes_[a], &nb = nodes_[b];
      if (!na.box.overlaps(nb.box)) continue;
      if (a == b) {  // a node against itself: its children against themselves and each other
        if (na.count > 0) {
          for (std::uint32_t i = na.first; i < na.first + na.count; ++i)
            for (std::uint32_t j = i + 1; j < na.first + na.count; ++j)
              if (boxes_[i].overlaps(boxes_[j])) visit(faces_[i], faces_[j]);
        } else {
          stack.push_back({na.first, na.first + 1}), stack.push_back({na.first + 1, na.first + 1});
          stack.push_back({na.first, na.first});
        }
      } else if (na.count > 0 && nb.count > 0) {
        for (std::uint32_t i = na.first; i < na.first + na.count; ++i)
          for (std::uint32_t j = nb.first; j < nb.first + nb.count; ++j)
            if (boxes_[i].overlaps(boxes_[j])) visit(faces_[i], faces_[j]);
      } else if (nb.count > 0 || (na.count == 0 && volume(na.box) >= volume(nb.box))) {
        stack.push_back({na.first + 1, b}), stack.push_back({na.first, b});
      } else {
        stack.push_back({a, nb.first + 1}), stack.push_back({a, nb.first});
      }
    }
  }

  /// The nodes `depth` levels below the root (or the leaves above that), left to right: the roots of
  /// subtrees to search in parallel.
  std::vector<std::uint32_t> nodes_at_depth(int depth) const;
  /// The box of everything in the tree (empty for no faces).
  Box bounds() const { return nodes_.empty() ? Box{} : nodes_[0].box; }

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
  static float volume(const Box& b) {
    const glm::vec3 s = b.hi - b.lo;
    return s.x * s.y * s.z;
  }
  /// Builds node `node` over faces [begin, end) of the Morton order `codes`; returns its box.
  Box build(std::uint32_t node, std::uint32_t begin, std::uint32_t end,
            const std::vector<std::uint32_t>& codes);

  std::vector<Node> nodes_;
  std::vector<std::uint32_t> faces_;  ///< in leaf order
  std::vector<Box> boxes_;            ///< of faces_, in the same order
};

}  // namespace airbrush
