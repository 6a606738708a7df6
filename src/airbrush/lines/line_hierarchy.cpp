#include "airbrush/lines/line_hierarchy.h"
#include "airbrush/core/parallel.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>

#include <glm/geometric.hpp>

#include "airbrush/core/float4.h"
#include "airbrush/lines/facing.h"

namespace airbrush {
namespace {

constexpr std::size_t kCandidatesPerTask = 1 << 12;
constexpr float kMargin = 1e-5f;  // relative: float rounding is about 1e-7

std::uint64_t next_geometry_version() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

/// Accumulates the items (normal, offset) and the points of one cluster, in two passes: the first finds the
/// mean normal and the box, the second the ball's radius and the anchor's offsets.
class BoundsBuilder {
 public:
  void point(const glm::vec3& p) {
    lo_ = glm::min(lo_, p);
    hi_ = glm::max(hi_, p);
  }
  void first(const glm::vec3& n) {
    sum_ += n;
    ++count_;
  }
  void finish_first() {
    b_.axis = count_ > 0 ? sum_ / static_cast<float>(count_) : glm::vec3(0.0f);
    b_.anchor = count_ > 0 ? 0.5f * (lo_ + hi_) : glm::vec3(0.0f);
    radius_ = count_ > 0 ? 0.5f * glm::length(hi_ - lo_) : 0.0f;
  }
  void second(const glm::vec3& n, float offset) {
    rho_ = std::max(rho_, glm::length(n - b_.axis));
    const float h = glm::dot(n, b_.anchor) - offset;
    h_lo_ = std::min(h_lo_, h);
    h_hi_ = std::max(h_hi_, h);
    max_offset_ = std::max(max_offset_, std::abs(offset));
  }
  FacingBounds finish() {
    if (count_ == 0) {  // nothing to bound: never visited (it holds no item)
      b_.rho = 0.0f;
      b_.h_lo = b_.h_hi = -1.0f;
      b_.scale = 0.0f;
      return b_;
    }
    b_.scale = glm::length(b_.anchor) + radius_ + max_offset_;
    const float pad = 1e-6f * b_.scale;
    b_.rho = rho_ * (1.0f + 1e-6f) + 1e-7f;
    b_.h_lo = h_lo_ - pad;
    b_.h_hi = h_hi_ + pad;
    return b_;
  }

 private:
  FacingBounds b_;
  glm::vec3 sum_{0.0f}, lo_{std::numeric_limits<float>::max()}, hi_{-std::numeric_limits<float>::max()};
  std::size_t count_ = 0;
  float radius_ = 0.0f, rho_ = 0.0f, max_offset_ = 0.0f;
  float h_lo_ = std::numeric_limits<float>::max(), h_hi_ = -std::numeric_limits<float>::max();
};

/// Bounds over the faces of the manifold edges in [first, last).
FacingBounds edge_run_bounds(const MeshTopology& t, std::size_t first, std::size_t last) {
  BoundsBuilder b;
  auto for_faces = [&](auto&& fn) {
    for (std::size_t e = first; e < last; ++e) {
      const glm::uvec2 f = t.edge_faces[e];
      if (f.y >= kNonmanifoldEdge) continue;
      fn(f.x);
      fn(f.y);
    }
  };
  for_faces([&](std::uint32_t f) {
    b.first(t.face_normals[f]);
    for (int k = 0; k < 3; ++k) b.point(t.positions[t.triangles[f][k]]);
  });
  b.finish_first();
  for_faces([&](std::uint32_t f) { b.second(t.face_normals[f], t.face_offsets[f]); });
  return b.finish();
}

/// Bounds over the vertices of the faces in [first, last), for g = dot(n_v, w) - dot(n_v, p_v).
FacingBounds face_run_bounds(const MeshTopology& t, std::size_t first, std::size_t last) {
  BoundsBuilder b;
  for (std::size_t f = first; f < last; ++f)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = t.triangles[f][k];
      b.first(t.vertex_normals[v]);
      b.point(t.positions[v]);
    }
  b.finish_first();
  for (std::size_t f = first; f < last; ++f)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = t.triangles[f][k];
      b.second(t.vertex_normals[v], glm::dot(t.vertex_normals[v], t.positions[v]));
    }
  return b.finish();
}

}  // namespace

void RunTree::Block::set(std::size_t lane, const FacingBounds& f) {
  ax[lane] = f.axis.x, ay[lane] = f.axis.y, az[lane] = f.axis.z;
  cx[lane] = f.anchor.x, cy[lane] = f.anchor.y, cz[lane] = f.anchor.z;
  rho[lane] = f.rho, h_lo[lane] = f.h_lo, h_hi[lane] = f.h_hi, scale[lane] = f.scale;
}

FacingBounds RunTree::Block::get(std::size_t lane) const {
  return {{cx[lane], cy[lane], cz[lane]},
          rho[lane],
          {ax[lane], ay[lane], az[lane]},
          h_lo[lane],
          h_hi[lane],
          scale[lane]};
}

FacingBounds RunTree::merge(const Block& children, std::size_t count) {
  // Every child's normals lie within rho_i of a_i, so within |a_i - a| + rho_i of the mean axis a. Moving a
  // child's anchor by d = c - c_i moves each h_j by dot(n_j, d), within rho_i |d| of dot(a_i, d).
  FacingBounds out;
  if (count == 0) return FacingBounds{{0, 0, 0}, 0, {0, 0, 0}, -1, -1, 0};
  for (std::size_t i = 0; i < count; ++i) {
    out.axis += children.get(i).axis;
    out.anchor += children.get(i).anchor;
  }
  out.axis /= static_cast<float>(count);
  out.anchor /= static_cast<float>(count);
  out.h_lo = std::numeric_limits<float>::max();
  out.h_hi = -std::numeric_limits<float>::max();
  float reach = 0.0f;
  for (std::size_t i = 0; i < count; ++i) {
    const FacingBounds c = children.get(i);
    const glm::vec3 d = out.anchor - c.anchor;
    const float shift = glm::dot(c.axis, d), spread = c.rho * glm::length(d);
    out.rho = std::max(out.rho, glm::length(c.axis - out.axis) + c.rho);
    out.h_lo = std::min(out.h_lo, c.h_lo + shift - spread);
    out.h_hi = std::max(out.h_hi, c.h_hi + shift + spread);
    out.scale = std::max(out.scale, c.scale);
    reach = std::max(reach, glm::length(d));
  }
  out.scale += reach;
  const float pad = 1e-6f * out.scale;  // the merge's own rounding
  out.rho = out.rho * (1.0f + 1e-6f) + 1e-7f;
  out.h_lo -= pad;
  out.h_hi += pad;
  return out;
}

template <class Bounds>
void RunTree::fill(std::size_t items, Bounds&& bounds, bool merge_up) {
  items_ = items;
  std::size_t per = kLeaf;
  for (std::size_t level = 0; level < kLevels; ++level, per *= kFanout) {
    const std::size_t nodes = std::max<std::size_t>(1, (items + per - 1) / per);
    counts_[level] = nodes;
    std::vector<Block>& out = levels_[level];
    out.resize((nodes + kFanout - 1) / kFanout);
    parallel_for(std::size_t{0}, out.size(), [&](std::size_t b) {
      for (std::size_t lane = 0; lane < kFanout; ++lane) {
        const std::size_t i = b * kFanout + lane;
        FacingBounds f;
        if (i >= nodes)
          f = FacingBounds{};
        else if (level > 0 && merge_up)
          f = merge(levels_[level - 1][i], std::min(kFanout, counts_[level - 1] - i * kFanout));
        else
          f = bounds(i * per, std::min(items, (i + 1) * per));
        out[b].set(lane, f);
      }
    });
  }
}

unsigned RunTree::visit_mask(std::size_t level, std::size_t block, const glm::vec3& w, float w_length,
                             bool ortho) const {
  // For v = w - c (orthographic: v = w, no anchor terms), a node is all back-facing when
  // m + h_hi + rho |v| < -tol and all front-facing when m + h_lo - rho |v| > tol, m = dot(a, v); compared
  // squared, so no square root: rho |v| < X  <=>  X > 0 and rho^2 |v|^2 < X^2. A NaN or an overflow fails
  // every comparison, and so visits.
  const Block& b = levels_[level][block];
  const float4 wx = {w.x, w.x, w.x, w.x}, wy = {w.y, w.y, w.y, w.y}, wz = {w.z, w.z, w.z, w.z};
  const float4 zero = {0, 0, 0, 0};
  unsigned mask = 0;
  for (int half = 0; half < 2; ++half) {
    auto load = [&](const float* column) {
      float4 r;
      std::memcpy(&r, column + 4 * half, sizeof r);
      return r;
    };
    const float4 vx = ortho ? wx : wx - load(b.cx), vy = ortho ? wy : wy - load(b.cy),
                 vz = ortho ? wz : wz - load(b.cz);
    const float4 m = load(b.ax) * vx + load(b.ay) * vy + load(b.az) * vz;
    const float4 rho = load(b.rho);
    const float4 r2 = rho * rho * (vx * vx + vy * vy + vz * vz);
    const float4 tol = kMargin * (w_length + load(b.scale));
    const float4 x = ortho ? -tol - m : -tol - m - load(b.h_hi);
    const float4 y = ortho ? m - tol : m + load(b.h_lo) - tol;
    const auto uniform = ((x > zero) & (r2 < x * x)) | ((y > zero) & (r2 < y * y));
    for (int lane = 0; lane < 4; ++lane)
      if (!uniform[lane]) mask |= 1u << (4 * half + lane);
  }
  const std::size_t first = block * kFanout, count = counts_[level];
  const std::size_t valid = count > first ? std::min<std::size_t>(kFanout, count - first) : 0;
  return mask & ((1u << valid) - 1);
}

std::size_t RunTree::memory_bytes() const {
  std::size_t n = 0;
  for (const auto& level : levels_) n += level.capacity() * sizeof(Block);
  return n;
}

LineHierarchy::LineHierarchy(const MeshTopology& t, bool always)
    : edge_count_(t.edge_count()),
      face_count_(t.face_count()),
      always_(always),
      adjacency_(airbrush::face_adjacency(t)) {
  for (std::size_t e = 0; e < edge_count_; ++e) {
    if (t.edge_faces[e].y == kBoundaryEdge) boundary_.push_back(t.edge_vertices[e]);
    if (t.edge_faces[e].y == kNonmanifoldEdge) nonmanifold_.push_back(t.edge_vertices[e]);
  }
  constexpr std::size_t kLeaf = RunTree::kLeaf;
  const std::size_t leaves = std::max<std::size_t>(1, (edge_count_ + kLeaf - 1) / kLeaf);
  edge_leaf_faces_.resize(leaves);
  parallel_for(std::size_t{0}, leaves, [&](std::size_t l) {
    std::uint32_t faces[2 * kLeaf];
    std::size_t n = 0;
    for (std::size_t e = l * kLeaf; e < std::min(edge_count_, (l + 1) * kLeaf); ++e) {
      const glm::uvec2 f = t.edge_faces[e];
      if (f.y >= kNonmanifoldEdge) continue;
      faces[n++] = f.x;
      faces[n++] = f.y;
    }
    std::sort(faces, faces + n);
    edge_leaf_faces_[l] = static_cast<std::uint16_t>(std::unique(faces, faces + n) - faces);
  });
  edge_leaf_faces_total_ = 0;
  for (const std::uint16_t n : edge_leaf_faces_) edge_leaf_faces_total_ += n;
  bound(t, false);
}

void LineHierarchy::refit(const MeshTopology& t) {
  bound(t, true);
}

void LineHierarchy::bound(const MeshTopology& t, bool merge) {
  const auto edges = [&](std::size_t a, std::size_t b) { return edge_run_bounds(t, a, b); };
  const auto faces = [&](std::size_t a, std::size_t b) { return face_run_bounds(t, a, b); };
  edges_.fill(edge_count_, edges, merge);
  faces_.fill(face_count_, faces, merge);
  geometry_version_ = next_geometry_version();
  probe(t);
}

void LineHierarchy::probe(const MeshTopology& t) {
  const Bounds b = compute_bounds(t.positions);
  const float r = 0.5f * glm::length(b.max - b.min);
  std::vector<double> edge_fractions, face_fractions;
  for (const glm::vec3 axis : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)})
    for (const float sign : {1.0f, -1.0f}) {
      const glm::vec3 eye = b.center() + 2.5f * r * sign * axis;
      std::size_t edge_faces = 0, faces = 0;
      for (std::size_t top = 0; top < edges_.top_blocks(); ++top)
        edges_.visit(top, eye, false, [&](std::size_t, std::size_t, std::size_t leaf) {
          edge_faces += edge_leaf_faces_[leaf];
        });
      for (std::size_t top = 0; top < faces_.top_blocks(); ++top)
        faces_.visit(top, eye, false,
                     [&](std::size_t first, std::size_t last, std::size_t) { faces += last - first; });
      edge_fractions.push_back(
          edge_leaf_faces_total_ ? static_cast<double>(edge_faces) / edge_leaf_faces_total_ : 0.0);
      face_fractions.push_back(face_count_ ? static_cast<double>(faces) / face_count_ : 0.0);
    }
  std::sort(edge_fractions.begin(), edge_fractions.end());
  std::sort(face_fractions.begin(), face_fractions.end());
  probe_edges_ = 0.5 * (edge_fractions[2] + edge_fractions[3]);
  probe_faces_ = 0.5 * (face_fractions[2] + face_fractions[3]);
}

std::size_t LineHierarchy::memory_bytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return sizeof(*this) + edges_.memory_bytes() + faces_.memory_bytes() + bytes(edge_leaf_faces_) +
         bytes(boundary_) + bytes(nonmanifold_) + adjacency_.memory_bytes();
}

void LineHierarchy::extract(const MeshTopology& t, const View& view, const LineParams& params,
                            FeatureLines& out, HierarchyScratch& scratch, SearchStats* stats) const {
  if (!always_ && probe_edges_ > kWorthwhile) {
    extract_lines(t, view, params, out, scratch.brute);
    if (stats) stats->faces_visited = 1.0, stats->brute_force = true;
    return;
  }
  const glm::vec3 w = view_point(view);
  const bool ortho = view.orthographic;
  const glm::vec3* normals = t.face_normals.data();
  const float* offsets = t.face_offsets.data();
  const glm::uvec2* edge_faces = t.edge_faces.data();

  // Silhouettes: the leaves under no node that is all front- or all back-facing; a top node a task.
  const std::size_t tasks = edges_.top_blocks(), edges_per_task = RunTree::items_per_top_block();
  scratch.capacity.resize(tasks + 1);
  for (std::size_t k = 0; k <= tasks; ++k) scratch.capacity[k] = std::min(edge_count_, k * edges_per_task);
  scratch.visited.assign(tasks, 0);
  const std::uint16_t* leaf_faces = edge_leaf_faces_.data();
  std::uint32_t* visited = scratch.visited.data();
  const RunTree* tree = &edges_;
  const glm::vec3 light = params.light;
  scratch.silhouettes.run(scratch.capacity, params.serial, [=](std::size_t task, std::uint32_t*& pick) {
    std::uint32_t seen = 0;
    tree->visit(task, w, ortho, [&](std::size_t first, std::size_t last, std::size_t leaf) {
      seen += leaf_faces[leaf];
      for (std::size_t e = first; e < last; ++e) {
        const glm::uvec2 f = edge_faces[e];
        if (f.y >= kNonmanifoldEdge) continue;
        const bool fa = face_is_front(normals[f.x], offsets[f.x], w, ortho);
        const bool fb = face_is_front(normals[f.y], offsets[f.y], w, ortho);
        if (fa == fb) continue;
        const bool warm = silhouette_is_warm(normals[f.x], normals[f.y], light);
        *pick++ = EdgeSelection::pack(e, warm ? LineKind::contour_warm : LineKind::contour_cool);
      }
    });
    visited[task] = seen;
  });
  constexpr unsigned kSilhouettes = (1u << static_cast<unsigned>(LineKind::contour_warm)) |
                                    (1u << static_cast<unsigned>(LineKind::contour_cool));
  scratch.silhouettes.gather(t.edge_vertices.data(), kSilhouettes, params.serial, out);

  // Creases: the view-independent candidates, found once per threshold, then the front-facing test.
  if (scratch.crease_degrees != params.crease_degrees || scratch.crease_geometry != geometry_version_) {
    const float crease_cos = crease_cosine(params.crease_degrees);
    scratch.crease_candidates.clear();
    for (std::size_t e = 0; e < edge_count_; ++e)
      if (edge_faces[e].y < kNonmanifoldEdge && t.edge_cos_angle[e] <= crease_cos)
        scratch.crease_candidates.push_back(static_cast<std::uint32_t>(e));
    scratch.crease_degrees = params.crease_degrees;
    scratch.crease_geometry = geometry_version_;
  }
  const std::size_t nc = scratch.crease_candidates.size(),
                    ctasks = (nc + kCandidatesPerTask - 1) / kCandidatesPerTask;
  scratch.capacity.resize(ctasks + 1);
  for (std::size_t k = 0; k <= ctasks; ++k) scratch.capacity[k] = std::min(nc, k * kCandidatesPerTask);
  const std::uint32_t* candidates = scratch.crease_candidates.data();
  const std::uint8_t* convex = t.edge_convex.data();
  scratch.creases.run(scratch.capacity, params.serial, [=](std::size_t task, std::uint32_t*& pick) {
    const std::size_t end = std::min(nc, (task + 1) * kCandidatesPerTask);
    for (std::size_t i = task * kCandidatesPerTask; i < end; ++i) {
      const std::uint32_t e = candidates[i];
      const glm::uvec2 f = edge_faces[e];
      if (face_is_front(normals[f.x], offsets[f.x], w, ortho) &&
          face_is_front(normals[f.y], offsets[f.y], w, ortho))
        *pick++ = EdgeSelection::pack(e, convex[e] ? LineKind::ridge : LineKind::valley);
    }
  });
  constexpr unsigned kCreases =
      (1u << static_cast<unsigned>(LineKind::ridge)) | (1u << static_cast<unsigned>(LineKind::valley));
  scratch.creases.gather(t.edge_vertices.data(), kCreases, params.serial, out);

  out[LineKind::boundary] = boundary_;
  out[LineKind::nonmanifold] = nonmanifold_;
  if (stats) {
    std::size_t seen = 0;
    for (const std::uint32_t v : scratch.visited) seen += v;
    stats->brute_force = false;
    stats->faces_visited = edge_leaf_faces_total_ ? static_cast<double>(seen) / edge_leaf_faces_total_ : 0.0;
  }
}

void LineHierarchy::extract_contours(const MeshTopology& t, const View& view,
                                     std::vector<ContourSegment>& out, HierarchyScratch& scratch, bool serial,
                                     SearchStats* stats) const {
  // Where the tree visits much of the mesh (noisy scans), g at every vertex costs less than three times a
  // face in each visited leaf: then g and its signs are found first, by brute force, and the tree only
  // spares the face pass the faces of leaves it skips.
  const bool values_first = !always_ && probe_faces_ > kWorthwhile;
  if (values_first) contour_values(t, view, scratch.brute_contour, serial);
  const std::uint64_t* positive = scratch.brute_contour.positive.data();
  const float* g = scratch.brute_contour.g.data();
  const glm::vec3 w = view_point(view);
  const bool ortho = view.orthographic;
  const std::size_t tasks = faces_.top_blocks(), faces_per_task = RunTree::items_per_top_block();
  scratch.picked.resize(std::max(face_count_, tasks * faces_per_task));
  scratch.count.resize(tasks);
  scratch.visited.assign(tasks, 0);
  ContourSegment* picked = scratch.picked.data();
  std::uint32_t* count = scratch.count.data();
  std::uint32_t* visited = scratch.visited.data();
  const RunTree* tree = &faces_;
  const glm::uvec3* tris = t.triangles.data();
  const glm::vec3* vn = t.vertex_normals.data();
  const glm::vec3* p = t.positions.data();
  auto task = [=](std::size_t k) {
    ContourSegment* const first = picked + k * faces_per_task;
    ContourSegment* o = first;
    std::uint32_t seen = 0;
    // The leaves to visit first, then their faces, each leaf's triangles asked for kLeavesAhead leaves
    // before they are read: the visited leaves are runs too short for the hardware to see them coming,
    // and the face pass waited on them most of its time.
    constexpr std::size_t kLeavesAhead = 8, kLeavesPerBatch = 32;
    ContourSegment* batch = first;
    std::uint32_t leaves[RunTree::items_per_top_block() / RunTree::kLeaf];
    std::size_t n = 0;
    tree->visit(k, w, ortho,
                [&](std::size_t, std::size_t, std::size_t leaf) { leaves[n++] = std::uint32_t(leaf); });
    for (std::size_t i = 0; i < n; ++i) {
      if (i + kLeavesAhead < n) {
        const auto [ahead_first, ahead_last] = tree->leaf_items(leaves[i + kLeavesAhead]);
        const char* const begin = reinterpret_cast<const char*>(tris + ahead_first);
        const char* const end = reinterpret_cast<const char*>(tris + ahead_last);
        for (const char* line = begin; line < end; line += 64) __builtin_prefetch(line);
        __builtin_prefetch(end - 1);
      }
      const auto [f_first, f_last] = tree->leaf_items(leaves[i]);
      seen += static_cast<std::uint32_t>(f_last - f_first);
      if (values_first) {
        o = contour_crossed_faces(tris, f_first, f_last, positive, o);
        // The segments of the crossed faces every kLeavesPerBatch leaves, while their triangles are in cache.
        if ((i + 1) % kLeavesPerBatch == 0 || i + 1 == n) {
          o = contour_segments_of_crossed(tris, g, batch, o);
          batch = o;
        }
        continue;
      }
      for (std::size_t f = f_first; f < f_last; ++f) {
        const glm::uvec3 tri = tris[f];
        const float g3[3] = {contour_value(vn[tri.x], p[tri.x], w, ortho),
                             contour_value(vn[tri.y], p[tri.y], w, ortho),
                             contour_value(vn[tri.z], p[tri.z], w, ortho)};
        o += contour_segment(static_cast<std::uint32_t>(f), tri, g3, *o);
      }
    }
    count[k] = static_cast<std::uint32_t>(o - first);
    visited[k] = seen;
  };
  for_each_task(tasks, serial, task);
  gather_segments(picked, faces_per_task, count, tasks, serial, out);
  if (stats) {
    std::size_t seen = 0;
    for (const std::uint32_t v : scratch.visited) seen += v;
    stats->contour_brute_force = values_first;
    stats->contour_faces_visited = face_count_ ? static_cast<double>(seen) / face_count_ : 0.0;
  }
}

}  // namespace airbrush
