#include "airbrush/lines/smooth_contours.h"
#include "airbrush/core/parallel.h"

#include <algorithm>

#include <glm/common.hpp>

#include "airbrush/lines/facing.h"

namespace airbrush {
namespace {

constexpr std::size_t kFaceBlock = 1 << 14;  // faces a task; fixed, so the split never depends on threads

// Selects rather than branches throughout: which way an edge runs, and which vertex of a crossed face lies
// alone on its side, are as good as random face to face, and mispredicted branches cost more than the work.
// (glm's vec3 indexes through a switch, a branch, so the corners are read from a plain array; that and
// the two crossings picked from an array on the stack took a tenth of the view's strokes' time.)
struct EdgeCrossing {
  std::uint32_t lo, hi;
  float t;
};
EdgeCrossing crossing(std::uint32_t a, std::uint32_t b, float ga, float gb) {
  // Always from the low vertex to the high one, so both faces of the edge compute the same point.
  const bool swap = a > b;
  const float g_lo = swap ? gb : ga, g_hi = swap ? ga : gb;
  return {swap ? b : a, swap ? a : b, g_lo / (g_lo - g_hi)};
}

ContourPoint pick(bool first, const EdgeCrossing& a, const EdgeCrossing& b) {
  return {{first ? a.lo : b.lo, first ? a.hi : b.hi}, first ? a.t : b.t};
}

}  // namespace

bool contour_segment(std::uint32_t face, const glm::uvec3& tri, const float g[3], ContourSegment& out) {
  const unsigned positive = unsigned(g[0] > 0.0f) | unsigned(g[1] > 0.0f) << 1 | unsigned(g[2] > 0.0f) << 2;
  if (positive == 0 || positive == 7) return false;
  // The contour crosses the two edges beside the vertex that lies alone on its side. Around the face
  // (counter-clockwise about its normal) it leaves the positive region where + turns to -, and comes back
  // where - turns to +; from the second to the first keeps the positive side on the left.
  static constexpr int kAlone[8] = {0, 0, 1, 2, 2, 1, 0, 0}, kNext[3] = {1, 2, 0}, kPrevious[3] = {2, 0, 1};
  const std::uint32_t v[3] = {tri.x, tri.y, tri.z};
  const int i = kAlone[positive], next = kNext[i], previous = kPrevious[i];
  const EdgeCrossing leaving = crossing(v[i], v[next], g[i], g[next]),
                     returning = crossing(v[previous], v[i], g[previous], g[i]);
  const bool alone_positive = (positive >> i) & 1u;
  out.face = face;
  out.to = pick(alone_positive, leaving, returning);
  out.from = pick(alone_positive, returning, leaving);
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
  gather_segments(picked, kFaceBlock, count, blocks, serial, out);
}

void gather_segments(const ContourSegment* picked, std::size_t stride, const std::uint32_t* count,
                     std::size_t tasks, bool serial, std::vector<ContourSegment>& out) {
  std::vector<std::size_t> offsets(tasks + 1, 0);
  for (std::size_t k = 0; k < tasks; ++k) offsets[k + 1] = offsets[k] + count[k];
  out.resize(offsets[tasks]);
  ContourSegment* const to = out.data();
  for_each_task(tasks, serial,
                [&](std::size_t k) { std::copy_n(picked + k * stride, count[k], to + offsets[k]); });
}

}  // namespace airbrush
