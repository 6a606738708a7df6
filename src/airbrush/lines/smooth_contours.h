// Smooth contours (Hertzmann and Zorin 2000): the zero set of g = dot(n_v, eye - p_v) over the angle-weighted
// vertex normals (orthographic: dot(n_v, -view_dir)), linear inside each face. One segment per face where g
// changes sign, its ends on the face's edges, so segments of neighbouring faces meet exactly.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "airbrush/geometry/topology.h"
#include "airbrush/lines/view.h"

namespace airbrush {

/// A point on the edge (low, high) of welded vertex indices: mix(p[low], p[high], t), t in [0, 1].
struct ContourPoint {
  glm::uvec2 edge{0, 0};
  float t = 0.0f;
  bool operator==(const ContourPoint&) const = default;
};

/// The contour's piece inside one face: from `from` to `to`, oriented so that, seen along the face's normal,
/// the side where g > 0 lies on the left; so the segments of a loop run head to tail.
struct ContourSegment {
  std::uint32_t face = 0;
  ContourPoint from, to;
  bool operator==(const ContourSegment&) const = default;
};

/// Scratch buffers reused across calls.
struct ContourScratch {
  std::vector<float> g;                 ///< per vertex
  std::vector<std::uint64_t> positive;  ///< per vertex, a bit: g > 0
  std::vector<std::size_t> capacity;
  std::vector<ContourSegment> picked;
  std::vector<std::uint32_t> count;
};

/// The smooth contour of `view`, by brute force over every face, in face order. A vertex with g > 0 counts as
/// positive, any other as negative. Parallel unless `serial`; the result does not depend on the thread count.
void extract_contours(const MeshTopology& topology, const View& view, std::vector<ContourSegment>& out,
                      ContourScratch& scratch, bool serial = false);

/// g at every vertex of `topology` for `view` into scratch.g, and its signs, a bit each (set where g > 0),
/// into scratch.positive. Parallel unless `serial`.
void contour_values(const MeshTopology& topology, const View& view, ContourScratch& scratch,
                    bool serial = false);

/// Gathers what `tasks` tasks of a face pass left in `picked` (task k: count[k] segments from
/// picked + k * stride) into `out`, in task order; the copies run in parallel unless `serial`.
void gather_segments(const ContourSegment* picked, std::size_t stride, const std::uint32_t* count,
                     std::size_t tasks, bool serial, std::vector<ContourSegment>& out);

/// The point `p` stands for.
glm::vec3 contour_position(const MeshTopology& topology, const ContourPoint& p);

/// The segment of a face whose vertices `tri` have contour values g[0..2], if g changes sign across it.
/// Shared by every search, so all of them place each point with the same float operations.
bool contour_segment(std::uint32_t face, const glm::uvec3& tri, const float g[3], ContourSegment& out);

/// The face pass of every brute-force search, in two steps. First the faces of [first, last) whose vertices'
/// signs in `positive` (from contour_values) differ, three bits a face: their numbers go into the `face`
/// of `out`, `out + 1`, ...; returns the end of what was kept. `out` must have room for last - first.
inline ContourSegment* contour_crossed_faces(const glm::uvec3* triangles, std::size_t first, std::size_t last,
                                             const std::uint64_t* positive, ContourSegment* out) {
  auto bit = [positive](std::uint32_t v) { return (positive[v >> 6] >> (v & 63)) & 1u; };
  // Written at every face and kept at the crossed ones, without a branch: one face in several is crossed,
  // as good as at random, and a mispredicted branch costs more than the store (which stays inside what
  // the faces before it may fill).
  for (std::size_t f = first; f < last; ++f) {
    const glm::uvec3 tri = triangles[f];
    const std::uint64_t signs = bit(tri.x) + bit(tri.y) + bit(tri.z);
    out->face = static_cast<std::uint32_t>(f);
    out += signs - 1 < 2;  // 1 or 2 of the 3 positive
  }
  return out;
}

/// Then their segments, in place over [begin, end) from contour_crossed_faces, reading g (from
/// contour_values) where each was crossed, a few faces ahead of its use; returns the end of the segments.
inline ContourSegment* contour_segments_of_crossed(const glm::uvec3* triangles, const float* g,
                                                   ContourSegment* begin, ContourSegment* end) {
  constexpr std::ptrdiff_t kAhead = 8;
  ContourSegment* out = begin;
  for (ContourSegment* s = begin; s < end; ++s) {
    if (end - s > kAhead)
      for (std::uint32_t v :
           {triangles[s[kAhead].face].x, triangles[s[kAhead].face].y, triangles[s[kAhead].face].z})
        __builtin_prefetch(g + v);
    const std::uint32_t face = s->face;
    const glm::uvec3 tri = triangles[face];
    const float gf[3] = {g[tri.x], g[tri.y], g[tri.z]};
    out += contour_segment(face, tri, gf, *out);
  }
  return out;
}

}  // namespace airbrush
