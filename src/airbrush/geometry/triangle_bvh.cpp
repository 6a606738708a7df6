#include "airbrush/geometry/triangle_bvh.h"

#include <algorithm>
#include <numeric>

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
  boxes_.resize(faces_.size());
  centres_.resize(faces_.size());
  for (std::size_t i = 0; i < faces_.size(); ++i) {
    boxes_[i] = box_of(t, faces_[i]);
    centres_[i] = 0.5f * (boxes_[i].lo + boxes_[i].hi);
  }
  nodes_.reserve(2 * faces_.size() / kLeafFaces + 2);
  nodes_.emplace_back();
  build(0, 0, static_cast<std::uint32_t>(faces_.size()), 0);
  centres_ = {};
}

void TriangleBvh::build(std::uint32_t node, std::uint32_t begin, std::uint32_t end, int depth) {
  Box box;
  for (std::uint32_t i = begin; i < end; ++i) box.grow(boxes_[i]);
  nodes_[node].box = box;
  if (end - begin <= kLeafFaces || depth >= kMaxDepth) {
    nodes_[node].first = begin, nodes_[node].count = end - begin;
    return;
  }
  const glm::vec3 size = box.hi - box.lo;
  const int axis = size.x >= size.y && size.x >= size.z ? 0 : size.y >= size.z ? 1 : 2;
  // Sort this node's faces (with their boxes and centres) about the median centre along the axis.
  std::vector<std::uint32_t> order(end - begin);
  std::iota(order.begin(), order.end(), begin);
  const std::uint32_t mid = (end - begin) / 2;
  std::nth_element(order.begin(), order.begin() + mid, order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return centres_[a][axis] < centres_[b][axis]; });
  std::vector<std::uint32_t> faces(order.size());
  std::vector<Box> boxes(order.size());
  std::vector<glm::vec3> centres(order.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    faces[i] = faces_[order[i]], boxes[i] = boxes_[order[i]], centres[i] = centres_[order[i]];
  std::copy(faces.begin(), faces.end(), faces_.begin() + begin);
  std::copy(boxes.begin(), boxes.end(), boxes_.begin() + begin);
  std::copy(centres.begin(), centres.end(), centres_.begin() + begin);
  const auto left = static_cast<std::uint32_t>(nodes_.size());
  nodes_[node].first = left, nodes_[node].count = 0;
  nodes_.emplace_back();
  nodes_.emplace_back();
  build(left, begin, begin + mid, depth + 1);
  build(left + 1, begin + mid, end, depth + 1);
}

std::size_t TriangleBvh::memory_bytes() const {
  return nodes_.size() * sizeof(Node) + faces_.size() * sizeof(std::uint32_t) + boxes_.size() * sizeof(Box);
}

}  // namespace airbrush
