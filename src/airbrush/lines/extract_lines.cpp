#include "airbrush/lines/extract_lines.h"

#include <tbb/parallel_for.h>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace airbrush {
namespace {

constexpr std::size_t kBlock =
    1 << 14;  // edges a task; fixed, so the split never depends on the thread count
// A selected edge is packed as its id in the low 29 bits and its kind in the top 3.
constexpr std::uint32_t kKindShift = 29;
constexpr std::uint32_t kEdgeMask = (1u << kKindShift) - 1;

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
  const std::size_t blocks = (ne + kBlock - 1) / kBlock;
  scratch.block_counts.assign(blocks * kLineKindCount, 0);

  // Pass 1: front-facing flags. dot(n, eye - p) = dot(n, eye) - offset for any point p of the face's plane.
  // The loops capture by value: a byte store may alias anything, so pointers reached through a by-reference
  // capture would be reloaded on every iteration (it costs 2x here).
  // Plain float arithmetic over the packed normals lets the compiler vectorise the loop. (Packing the flags
  // into bits, to keep the edge pass's random reads in L2, measured slower here.)
  const glm::vec3* normals = t.face_normals.data();
  const float* n = &t.face_normals[0].x;
  const float* offsets = t.face_offsets.data();
  scratch.front.resize(nf);
  std::uint8_t* front = scratch.front.data();
  const glm::vec3 w = view.orthographic ? -view.view_dir : view.eye;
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

  // Pass 2: classify each edge. Each block keeps the few edges it selects (edge id, kind in the top bits), so
  // nothing is written for the many edges that are not drawn.
  const float crease_cos = static_cast<float>(std::cos(params.crease_degrees * std::numbers::pi / 180.0));
  const glm::uvec2* faces = t.edge_faces.data();
  const float* cos_angle = t.edge_cos_angle.data();
  const std::uint8_t* convex = t.edge_convex.data();
  const glm::vec3 light = params.light;
  // Room for every edge of a block, allocated once: the loop then writes through a bare pointer, which the
  // compiler keeps in a register (push_back would reload the vector's end on every store).
  scratch.selected.resize(blocks * kBlock);
  scratch.selected_count.resize(blocks);
  std::uint32_t* selected_all = scratch.selected.data();
  std::uint32_t* selected_count = scratch.selected_count.data();
  std::uint32_t* block_counts = scratch.block_counts.data();
  for_blocks(ne, kBlock, params.serial, [=](std::size_t blk, std::size_t b, std::size_t e) {
    std::uint32_t* const first = selected_all + blk * kBlock;
    std::uint32_t* out_edge = first;
    auto select = [&](std::size_t edge, LineKind k) {
      *out_edge++ = static_cast<std::uint32_t>(edge) | (static_cast<std::uint32_t>(k) << kKindShift);
    };
    for (std::size_t i = b; i < e; ++i) {
      const glm::uvec2 f = faces[i];
      if (f.y >= kNonmanifoldEdge) {
        select(i, f.y == kBoundaryEdge ? LineKind::boundary : LineKind::nonmanifold);
        continue;
      }
      const std::uint8_t fa = front[f.x], fb = front[f.y];
      if (fa != fb) {
        const bool warm = glm::dot(normals[f.x] + normals[f.y], light) > 0.0f;
        select(i, warm ? LineKind::silhouette_warm : LineKind::silhouette_cool);
      } else if (fa & (cos_angle[i] <= crease_cos)) {
        select(i, convex[i] ? LineKind::ridge : LineKind::valley);
      }
    }
    std::uint32_t counts[kLineKindCount] = {};
    for (const std::uint32_t* p = first; p != out_edge; ++p) ++counts[*p >> kKindShift];
    selected_count[blk] = static_cast<std::uint32_t>(out_edge - first);
    for (std::size_t k = 0; k < kLineKindCount; ++k) block_counts[blk * kLineKindCount + k] = counts[k];
  });

  // Pass 3: block offsets per kind (an exclusive scan), then each block writes its edges in edge order.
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
  auto scatter = [&](std::size_t blk) {
    std::size_t cursor[kLineKindCount];
    for (std::size_t k = 0; k < kLineKindCount; ++k)
      cursor[k] = scratch.block_counts[blk * kLineKindCount + k];
    const std::uint32_t* first = scratch.selected.data() + blk * kBlock;
    for (const std::uint32_t* p = first; p != first + scratch.selected_count[blk]; ++p) {
      const std::uint32_t packed = *p;
      const std::uint32_t k = packed >> kKindShift;
      out.edges[k][cursor[k]++] = verts[packed & kEdgeMask];
    }
  };
  if (params.serial) {
    for (std::size_t blk = 0; blk < blocks; ++blk) scatter(blk);
  } else {
    tbb::parallel_for(std::size_t{0}, blocks, scatter);
  }
}

FeatureLines extract_lines(const MeshTopology& topology, const View& view, const LineParams& params) {
  FeatureLines out;
  LineScratch scratch;
  extract_lines(topology, view, params, out, scratch);
  return out;
}

}  // namespace airbrush
