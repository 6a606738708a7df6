#include "airbrush/lines/chains.h"

#include <algorithm>
#include <bit>
#include <numeric>

#include <glm/geometric.hpp>

#include "airbrush/core/parallel.h"

namespace airbrush {
namespace {

constexpr std::uint32_t kNone = 0xFFFFFFFFu;

// Edge ends are numbered 2e (at edges[e].x) and 2e + 1 (at edges[e].y).
std::uint32_t end_vertex(std::span<const glm::uvec2> edges, std::uint32_t end) {
  return edges[end >> 1][end & 1];
}
std::uint32_t far_vertex(std::span<const glm::uvec2> edges, std::uint32_t end) {
  return edges[end >> 1][1 - (end & 1)];
}

// Pairs the edge ends that meet at one vertex, writing each pair into `link` both ways.
void pair_at_vertex(std::span<const glm::uvec2> edges, const std::vector<glm::vec3>& positions,
                    const std::uint64_t* ends, std::size_t count, std::vector<std::uint32_t>& link) {
  auto end_of = [&](std::size_t i) { return static_cast<std::uint32_t>(ends[i]); };
  if (count == 2) {
    link[end_of(0)] = end_of(1), link[end_of(1)] = end_of(0);
    return;
  }
  if (count < 2) return;
  // Straightest pairs first: a chain arriving along a and leaving along b turns by the angle between
  // (v - far(a)) and (far(b) - v), that is, the pair whose outgoing directions are most opposite.
  const glm::vec3 v = positions[end_vertex(edges, end_of(0))];
  std::vector<glm::vec3> dir(count);
  for (std::size_t i = 0; i < count; ++i) {
    const glm::vec3 d = positions[far_vertex(edges, end_of(i))] - v;
    const float len = glm::length(d);
    dir[i] = len > 0.0f ? d / len : glm::vec3(0.0f);
  }
  struct Pair {
    float cos_turn;
    std::uint32_t i, j;
  };
  std::vector<Pair> pairs;
  for (std::uint32_t i = 0; i < count; ++i)
    for (std::uint32_t j = i + 1; j < count; ++j) {
      const float cos_turn = -glm::dot(dir[i], dir[j]);
      if (cos_turn > 0.0f) pairs.push_back({cos_turn, i, j});
    }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return a.cos_turn != b.cos_turn ? a.cos_turn > b.cos_turn : (a.i != b.i ? a.i < b.i : a.j < b.j);
  });
  std::vector<std::uint8_t> used(count, 0);
  for (const Pair& p : pairs) {
    if (used[p.i] || used[p.j]) continue;
    used[p.i] = used[p.j] = 1;
    link[end_of(p.i)] = end_of(p.j), link[end_of(p.j)] = end_of(p.i);
  }
}

// Follows the chain that leaves through edge end `start` (its vertex first) until it ends or comes back.
void walk(std::span<const glm::uvec2> edges, const std::vector<std::uint32_t>& link, std::uint32_t start,
          std::vector<std::uint8_t>& taken, EdgeChain& chain) {
  chain.vertices.assign(1, end_vertex(edges, start));
  chain.edges.clear();
  for (std::uint32_t end = start; end != kNone && !taken[end >> 1];) {
    taken[end >> 1] = 1;
    chain.edges.push_back(end >> 1);
    const std::uint32_t far_end = end ^ 1u;
    chain.vertices.push_back(end_vertex(edges, far_end));
    end = link[far_end];
  }
}

}  // namespace

void chain_edges(std::span<const glm::uvec2> edges, const std::vector<glm::vec3>& positions,
                 std::vector<EdgeChain>& out) {
  out.clear();
  const std::size_t n = edges.size();
  std::vector<std::uint64_t> ends(2 * n);
  for (std::size_t e = 0; e < n; ++e)
    for (std::uint32_t side = 0; side < 2; ++side)
      ends[2 * e + side] = std::uint64_t(edges[e][side]) << 32 | std::uint32_t(2 * e + side);
  parallel_sort(ends.begin(), ends.end());
  std::vector<std::uint32_t> link(2 * n, kNone);
  for (std::size_t i = 0; i < ends.size();) {
    std::size_t j = i + 1;
    while (j < ends.size() && ends[j] >> 32 == ends[i] >> 32) ++j;
    pair_at_vertex(edges, positions, &ends[i], j - i, link);
    i = j;
  }
  // Open chains from their unlinked ends, in edge order; what is left is closed loops.
  std::vector<std::uint8_t> taken(n, 0);
  EdgeChain chain;
  for (std::uint32_t end = 0; end < 2 * n; ++end)
    if (link[end] == kNone && !taken[end >> 1]) {
      walk(edges, link, end, taken, chain);
      out.push_back(chain);
    }
  for (std::uint32_t e = 0; e < n; ++e)
    if (!taken[e]) {
      walk(edges, link, 2 * e, taken, chain);
      chain.vertices.pop_back();  // back at the start
      chain.closed = true;
      out.push_back(chain);
      chain.closed = false;
    }
}

namespace {

// The undirected case: segment ends numbered 2s (from) and 2s + 1 (to), paired with another segment's end
// on the same edge, and walked like chain_edges' edges.
void chain_undirected(std::span<const ContourSegment> segments, std::vector<ContourChain>& out) {
  const std::size_t n = segments.size();
  auto point = [&](std::uint32_t end) { return end & 1 ? segments[end >> 1].to : segments[end >> 1].from; };
  auto key = [&](std::uint32_t end) {
    const ContourPoint p = point(end);
    return std::uint64_t(p.edge.x) << 32 | p.edge.y;
  };
  std::vector<std::uint32_t> ends(2 * n);
  std::iota(ends.begin(), ends.end(), 0u);
  parallel_sort(ends.begin(), ends.end(), [&](std::uint32_t a, std::uint32_t b) {
    const std::uint64_t ka = key(a), kb = key(b);
    return ka != kb ? ka < kb : a < b;
  });
  std::vector<std::uint32_t> link(2 * n, kNone);
  for (std::size_t i = 0; i + 1 < ends.size(); ++i)
    if (key(ends[i]) == key(ends[i + 1]) && (ends[i] >> 1) != (ends[i + 1] >> 1)) {
      link[ends[i]] = ends[i + 1], link[ends[i + 1]] = ends[i];
      ++i;  // pairs, in order along the edge's group
    }
  std::vector<std::uint8_t> taken(n, 0);
  auto walk = [&](std::uint32_t start, ContourChain& chain) {
    chain.points.assign(1, point(start));
    chain.segments.clear();
    chain.reversed.clear();
    for (std::uint32_t end = start; end != kNone && !taken[end >> 1];) {
      taken[end >> 1] = 1;
      chain.segments.push_back(end >> 1);
      chain.reversed.push_back(end & 1);
      chain.points.push_back(point(end ^ 1u));
      end = link[end ^ 1u];
    }
  };
  ContourChain chain;
  for (std::uint32_t end = 0; end < 2 * n; ++end)
    if (link[end] == kNone && !taken[end >> 1]) {
      walk(end, chain);
      out.push_back(chain);
    }
  for (std::uint32_t s = 0; s < n; ++s)
    if (!taken[s]) {
      walk(2 * s, chain);
      chain.points.pop_back();
      chain.closed = true;
      out.push_back(chain);
      chain.closed = false;
    }
}

}  // namespace

namespace {

std::uint64_t edge_key(const ContourPoint& p) {
  return std::uint64_t(p.edge.x) << 32 | p.edge.y;
}

// The directed successors: next[s] is the segment that starts on the edge where s ends (on a non-manifold
// edge, the lowest-numbered such segment other than s), found through an open-addressing table of segment
// numbers hashed by their start edge rather than by a sort. The table holds only the numbers (4 bytes a
// slot, so it stays in cache); a probe compares against the segment itself, which lies near the one asking,
// since segments come in face order and faces in spatial order. Filled serially (atomic inserts from two
// cores fight over cache lines and cost more than they save), looked up in parallel.
void directed_successors(std::span<const ContourSegment> segments, ChainScratch& sc) {
  const std::size_t n = segments.size();
  std::size_t slots = 16;
  while (slots < 2 * n) slots <<= 1;
  const int shift = 64 - std::countr_zero(slots);
  const std::size_t mask = slots - 1;
  auto home = [shift](std::uint64_t key) { return std::size_t((key * 0x9E3779B97F4A7C15ull) >> shift); };
  std::vector<std::uint32_t>& table = sc.table;
  table.assign(slots, kNone);
  for (std::uint32_t s = 0; s < n; ++s) {
    std::size_t i = home(edge_key(segments[s].from));
    while (table[i] != kNone) i = (i + 1) & mask;
    table[i] = s;
  }
  sc.next.resize(n);
  parallel_for_ranges(std::size_t{0}, n, std::size_t{1} << 12, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t s = lo; s < hi; ++s) {
      if (s + 16 < hi) __builtin_prefetch(&table[home(edge_key(segments[s + 16].to))]);
      const ContourPoint& to = segments[s].to;
      std::uint32_t best = kNone;
      for (std::size_t i = home(edge_key(to)); table[i] != kNone; i = (i + 1) & mask) {
        const std::uint32_t other = table[i];
        if (other != s && other < best && segments[other].from.edge == to.edge) best = other;
      }
      sc.next[s] = best;
    }
  });
}

// A non-manifold edge can give two segments one successor: only the first (in segment order) keeps it.
void keep_first_predecessors(std::size_t n, ChainScratch& sc) {
  sc.previous.assign(n, kNone);
  for (std::uint32_t s = 0; s < n; ++s)
    if (sc.next[s] != kNone) {
      if (sc.previous[sc.next[s]] != kNone)
        sc.next[s] = kNone;
      else
        sc.previous[sc.next[s]] = s;
    }
}

// The same successors as directed_successors, for segments on a surface, at most one a face: the only
// segments that can start on the edge where s ends lie in that edge's faces, so s looks in the face across
// it (or, at a non-manifold edge, in each of its faces) through a map from faces to their segments.
void adjacent_successors(std::span<const ContourSegment> segments, const ContourSurface& surface,
                         ChainScratch& sc) {
  const MeshTopology& t = surface.topology;
  const std::uint32_t* across = surface.adjacency.across.data();
  const std::size_t n = segments.size();
  constexpr std::size_t kGrain = std::size_t{1} << 12;
  std::vector<std::uint32_t>& of_face = sc.segment_of_face;
  if (of_face.size() < t.face_count()) of_face.resize(t.face_count(), kNone);
  parallel_for_ranges(std::size_t{0}, n, kGrain, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t s = lo; s < hi; ++s) of_face[segments[s].face] = static_cast<std::uint32_t>(s);
  });
  // Two steps a range: first the face across each segment's end, then that face's segment. Each step asks
  // for what it reads kAhead segments on before it needs it: a few faces in a hundred are crossed, so each
  // face's triangle and adjacency lie on a line of their own, and neighbouring faces can lie far apart in
  // the face order (a scan's slices); waiting on those reads was most of the chaining's time.
  constexpr std::size_t kAhead = 16;
  sc.next.resize(n);
  parallel_for_ranges(std::size_t{0}, n, kGrain, [&](std::size_t lo, std::size_t hi) {
    std::uint32_t* across_end = sc.next.data();  // the face across, until it is replaced by the successor
    for (std::size_t s = lo; s < hi; ++s) {
      if (s + kAhead < hi) {
        const std::size_t ahead = segments[s + kAhead].face;
        __builtin_prefetch(&t.triangles[ahead]);
        __builtin_prefetch(&across[3 * ahead]);
      }
      const ContourSegment& segment = segments[s];
      const int k = edge_of_triangle(t.triangles[segment.face], segment.to.edge);
      across_end[s] = k < 3 ? across[3 * std::size_t(segment.face) + k] : kBoundaryEdge;
    }
    for (std::size_t s = lo; s < hi; ++s) {
      if (s + kAhead < hi && !(across_end[s + kAhead] & FaceAdjacency::kNonmanifoldBit))
        __builtin_prefetch(&of_face[across_end[s + kAhead]]);
      const glm::uvec2 edge = segments[s].to.edge;
      std::uint32_t best = kNone;
      auto consider = [&](std::uint32_t face) {
        const std::uint32_t other = of_face[face];
        if (other != kNone && other != s && other < best && segments[other].from.edge == edge) best = other;
      };
      const std::uint32_t neighbour = across_end[s];
      if (neighbour == kBoundaryEdge) {
        // no face across
      } else if (neighbour & FaceAdjacency::kNonmanifoldBit) {
        const std::uint32_t e = neighbour & ~FaceAdjacency::kNonmanifoldBit;
        for (std::uint32_t i = t.incident_offsets[e]; i < t.incident_offsets[e + 1]; ++i)
          consider(t.incident_faces[i]);
      } else {
        consider(neighbour);
      }
      across_end[s] = best;
    }
  });
  parallel_for_ranges(std::size_t{0}, n, kGrain, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t s = lo; s < hi; ++s) of_face[segments[s].face] = kNone;
  });
}

// The directed chains from sc.next and sc.previous.
void walk_successors(std::span<const ContourSegment> segments, std::vector<ContourChain>& out,
                     ChainScratch& sc) {
  const std::size_t n = segments.size();
  const std::vector<std::uint32_t>& next = sc.next;
  // One serial walk over the successors (4 bytes a step) puts the segments in chain order: open chains from
  // their first segment, in segment order, then the closed loops from their lowest segment. The chains'
  // points are then filled in parallel.
  std::vector<std::uint32_t>& order = sc.order;
  std::vector<std::uint8_t>& taken = sc.taken;
  order.resize(n);
  taken.assign(n, 0);
  sc.chain_first.clear();
  sc.chain_closed.clear();
  std::size_t placed = 0;
  auto walk_from = [&](std::uint32_t start, bool closed) {
    sc.chain_first.push_back(std::uint32_t(placed));
    sc.chain_closed.push_back(closed);
    for (std::uint32_t s = start; s != kNone && !taken[s]; s = next[s]) {
      taken[s] = 1;
      order[placed++] = s;
    }
  };
  for (std::uint32_t s = 0; s < n; ++s)
    if (sc.previous[s] == kNone && !taken[s]) walk_from(s, false);
  for (std::uint32_t s = 0; s < n; ++s)
    if (!taken[s]) walk_from(s, true);
  const std::size_t chains = sc.chain_first.size();
  sc.chain_first.push_back(std::uint32_t(placed));
  // Reuse the chains' buffers from an earlier call.
  if (out.size() > chains) out.resize(chains);
  while (out.size() < chains) out.emplace_back();
  parallel_for(std::size_t{0}, chains, [&](std::size_t c) {
    ContourChain& chain = out[c];
    const std::uint32_t first = sc.chain_first[c], last = sc.chain_first[c + 1];
    chain.closed = sc.chain_closed[c];
    chain.points.resize(last - first + (chain.closed ? 0 : 1));
    chain.segments.assign(order.begin() + first, order.begin() + last);
    chain.reversed.assign(last - first, 0);
    for (std::uint32_t k = first; k < last; ++k) chain.points[k - first] = segments[order[k]].from;
    if (!chain.closed) chain.points.back() = segments[order[last - 1]].to;
  });
}

}  // namespace

void chain_contours(std::span<const ContourSegment> segments, std::vector<ContourChain>& out, bool directed,
                    ChainScratch* scratch) {
  if (!directed) {
    out.clear();
    chain_undirected(segments, out);
    return;
  }
  ChainScratch local;
  ChainScratch& sc = scratch ? *scratch : local;
  directed_successors(segments, sc);
  keep_first_predecessors(segments.size(), sc);
  walk_successors(segments, out, sc);
}

void chain_contours(std::span<const ContourSegment> segments, const ContourSurface& surface,
                    std::vector<ContourChain>& out, ChainScratch* scratch) {
  ChainScratch local;
  ChainScratch& sc = scratch ? *scratch : local;
  adjacent_successors(segments, surface, sc);
  keep_first_predecessors(segments.size(), sc);
  walk_successors(segments, out, sc);
}

}  // namespace airbrush
