#include "airbrush/geometry/triangle_bvh.h"

#include <algorithm>
#include <bit>

#include <glm/common.hpp>

namespace airbrush {
namespace {

constexpr std::uint32_t kLeafFaces = 4;

// The 10 low bits of v spread to every third bit.
std::uint32_t spread_bits(std::uint32_t v) {
  v = (v * 0x00010001u) & 0xFF0000FFu;
  v = (v * 0x00000101u) & 0x0F00F00Fu;
  v = (v * 0x00000011u) & 0xC30C30C3u;
  v = (v * 0x00000005u) & 0x49249249u;
  return v;
}

// The 30-bit Morton code of a point of the unit cube.
std::uint32_t morton_code(const glm::vec3& unit) {
  const glm::vec3 q = glm::clamp(unit * 1024.0f, glm::vec3(0.0f), glm::vec3(1023.0f));
  return spread_bits(std::uint32_t(q.x)) << 2 | spread_bits(std::uint32_t(q.y)) << 1 |
         spread_bits(std::uint32_t(q.z));
}

}  // namespace

void Box::grow(const glm::vec3& p) {
  lo = glm::min(lo, p), hi = glm::max(hi, p);
}

void Box::grow(const Box& b) {
  lo = glm::min(lo, b.lo), hi = glm::max(hi, b.hi);
}

Box TriangleBvh::box_of(const MeshTopology& t, std::uint32_t f) {
  Box b;
  for (int k = 0; k < 3; ++k) b.grow(t.positions[t.triangles[f][k]]);
  return b;
}

TriangleBvh::TriangleBvh(const MeshTopology& t, std::vector<std::uint32_t> faces) {
  if (faces.empty()) return;
  const std::size_t n = faces.size();
  std::vector<Box> boxes(n);
  Box centres;
  for (std::size_t i = 0; i < n; ++i) {
    boxes[i] = box_of(t, faces[i]);
    centres.grow(0.5f * (boxes[i].lo + boxes[i].hi));
  }
  // The faces sorted by the Morton code of their centres (ties by their place in `faces`).
  const glm::vec3 size = glm::max(centres.hi - centres.lo, glm::vec3(1e-30f));
  std::vector<std::uint64_t> keys(n);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec3 unit = (0.5f * (boxes[i].lo + boxes[i].hi) - centres.lo) / size;
    keys[i] = std::uint64_t(morton_code(unit)) << 32 | i;
  }
  std::sort(keys.begin(), keys.end());
  faces_.resize(n), boxes_.resize(n);
  std::vector<std::uint32_t> codes(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto from = static_cast<std::uint32_t>(keys[i]);
    faces_[i] = faces[from], boxes_[i] = boxes[from], codes[i] = static_cast<std::uint32_t>(keys[i] >> 32);
  }
  nodes_.reserve(2 * n / kLeafFaces + 2);
  nodes_.emplace_back();
  build(0, 0, static_cast<std::uint32_t>(n), codes);
}

Box TriangleBvh::build(std::uint32_t node, std::uint32_t begin, std::uint32_t end,
                       const std::vector<std::uint32_t>& codes) {
  if (end - begin <= kLeafFaces) {
    Box box;
    for (std::uint32_t i = begin; i < end; ++i) box.grow(boxes_[i]);
    nodes_[node] = {box, begin, end - begin};
    return box;
  }
  // Split where the codes' highest differing bit turns on (a split of space), unless that leaves less than a
  // quarter on one side (or every code is alike): then at the middle, so the depth stays logarithmic.
  const std::uint32_t len = end - begin, mid = begin + len / 2;
  std::uint32_t split = mid;
  if (const std::uint32_t differ = codes[begin] ^ codes[end - 1]; differ != 0) {
    const std::uint32_t bit = std::uint32_t(1) << (31 - std::countl_zero(differ));
    const auto at = std::partition_point(codes.begin() + begin, codes.begin() + end,
                                         [&](std::uint32_t c) { return (c & bit) == 0; });
    const auto s = static_cast<std::uint32_t>(at - codes.begin());
    if (s >= begin + len / 4 && s <= end - len / 4) split = s;
  }
  const auto left = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  nodes_.emplace_back();
  Box box = build(left, begin, split, codes);
  box.grow(build(left + 1, split, end, codes));
  nodes_[node] = {box, left, 0};
  return box;
}

std::vector<std::uint32_t> TriangleBvh::nodes_at_depth(int depth) const {
  if (nodes_.empty()) return {};
  std::vector<std::uint32_t> level{0};
  for (int d = 0; d < depth; ++d) {
    std::vector<std::uint32_t> next;
    for (const std::uint32_t n : level)
      if (nodes_[n].count > 0)
        next.push_back(n);
      else
        next.push_back(nodes_[n].first), next.push_back(nodes_[n].first + 1);
    level.swap(next);
  }
  return level;
}

std::size_t TriangleBvh::memory_bytes() const {
  return nodes_.size() * sizeof(Node) + faces_.size() * sizeof(std::uint32_t) + boxes_.size() * sizeof(Box);
}

}  // namespace airbrush
