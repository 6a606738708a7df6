#include "airbrush/lines/smooth_contours.h"
#include "airbrush/core/parallel.h"

#include <glm/common.hpp>

#include "airbrush/lines/facing.h"

namespace airbrush {
namespace {

constexpr std::size_t kFaceBlock = 1 << 14;  // faces a task; fixed, so the split never depends on threads

ContourPoint crossing(std::uint32_t a, std::uint32_t b, float ga, float gb) {
  // Always from the low vertex to the high one, so both faces of the edge compute the same point.
  if (a > b) {
    std::swap(a, b);
    std::swap(ga, gb);
  }
  return {{a, b}, ga / (ga - gb)};
}

}  // namespace

bool contour_segment(std::uint32_t face, const glm::uvec3& tri, const float g[3], ContourSegment& out) {
  const bool pos[3] = {g[0] > 0.0f, g[1] > 0.0f, g[2] > 0.0f};
  if (pos[0] == pos[1] && pos[1] == pos[2]) return false;
  out.face = face;
  // Around the face (counter-clockwise about its normal): the contour leaves the positive region at the
  // edge where + turns to -, and comes back where - turns to +. From the first to the second keeps the
  // positive side on the left.
  for (int k = 0; k < 3; ++k) {
    const int l = (k + 1) % 3;
    if (pos[k] == pos[l]) continue;
    const ContourPoint p = crossing(tri[k], tri[l], g[k], g[l]);
    if (pos[k])
      out.to = p;
    else
      out.from = p;
  }
  return true;
}

glm::vec3 contour_position(const MeshTopology& t, const ContourPoint& p) {
  return glm::mix(t.positions[p.edge.x], t.positions[p.edge.y], p.t);
}

void contour_values(const MeshTopology& t, const View& view, ContourScratch& scratch, bool serial) {
  const std::size_t nv = t.vertex_count();
  const glm::vec3 w = view_point(view);
  const bool ortho = view.orthographic;
  scratch.g.resize(nv);
  // g's signs as bits besides: the face pass tests three bits of a table that stays in cache (about 1/32 of
  // g's size) and reads g itself only at the few faces that the contour crosses.
  const std::size_t words = (nv + 63) / 64;
  scratch.positive.resize(words);
  float* g = scratch.g.data();
  std::uint64_t* positive = scratch.positive.data();
  const glm::vec3* n = t.vertex_normals.data();
  const glm::vec3* p = t.positions.data();
  auto values = [=](std::size_t begin, std::size_t end) {
    for (std::size_t word = begin; word < end; ++word) {
      std::uint64_t bits = 0;
      const std::size_t first = 64 * word, last = std::min(nv, first + 64);
      for (std::size_t v = first; v < last; ++v) {
        g[v] = contour_value(n[v], p[v], w, ortho);
        bits |= std::uint64_t(g[v] > 0.0f) << (v - first);
      }
      positive[word] = bits;
    }
  };
  if (serial)
    values(0, words);
  else
    parallel_for_ranges(std::size_t{0}, words, 1 << 9, values);
}

void extract_contours(const MeshTopology& t, const View& view, std::vector<ContourSegment>& out,
                      ContourScratch& scratch, bool serial) {
  contour_values(t, view, scratch, serial);
  const std::size_t nf = t.face_count();
  const std::size_t blocks = (nf + kFaceBlock - 1) / kFaceBlock;
  scratch.picked.resize(nf);
  scratch.count.resize(blocks);
  ContourSegment* picked = scratch.picked.data();
  std::uint32_t* count = scratch.count.data();
  const glm::uvec3* tris = t.triangles.data();
  const std::uint64_t* positive = scratch.positive.data();
  const float* g = scratch.g.data();
  auto block = [=](std::size_t b) {
    const std::size_t first = b * kFaceBlock, last = std::min(nf, first + kFaceBlock);
    ContourSegment* const start = picked + first;
    ContourSegment* o = contour_crossed_faces(tris, first, last, positive, start);
    o = contour_segments_of_crossed(tris, g, start, o);
    count[b] = static_cast<std::uint32_t>(o - start);
  };
  for_each_task(blocks, serial, block);
  out.clear();
  for (std::size_t b = 0; b < blocks; ++b)
    out.insert(out.end(), picked + b * kFaceBlock, picked + b * kFaceBlock + count[b]);
}

}  // namespace airbrush
