// LineHierarchy: output-sensitive line extraction, the same results as brute force, edge for edge.
//
// Built once per mesh (after topology). Two trees of bounded clusters, each a two-level hierarchy over
// contiguous runs of the topology's own order, so visiting clusters in order yields each kind's edges (and
// the contour's faces) in increasing order with no sort:
//  - polygonal silhouettes: runs of edges (edges are sorted by their low vertex, and the vertices of large
//    meshes are in Morton order, so a run is a compact patch), bounded over the faces of their manifold
//    edges;
//  - smooth contours: runs of faces (in Morton order for large meshes), bounded over their vertices.
// Each cluster bounds the affine functions s_i(w) = dot(n_i, w) - o_i whose signs decide facing (faces:
// n_i the face normal, o_i its plane offset; vertices: n_i the vertex normal, o_i = dot(n_i, p_i)), by a ball
// of normals (centre a, radius rho: every |n_i - a| <= rho) and an anchor c (the centre of the cluster's box)
// with the range [h_lo, h_hi] of h_i = dot(n_i, c) - o_i. For v = w - c,
//     dot(a, v) + h_lo - rho |v|  <=  s_i(w)  <=  dot(a, v) + h_hi + rho |v|,
// so a cluster whose upper bound is negative is all back-facing, one whose lower bound is positive all
// front-facing, and it is skipped whole (orthographic views drop the anchor terms). For a nearly flat patch
// h_lo and h_hi are nearly 0 whatever the patch's size: this is Sander et al.'s anchored cone, with the
// anchor's offsets kept per cluster, in a form that needs no trigonometry. Margins of 1e-5 relative cover
// float rounding, and a bound that overflows or is NaN visits the cluster, so skipping is always safe.
//
// Creases are view-independent candidates (a dihedral angle over the threshold, found once per threshold
// and kept in the scratch) with only their front-facing test per view; boundary and non-manifold edges are
// listed once.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "airbrush/geometry/face_adjacency.h"
#include "airbrush/geometry/topology.h"
#include "airbrush/lines/extract_lines.h"
#include "airbrush/lines/smooth_contours.h"

namespace airbrush {

/// Bounds of the facing functions of a cluster (see the header comment).
struct FacingBounds {
  glm::vec3 anchor{0.0f};  ///< c
  float rho = 0.0f;        ///< every |n_i - a| <= rho
  glm::vec3 axis{0.0f};    ///< a
  float h_lo = 0.0f, h_hi = 0.0f;
  float scale = 0.0f;  ///< |c| + the cluster's radius + max |o_i|: what the rounding margins scale with
};

/// How much of the mesh one extraction looked at.
struct SearchStats {
  double faces_visited = 0.0;          ///< polygonal lines: the fraction of the faces whose facing was tested
  double contour_faces_visited = 0.0;  ///< smooth contours: the fraction of the faces tested for a crossing
  bool brute_force = false;            ///< the polygonal lines were found by brute force (see LineHierarchy)
  bool contour_brute_force = false;    ///< g was found at every vertex first (see LineHierarchy)
};

/// Scratch buffers reused across calls, so repeated extraction allocates nothing once warm.
struct HierarchyScratch {
  LineScratch brute;             ///< for meshes where brute force is faster
  ContourScratch brute_contour;  ///< likewise
  std::vector<std::size_t> capacity;
  EdgeSelection silhouettes, creases;
  std::vector<std::uint32_t> crease_candidates;  ///< manifold edges over the threshold, in edge order
  float crease_degrees = -1.0f;                  ///< the threshold they were found for
  std::uint64_t crease_geometry = 0;             ///< the hierarchy's geometry version they were found for
  std::vector<ContourSegment> picked;
  std::vector<std::uint32_t> count;
  std::vector<std::uint32_t> visited;  ///< per task: items visited, for SearchStats
};

/// A tree over runs of consecutive items (edges or faces): leaves of kLeaf items, each level above grouping
/// kFanout nodes of the one below. Each node bounds the facing functions of all its items. The nodes are kept
/// eight to a block, a parent's children in one block, as columns, so one step of the walk classifies all
/// eight children at once, four lanes at a time.
class RunTree {
 public:
  static constexpr std::size_t kLeaf = 16;
  static constexpr std::size_t kFanout = 8;
  static constexpr std::size_t kLevels = 4;  ///< runs of 16, 128, 1024 and 8192 items

  /// Bounds every node over `items` items: bounds(first, last) for the run [first, last). With `merge`, only
  /// the leaves are bounded so, and each node above from its children's bounds (a refit: a few times
  /// cheaper, a little looser).
  template <class Bounds>
  void fill(std::size_t items, Bounds&& bounds, bool merge);
  /// Calls leaf(first, last, leaf_index) for each leaf under the top block `top` (eight top nodes) that no
  /// node on its path classifies as all front-facing or all back-facing for `w`, in item order.
  template <class Leaf>
  void visit(std::size_t top, const glm::vec3& w, bool ortho, Leaf&& leaf) const {
    walk(kLevels - 1, top, w, glm::length(w), ortho, leaf);
  }
  std::size_t items() const { return items_; }
  /// Top blocks: the units of parallel work.
  std::size_t top_blocks() const { return levels_[kLevels - 1].size(); }
  static constexpr std::size_t items_per_top_block() { return kLeaf * kFanout * kFanout * kFanout * kFanout; }
  std::size_t leaf_count() const { return counts_[0]; }
  /// The items [first, last) of leaf `leaf`.
  std::pair<std::size_t, std::size_t> leaf_items(std::size_t leaf) const {
    return {leaf * kLeaf, std::min(items_, (leaf + 1) * kLeaf)};
  }
  std::size_t memory_bytes() const;

 private:
  struct Block {
    float ax[8], ay[8], az[8], cx[8], cy[8], cz[8], rho[8], h_lo[8], h_hi[8], scale[8];
    void set(std::size_t lane, const FacingBounds& f);
    FacingBounds get(std::size_t lane) const;
  };
  /// Bounds covering the first `count` nodes of `children` (a parent's block).
  static FacingBounds merge(const Block& children, std::size_t count);
  /// Bit k set: child k of block `block` at `level` exists and may hold a crossing (is not uniform).
  unsigned visit_mask(std::size_t level, std::size_t block, const glm::vec3& w, float w_length,
                      bool ortho) const;

  template <class Leaf>
  void walk(std::size_t level, std::size_t block, const glm::vec3& w, float w_length, bool ortho,
            Leaf& leaf) const {
    for (unsigned mask = visit_mask(level, block, w, w_length, ortho); mask != 0; mask &= mask - 1) {
      const std::size_t node = block * kFanout + static_cast<std::size_t>(__builtin_ctz(mask));
      if (level == 0) {
        const auto [first, last] = leaf_items(node);
        leaf(first, last, node);
      } else {
        walk(level - 1, node, w, w_length, ortho, leaf);
      }
    }
  }

  std::size_t items_ = 0;
  std::array<std::size_t, kLevels> counts_{};  ///< nodes per level
  std::array<std::vector<Block>, kLevels> levels_;
};

class LineHierarchy {
 public:
  LineHierarchy() = default;
  /// Builds both trees over `topology`, which must outlive every call that passes it back. Then six probe
  /// views (along the axes, 2.5 radii out) measure how much each tree skips: where a tree would still visit
  /// more than kWorthwhile of the faces (noisy scans, whose normals vary too much within any small patch),
  /// extraction uses brute force instead, with the same results, unless `always` is set. For the contour,
  /// brute force there means g at every vertex first (cheaper than at three vertices of every face the tree
  /// visits), with the tree still sparing the face pass the faces of the leaves it skips.
  explicit LineHierarchy(const MeshTopology& topology, bool always = false);

  /// The most of the faces a tree may visit in the probe views to be used (else brute force is faster).
  static constexpr double kWorthwhile = 0.15;
  /// The median fraction of faces the probe views visited: polygonal lines, contour.
  double probe_faces_visited() const { return probe_edges_; }
  double probe_contour_faces_visited() const { return probe_faces_; }

  /// After the vertices moved (and update_geometry(topology) ran): recomputes every cluster's bounds for the
  /// new positions and normals, keeping the clusters: the leaves exactly, the nodes above merged from their
  /// children (a few times cheaper than the build, a little looser). The connectivity must be unchanged.
  void refit(const MeshTopology& topology);

  /// The same lines as extract_lines(topology, view, params), edge for edge and in the same order.
  void extract(const MeshTopology& topology, const View& view, const LineParams& params, FeatureLines& out,
               HierarchyScratch& scratch, SearchStats* stats = nullptr) const;

  /// The same segments as extract_contours(topology, view), in the same order.
  void extract_contours(const MeshTopology& topology, const View& view, std::vector<ContourSegment>& out,
                        HierarchyScratch& scratch, bool serial = false, SearchStats* stats = nullptr) const;

  /// Each face's neighbours across its edges (face_adjacency), for chaining the contour it extracts.
  const FaceAdjacency& face_adjacency() const { return adjacency_; }

  /// Whether the hierarchy was built over a mesh of `topology`'s size (the one a search must pass back).
  bool built_for(const MeshTopology& topology) const {
    return edge_count_ == topology.edge_count() && face_count_ == topology.face_count();
  }

  /// Bytes held by the hierarchy.
  std::size_t memory_bytes() const;
  std::size_t cluster_count() const { return edges_.leaf_count() + faces_.leaf_count(); }

 private:
  /// Bounds every cluster (`merge`: the leaves exactly, the levels above from their children), then probes.
  void bound(const MeshTopology& topology, bool merge);
  void probe(const MeshTopology& topology);

  std::size_t edge_count_ = 0, face_count_ = 0;
  std::uint64_t geometry_version_ = 0;
  bool always_ = false;
  double probe_edges_ = 0.0, probe_faces_ = 0.0;
  RunTree edges_;  ///< over the topology's edges, bounding the faces of their manifold edges
  RunTree faces_;  ///< over the topology's faces, bounding their vertices
  std::vector<std::uint16_t> edge_leaf_faces_;  ///< per silhouette leaf: its distinct faces, for SearchStats
  std::size_t edge_leaf_faces_total_ = 0;
  std::vector<glm::uvec2> boundary_, nonmanifold_;  ///< view-independent, in edge order
  FaceAdjacency adjacency_;
};

}  // namespace airbrush
