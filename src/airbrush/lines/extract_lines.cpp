#include "airbrush/lines/extract_lines.h"
#include "airbrush/core/parallel.h"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "airbrush/lines/facing.h"

namespace airbrush {
namespace {

constexpr std::size_t kBlock =
    1 << 14;  // edges a task; fixed, so the split never depends on the thread count

template <class Fn>
void for_blocks(std::size_t n, std::size_t block, bool serial, Fn&& fn) {
  const std::size_t blocks = (n + block - 1) / block;
  for_each_task(blocks, serial, [&](std::size_t b) { fn(b, b * block, std::min(n, (b + 1) * block)); });
}

}  // namespace

float crease_cosine(float crease_degrees) {
  return static_cast<float>(std::cos(crease_degrees * std::numbers::pi / 180.0));
}

std::size_t FeatureLines::total() const {
  std::size_t n = 0;
  for (const auto& e : edges) n += e.size();
  return n;
}

void extract_lines(const MeshTopology& t, const View& view, const LineParams& params, FeatureLines& out,
                   LineScratch& scratch) {
  const std::size_t nf = t.face_count(), ne = t.edge_count();
  scratch.front.resize(nf);

  // Pass 1: front-facing flags (face_is_front, written out here so that the compiler vectorises it over the
  // packed normals). The loops capture by value: a byte store may alias anything, so pointers reached through
  // a by-reference capture would be reloaded on every iteration (it costs 2x here). (Packing the flags into
  // bits, to keep the edge pass's random reads in L2, measured slower here.)
  const glm::vec3* normals = t.face_normals.data();
  const float* n = nf ? &normals[0].x : nullptr;  // a mesh whose triangles all collapsed has no faces
  const float* offsets = t.face_offsets.data();
  std::uint8_t* front = scratch.front.data();
  const glm::vec3 w = view_point(view);
  const float wx = w.x, wy = w.y, wz = w.z;
  const bool ortho = view.orthographic;
  for_blocks(nf, 1 << 15, params.serial, [=](std::size_t, std::size_t b, std::size_t e) {
    if (ortho) {
      for (std::size_t f = b; f < e; ++f)
        front[f] = n[3 * f] * wx + n[3 * f + 1] * wy + n[3 * f + 2] * wz > 0.0f;
    } else {
      for (std::size_t f = b; f < e; ++f)
        front[f] = n[3 * f] * wx + n[3 * f + 1] * wy + n[3 * f + 2] * wz > offsets[f];
    }
  });

  // Pass 2: classify each edge, a fixed block of edges a task; each task keeps the few edges it picks.
  const float crease_cos = crease_cosine(params.crease_degrees);
  const glm::uvec2* faces = t.edge_faces.data();
  const float* cos_angle = t.edge_cos_angle.data();
  const std::uint8_t* convex = t.edge_convex.data();
  const glm::vec3 light = params.light;
  const std::size_t blocks = (ne + kBlock - 1) / kBlock;
  scratch.capacity.resize(blocks + 1);
  for (std::size_t b = 0; b <= blocks; ++b) scratch.capacity[b] = std::min(ne, b * kBlock);
  scratch.selection.run(scratch.capacity, params.serial, [=](std::size_t blk, std::uint32_t*& out_edge) {
    const std::size_t b = blk * kBlock, e = std::min(ne, b + kBlock);
    for (std::size_t i = b; i < e; ++i) {
      const glm::uvec2 f = faces[i];
      if (f.y >= kNonmanifoldEdge) {
        *out_edge++ =
            EdgeSelection::pack(i, f.y == kBoundaryEdge ? LineKind::boundary : LineKind::nonmanifold);
        continue;
      }
      const std::uint8_t fa = front[f.x], fb = front[f.y];
      if (fa != fb) {
        const bool warm = silhouette_is_warm(normals[f.x], normals[f.y], light);
        *out_edge++ = EdgeSelection::pack(i, warm ? LineKind::contour_warm : LineKind::contour_cool);
      } else if (fa & (cos_angle[i] <= crease_cos)) {
        *out_edge++ = EdgeSelection::pack(i, convex[i] ? LineKind::ridge : LineKind::valley);
      }
    }
  });
  // Pass 3: each kind's edges in edge order.
  scratch.selection.gather(t.edge_vertices.data(), EdgeSelection::kAllKinds, params.serial, out);
}

FeatureLines extract_lines(const MeshTopology& topology, const View& view, const LineParams& params) {
  FeatureLines out;
  LineScratch scratch;
  extract_lines(topology, view, params, out, scratch);
  return out;
}

}  // namespace airbrush
