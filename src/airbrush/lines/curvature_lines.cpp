#include "airbrush/lines/curvature_lines.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "airbrush/core/parallel.h"
#include "airbrush/lines/facing.h"

namespace airbrush {
namespace {

constexpr std::size_t kFaceBlock = 1 << 13;

// The unit vector from p towards the viewer.
glm::vec3 towards_viewer(const View& view, const glm::vec3& p) {
  const glm::vec3 d = view.orthographic ? -view.view_dir : view.eye - p;
  const float len = glm::length(d);
  return len > 0.0f ? d / len : glm::vec3(0.0f, 0.0f, 1.0f);
}

// The strength at the point `p` of segment end on edge (a, b): linear along the edge.
float along(const ContourPoint& p, const std::vector<float>& value) {
  return value[p.edge.x] + (value[p.edge.y] - value[p.edge.x]) * p.t;
}

// Runs `face_segment(f, segment, strength_from, strength_to)` over every face in blocks, in parallel, and
// collects what it keeps in face order.
template <class FaceSegment>
void collect(std::size_t faces, std::vector<FadedSegment>& out, FaceSegment&& face_segment) {
  const std::size_t blocks = (faces + kFaceBlock - 1) / kFaceBlock;
  std::vector<std::vector<FadedSegment>> per_block(blocks);
  parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    for (std::size_t f = b * kFaceBlock; f < std::min(faces, (b + 1) * kFaceBlock); ++f) {
      FadedSegment s;
      if (face_segment(static_cast<std::uint32_t>(f), s)) per_block[b].push_back(s);
    }
  });
  out.clear();
  for (const auto& block : per_block) out.insert(out.end(), block.begin(), block.end());
}

}  // namespace

void extract_suggestive_contours(const MeshTopology& t, const MeshCurvature& c, const View& view,
                                 float threshold, float radius, std::vector<FadedSegment>& out) {
  const std::size_t nv = t.vertex_count();
  // Per vertex: kr (scaled by sin^2 of the view's angle to the normal, which keeps its zeros), n . v, and
  // the strength D_w kr / (n . v) in units of the bounding radius.
  std::vector<float> kr(nv), ndotv(nv), strength(nv);
  parallel_for_ranges(std::size_t{0}, nv, 1 << 14, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const glm::vec3 n = t.vertex_normals[i], v = towards_viewer(view, t.positions[i]);
      const float nd = glm::dot(n, v);
      const glm::vec3 w = v - nd * n;  // the view direction in the tangent plane, |w| = sin(angle)
      const float u1 = glm::dot(w, c.dir1[i]), u2 = glm::dot(w, c.dir2[i]);
      const float uu = u1 * u1, vv = u2 * u2, w2 = uu + vv;
      ndotv[i] = nd;
      kr[i] = c.k1[i] * uu + c.k2[i] * vv;
      if (!(w2 > 1e-12f) || !(nd > 0.0f)) {
        strength[i] = 0.0f;
        continue;
      }
      const glm::vec4 d = c.dcurv[i];
      // D_w of the normal curvature along w: the derivative tensor applied to w three times, over |w|^2,
      // less the change of the direction itself (twice n . v times the geodesic torsion squared).
      const float cwww = uu * (u1 * d.x + 3.0f * u2 * d.y) + vv * (3.0f * u1 * d.z + u2 * d.w);
      const float torsion = (c.k2[i] - c.k1[i]) * u1 * u2 / w2;
      const float dwkr = cwww / w2 - 2.0f * nd * torsion * torsion;
      strength[i] = dwkr / nd * radius * radius;
    }
  });
  collect(t.face_count(), out, [&](std::uint32_t f, FadedSegment& s) {
    const glm::uvec3 tri = t.triangles[f];
    if (!(ndotv[tri.x] > 0.0f && ndotv[tri.y] > 0.0f && ndotv[tri.z] > 0.0f)) return false;
    const float g[3] = {kr[tri.x], kr[tri.y], kr[tri.z]};
    if (!contour_segment(f, tri, g, s.segment)) return false;
    s.strength_from = along(s.segment.from, strength);
    s.strength_to = along(s.segment.to, strength);
    return s.strength_from >= threshold && s.strength_to >= threshold;
  });
}

void extract_curvature_lines(const MeshTopology& t, const MeshCurvature& c, const View& view, bool ridges,
                             float threshold, float radius, std::vector<FadedSegment>& out) {
  const std::size_t nv = t.vertex_count();
  // Per vertex: the curvature of interest (ridges: k1; valleys: -k2, so that both look for a maximum), its
  // derivative along its own direction, and whether it dominates the other.
  std::vector<float> derivative(nv), strength(nv);
  parallel_for_ranges(std::size_t{0}, nv, 1 << 14, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const float kk = ridges ? c.k1[i] : -c.k2[i], other = ridges ? c.k2[i] : c.k1[i];
      derivative[i] = ridges ? c.dcurv[i].x : -c.dcurv[i].w;
      strength[i] = kk > std::abs(other) ? kk * radius : 0.0f;
    }
  });
  const std::vector<glm::vec3>& dir = ridges ? c.dir1 : c.dir2;
  collect(t.face_count(), out, [&](std::uint32_t f, FadedSegment& s) {
    const glm::uvec3 tri = t.triangles[f];
    const glm::vec3 p0 = t.positions[tri.x];
    if (!face_is_front(t.face_normals[f], t.face_offsets[f], view_point(view), view.orthographic))
      return false;
    // Principal directions have no sign: orient the corners' directions like the first corner's, and their
    // derivatives (odd in the direction) with them.
    float e[3];
    glm::vec3 d[3];
    for (int k3 = 0; k3 < 3; ++k3) {
      d[k3] = dir[tri[k3]];
      e[k3] = derivative[tri[k3]];
      if (k3 > 0 && glm::dot(d[k3], d[0]) < 0.0f) d[k3] = -d[k3], e[k3] = -e[k3];
    }
    if (!contour_segment(f, tri, e, s.segment)) return false;
    // A maximum: the derivative falls from + to - along the direction. Its gradient in the face's plane.
    const glm::vec3 p1 = t.positions[tri.y], p2 = t.positions[tri.z];
    const glm::vec3 n = t.face_normals[f];
    const float area2 = glm::dot(glm::cross(p1 - p0, p2 - p0), n);
    if (!(std::abs(area2) > 0.0f)) return false;
    const glm::vec3 grad =
        (e[0] * glm::cross(n, p2 - p1) + e[1] * glm::cross(n, p0 - p2) + e[2] * glm::cross(n, p1 - p0)) /
        area2;
    if (glm::dot(grad, d[0] + d[1] + d[2]) >= 0.0f) return false;
    s.strength_from = along(s.segment.from, strength);
    s.strength_to = along(s.segment.to, strength);
    return s.strength_from >= threshold && s.strength_to >= threshold;
  });
}

}  // namespace airbrush
