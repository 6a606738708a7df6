#include "airbrush/geometry/triangle_bvh.h"

#include <algorithm>

#include <glm/common.hpp>

namespace airbrush {
namespace {

constexpr std::uint32_t kLeafFaces = 4;
constexpr int kMaxDepth = 60;  // the traversal's stack holds a path of 64

}  // namespace

void Box::grow(const glm::vec3& p) {
  lo = glm::min(lo, p), hi = glm::max(hi, p);
}

void Box::grow(const Box& b) {
  lo = glm::min(lo, b.lo), hi = glm::max(hi, b.hi);
}

bool Box::overlaps(const Box& b) const {
  return lo.x <= b.hi.x && b.lo.x <= hi.x && lo.y <= b.hi.y && b.lo.y <= hi.y && lo.z <= b.hi.z &&
         b.lo.z <= hi.z;
}

Box TriangleBvh::box_of(const MeshTopology& t, std::uint32_t f) {
  Box b;
  for (int k = 0; k < 3; ++k) b.grow(t.positions[t.triangles[f][k]]);
  return b;
}

TriangleBvh::TriangleBvh(const MeshTopology& t, std::vector<std::uint32_t> faces) : faces_(std::move(faces)) {
  if (faces_.empty()) return;
  const std::size_t n = faces_.size();
  std::vector<Box> boxes(n);
  centres_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    boxes[i] = box_of(t, faces_[i]);
    centres_[i] = 0.5f * (boxes[i].lo + boxes[i].hi);
  }
  // The tree is built over an order of the faces, split in place; the faces and boxes are put in that
  // order at the end.
  order_.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) order_[i] = i;
  box_scratch_ = &boxes;
  nodes_.reserve(2 * n / kLeafFaces + 2);
  nodes_.emplace_back();
  build(0, 0, static_cast<std::uint32_t>(n), 0);
  std::vector<std::uint32_t> faces_in_order(n);
  boxes_.resize(n);
  for (std::size_t i = 0; i < n; ++i) faces_in_order[i] = faces_[order_[i]], boxes_[i] = boxes[order_[i]];
  faces_.swap(faces_in_order);
  centres_ = {}, order_ = {};
  box_scratch_ = nullptr;
}

void TriangleBvh::build(std::uint32_t node, std::uint32_t begin, std::uint32_t end, int depth) {
  const std::vector<Box>& boxes = *box_scratch_;
  Box box;
  for (std::uint32_t i = begin; i < end; ++i) box.grow(boxes[order_[i]]);
  nodes_[node].box = box;
  if (end - begin <= kLeafFaces || depth >= kMaxDepth) {
    nodes_[node].first = begin, nodes_[node].count = end - begin;
    return;
  }
  const glm::vec3 size = box.hi - box.lo;
  const int axis = size.x >= size.y && size.x >= size.z ? 0 : size.y >= size.z ? 1 : 2;
  const std::uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](std::uint32_t a, std::uint32_t b) { return centres_[a][axis] < centres_[b][axis]; });
  const auto left = static_cast<std::uint32_t>(nodes_.size());
  nodes_[node].first = left, nodes_[node].count = 0;
  nodes_.emplace_back();
  nodes_.emplace_back();
  build(left, begin, mid, depth + 1);
  build(left + 1, mid, end, depth + 1);
}

std::size_t TriangleBvh::memory_bytes() const {
  return nodes_.size() * sizeof(Node) + faces_.size() * sizeof(std::uint32_t) + boxes_.size() * sizeof(Box);
}

}  // namespace airbrush
