#include "airbrush/lines/extract_lines.h"

#include <tbb/parallel_for.h>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace airbrush {
namespace {

constexpr std::size_t kBlock =
    1 << 14;  // edges a task; fixed, so the split never depends on the thread count
constexpr std::uint8_t kNone = 0xFF;

template <class Fn>
void for_blocks(std::size_t n, std::size_t block, bool serial, Fn&& fn) {
  const std::size_t blocks = (n + block - 1) / block;
  auto run = [&](std::size_t b) { fn(b, b * block, std::min(n, (b + 1) * block)); };
  if (serial) {
    for (std::size_t b = 0; b < blocks; ++b) run(b);
  } else {
    tbb::parallel_for(std::size_t{0}, blocks, run);
  }
}

}  // namespace

std::string_view line_kind_name(LineKind kind) {
  static constexpr std::string_view names[] = {"silhouette_warm", "silhouette_cool", "boundary",
                                               "nonmanifold",     "ridge",           "valley"};
  return names[static_cast<std::size_t>(kind)];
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
  scratch.kind.resize(ne);
  const std::size_t blocks = (ne + kBlock - 1) / kBlock;
  scratch.block_counts.assign(blocks * kLineKindCount, 0);

  // Pass 1: front-facing flags. dot(n, eye - p) = dot(n, eye) - offset for any point p of the face's plane.
  const glm::vec3* normals = t.face_normals.data();
  const float* offsets = t.face_offsets.data();
  std::uint8_t* front = scratch.front.data();
  if (view.orthographic) {
    const glm::vec3 toward = -view.view_dir;
    for_blocks(nf, 1 << 15, params.serial, [&](std::size_t, std::size_t b, std::size_t e) {
      for (std::size_t f = b; f < e; ++f) front[f] = glm::dot(normals[f], toward) > 0.0f;
    });
  } else {
    const glm::vec3 eye = view.eye;
    for_blocks(nf, 1 << 15, params.serial, [&](std::size_t, std::size_t b, std::size_t e) {
      for (std::size_t f = b; f < e; ++f) front[f] = glm::dot(normals[f], eye) > offsets[f];
    });
  }

  // Pass 2: classify each edge and count kinds per block.
  const float crease_cos = static_cast<float>(std::cos(params.crease_degrees * std::numbers::pi / 180.0));
  const glm::uvec2* faces = t.edge_faces.data();
  const float* cos_angle = t.edge_cos_angle.data();
  const std::uint8_t* convex = t.edge_convex.data();
  std::uint8_t* kind = scratch.kind.data();
  const glm::vec3 light = params.light;
  for_blocks(ne, kBlock, params.serial, [&](std::size_t blk, std::size_t b, std::size_t e) {
    std::uint32_t counts[kLineKindCount] = {};
    for (std::size_t i = b; i < e; ++i) {
      const glm::uvec2 f = faces[i];
      std::uint8_t k = kNone;
      if (f.y == kBoundaryEdge) {
        k = static_cast<std::uint8_t>(LineKind::boundary);
      } else if (f.y == kNonmanifoldEdge) {
        k = static_cast<std::uint8_t>(LineKind::nonmanifold);
      } else {
        const std::uint8_t fa = front[f.x], fb = front[f.y];
        if (fa != fb) {
          const bool warm = glm::dot(normals[f.x] + normals[f.y], light) > 0.0f;
          k = static_cast<std::uint8_t>(warm ? LineKind::silhouette_warm : LineKind::silhouette_cool);
        } else if (fa && cos_angle[i] <= crease_cos) {
          k = static_cast<std::uint8_t>(convex[i] ? LineKind::ridge : LineKind::valley);
        }
      }
      kind[i] = k;
      if (k != kNone) ++counts[k];
    }
    for (std::size_t k = 0; k < kLineKindCount; ++k)
      scratch.block_counts[blk * kLineKindCount + k] = counts[k];
  });

  // Pass 3: block offsets per kind (an exclusive scan), then scatter the vertex pairs in edge order.
  std::array<std::size_t, kLineKindCount> totals{};
  for (std::size_t blk = 0; blk < blocks; ++blk)
    for (std::size_t k = 0; k < kLineKindCount; ++k) {
      auto& c = scratch.block_counts[blk * kLineKindCount + k];
      const std::uint32_t n = c;
      c = static_cast<std::uint32_t>(totals[k]);
      totals[k] += n;
    }
  for (std::size_t k = 0; k < kLineKindCount; ++k) out.edges[k].resize(totals[k]);
  const glm::uvec2* verts = t.edge_vertices.data();
  for_blocks(ne, kBlock, params.serial, [&](std::size_t blk, std::size_t b, std::size_t e) {
    std::size_t cursor[kLineKindCount];
    for (std::size_t k = 0; k < kLineKindCount; ++k)
      cursor[k] = scratch.block_counts[blk * kLineKindCount + k];
    for (std::size_t i = b; i < e; ++i) {
      const std::uint8_t k = kind[i];
      if (k != kNone) out.edges[k][cursor[k]++] = verts[i];
    }
  });
}

FeatureLines extract_lines(const MeshTopology& topology, const View& view, const LineParams& params) {
  FeatureLines out;
  LineScratch scratch;
  extract_lines(topology, view, params, out, scratch);
  return out;
}

}  // namespace airbrush
