#include "airbrush/lines/intersections.h"

#include <algorithm>
#include <chrono>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "airbrush/core/check.h"
#include "airbrush/core/parallel.h"
#include "airbrush/geometry/triangle_bvh.h"

namespace airbrush {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// Where a segment ends: on an edge (or at a vertex) of one triangle, where it crosses the other triangle;
// or, where an edge of each crosses the other (the curve passes exactly through both), on both edges. Two
// segments that meet end to end share this key exactly, so chaining needs no tolerance.
struct EndKey {
  std::uint64_t element;  ///< edge index << 1, or vertex index << 1 | 1; the lower edge of an edge pair
  std::uint64_t other;    ///< the face it crosses; the higher edge of an edge pair
  bool edge_pair = false;
  bool operator==(const EndKey&) const = default;
};
struct EndKeyHash {
  std::size_t operator()(const EndKey& k) const {
    return std::hash<std::uint64_t>()(k.element * 0x9E3779B97F4A7C15ull ^ (k.other << 1 | k.edge_pair));
  }
};

struct Segment {
  glm::vec3 a, b;
  EndKey ka, kb;
  std::uint32_t face, other;  ///< face lies on the curve's part, other on the other part
};

// The index of edge (u, v) among the topology's sorted edges.
std::uint64_t edge_index(const MeshTopology& t, std::uint32_t u, std::uint32_t v) {
  const glm::uvec2 key(std::min(u, v), std::max(u, v));
  const auto it = std::lower_bound(
      t.edge_vertices.begin(), t.edge_vertices.end(), key,
      [](const glm::uvec2& a, const glm::uvec2& b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  return static_cast<std::uint64_t>(it - t.edge_vertices.begin());
}

struct Crossing {
  glm::vec3 p[2];
  EndKey key[2];
};

// Where triangle f's edges cross the plane of triangle g (signed distances d): two points, or false where
// it only touches or lies in the plane.
bool plane_crossing(const MeshTopology& t, std::uint32_t f, std::uint32_t g, const float d[3],
                    Crossing& out) {
  const glm::uvec3 tri = t.triangles[f];
  int n = 0;
  for (int i = 0; i < 3 && n <= 2; ++i) {
    const int j = (i + 1) % 3;
    if (d[i] == 0.0f) {
      if (n < 2) out.p[n] = t.positions[tri[i]], out.key[n] = {std::uint64_t(tri[i]) << 1 | 1, g, false};
      ++n;
    }
    if ((d[i] < 0.0f && d[j] > 0.0f) || (d[i] > 0.0f && d[j] < 0.0f)) {
      const float s = d[i] / (d[i] - d[j]);
      if (n < 2)
        out.p[n] = t.positions[tri[i]] + s * (t.positions[tri[j]] - t.positions[tri[i]]),
        out.key[n] = {edge_index(t, tri[i], tri[j]) << 1, g, false};
      ++n;
    }
  }
  return n == 2 && out.p[0] != out.p[1];
}

// The signed distances of f's corners from g's plane.
bool distances(const MeshTopology& t, std::uint32_t f, std::uint32_t g, float d[3]) {
  const glm::vec3 n = t.face_normals[g];
  const float o = glm::dot(n, t.positions[t.triangles[g].x]);
  bool pos = false, neg = false;
  for (int k = 0; k < 3; ++k) {
    d[k] = glm::dot(n, t.positions[t.triangles[f][k]]) - o;
    pos |= d[k] > 0.0f, neg |= d[k] < 0.0f;
  }
  return (pos && neg) || (pos != neg && (d[0] == 0.0f || d[1] == 0.0f || d[2] == 0.0f));
}

// The segment where triangles f and g cross (Möller 1997: each one's crossing of the other's plane, both on
// the planes' common line; their overlap along it), or false.
bool crossing_segment(const MeshTopology& t, std::uint32_t f, std::uint32_t g, Segment& out) {
  float df[3], dg[3];
  if (!distances(t, f, g, df) || !distances(t, g, f, dg)) return false;
  Crossing cf, cg;
  if (!plane_crossing(t, f, g, df, cf) || !plane_crossing(t, g, f, dg, cg)) return false;
  const glm::vec3 dir = glm::cross(t.face_normals[f], t.face_normals[g]);
  if (!(glm::dot(dir, dir) > 1e-12f)) return false;  // parallel planes: coplanar contact, not a crossing
  const auto along = [&](const glm::vec3& p) { return glm::dot(dir, p); };
  if (along(cf.p[0]) > along(cf.p[1])) std::swap(cf.p[0], cf.p[1]), std::swap(cf.key[0], cf.key[1]);
  if (along(cg.p[0]) > along(cg.p[1])) std::swap(cg.p[0], cg.p[1]), std::swap(cg.key[0], cg.key[1]);
  const bool start_f = along(cf.p[0]) >= along(cg.p[0]), end_f = along(cf.p[1]) <= along(cg.p[1]);
  out.a = start_f ? cf.p[0] : cg.p[0], out.ka = start_f ? cf.key[0] : cg.key[0];
  out.b = end_f ? cf.p[1] : cg.p[1], out.kb = end_f ? cf.key[1] : cg.key[1];
  // An end where an edge of each triangle crosses the other (both end there, up to rounding): keyed by the
  // two edges, which the segments on either side share whichever triangles they join.
  const auto edge_pair = [&](const glm::vec3& p, const glm::vec3& q, const EndKey& kp, const EndKey& kq,
                             EndKey& key) {
    const float a = along(p), b = along(q);
    if (!(std::abs(a - b) <= 1e-5f * std::max({1.0f, std::abs(a), std::abs(b)}))) return;
    if ((kp.element & 1) || (kq.element & 1)) return;  // a vertex: its own key holds
    key = {std::min(kp.element, kq.element), std::max(kp.element, kq.element), true};
  };
  edge_pair(cf.p[0], cg.p[0], cf.key[0], cg.key[0], out.ka);
  edge_pair(cf.p[1], cg.p[1], cf.key[1], cg.key[1], out.kb);
  // Triangles that touch at a point only (up to rounding) make no segment.
  if (out.ka == out.kb || !(glm::length(out.b - out.a) > 1e-6f * std::max(1.0f, glm::length(out.a))))
    return false;
  if (!(along(out.b) > along(out.a))) return false;
  out.face = f, out.other = g;
  return true;
}

// The segments chained end to end into curves (through the keys they share), in segment order.
std::vector<SpaceCurve> chain(const MeshTopology& t, const std::vector<Segment>& segments) {
  std::unordered_map<EndKey, std::vector<std::uint32_t>, EndKeyHash> ends;
  ends.reserve(2 * segments.size());
  for (std::uint32_t i = 0; i < segments.size(); ++i)
    ends[segments[i].ka].push_back(2 * i), ends[segments[i].kb].push_back(2 * i + 1);
  std::vector<std::uint8_t> used(segments.size(), 0);
  // The segment end joined to `end` (segment * 2 + side), if exactly one other meets it.
  const auto next_of = [&](std::uint32_t end) -> std::int64_t {
    const Segment& s = segments[end / 2];
    const auto& at = ends.at(end % 2 ? s.kb : s.ka);
    if (at.size() != 2) return -1;
    return at[0] == end ? at[1] : at[0];
  };
  std::vector<SpaceCurve> curves;
  for (std::uint32_t seed = 0; seed < segments.size(); ++seed) {
    if (used[seed]) continue;
    // Walk back to the start of the chain (or once round a loop), then forward along it.
    std::uint32_t start = 2 * seed;  // entering the seed at its a end
    bool closed = false;
    for (std::size_t steps = 0; steps <= segments.size(); ++steps) {
      const std::int64_t prev = next_of(start);
      if (prev < 0 || used[prev / 2]) break;
      start = static_cast<std::uint32_t>(prev ^ 1);
      if (start / 2 == seed) {
        closed = true;
        break;
      }
    }
    SpaceCurve c;
    const Segment& first = segments[start / 2];
    c.part = static_cast<std::uint32_t>(t.part_of(first.face));
    c.other_part = static_cast<std::uint32_t>(t.part_of(first.other));
    std::uint32_t end = start;
    c.points.push_back(end % 2 ? first.b : first.a);
    c.normals.push_back(t.face_normals[first.face]);
    for (std::size_t steps = 0; steps < segments.size(); ++steps) {
      const Segment& s = segments[end / 2];
      used[end / 2] = 1;
      const std::uint32_t exit = end ^ 1;
      c.points.push_back(exit % 2 ? s.b : s.a);
      c.normals.push_back(t.face_normals[s.face]);
      const std::int64_t next = next_of(exit);
      if (next < 0 || used[next / 2]) {
        closed = closed || (next >= 0 && next / 2 == start / 2);
        break;
      }
      end = static_cast<std::uint32_t>(next);
    }
    c.closed = closed && c.points.size() > 3;
    if (c.closed) c.points.pop_back(), c.normals.pop_back();  // back at the start
    curves.push_back(std::move(c));
  }
  return curves;
}

bool share_vertex(const glm::uvec3& a, const glm::uvec3& b) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a[i] == b[j]) return true;
  return false;
}

}  // namespace

std::vector<SpaceCurve> intersection_curves(const MeshTopology& t, bool self, IntersectionStats* stats) {
  IntersectionStats s;
  auto start = std::chrono::steady_clock::now();
  // A tree per part (a mesh of one part: the whole mesh), built side by side.
  std::vector<MeshPart> parts = t.parts;
  if (parts.empty()) parts.push_back({"", "", 0, static_cast<std::uint32_t>(t.face_count())});
  // The curve lies on the lower part's face: parts are runs of faces in increasing order.
  for (std::size_t p = 1; p < parts.size(); ++p)
    AIRBRUSH_DCHECK(parts[p].first_face >= parts[p - 1].end_face());
  std::vector<TriangleBvh> trees(parts.size());
  parallel_for(std::size_t{0}, parts.size(), [&](std::size_t p) {
    std::vector<std::uint32_t> faces(parts[p].face_count);
    for (std::uint32_t i = 0; i < faces.size(); ++i) faces[i] = parts[p].first_face + i;
    trees[p] = TriangleBvh(t, std::move(faces));
  });
  s.bvh_ms = ms_since(start);
  for (const TriangleBvh& tree : trees) s.bvh_bytes += tree.memory_bytes();
  s.triangles = t.face_count();
  start = std::chrono::steady_clock::now();
  // The work in a fixed list of tasks: each pair of parts whose boxes overlap, the lower one's tree split
  // into subtrees a few levels down (so one large pair, a body and its clothes, spreads over the cores),
  // and with `self` each part against itself. Each task keeps its segments; they are gathered in task order,
  // so the result does not depend on the thread count.
  struct Task {
    std::uint32_t part, other, node;
    bool within = false;
  };
  std::vector<Task> tasks;
  for (std::uint32_t p = 0; p < parts.size(); ++p) {
    if (self && trees[p].face_count() > 1) tasks.push_back({p, p, 0, true});
    for (std::uint32_t q = p + 1; q < parts.size(); ++q) {
      if (!trees[p].bounds().overlaps(trees[q].bounds())) continue;
      const int depth = trees[p].face_count() + trees[q].face_count() > 4096 ? 4 : 0;
      for (const std::uint32_t node : trees[p].nodes_at_depth(depth)) tasks.push_back({p, q, node});
    }
  }
  std::vector<std::vector<Segment>> found(tasks.size());
  std::vector<std::size_t> tested(tasks.size(), 0);
  parallel_for(std::size_t{0}, tasks.size(), [&](std::size_t i) {
    const Task& task = tasks[i];
    const auto test = [&](std::uint32_t f, std::uint32_t g) {
      if (f > g) std::swap(f, g);  // the lower part's face first: the curve lies on it
      if (task.within && share_vertex(t.triangles[f], t.triangles[g])) return;
      ++tested[i];
      Segment seg;
      if (crossing_segment(t, f, g, seg)) found[i].push_back(seg);
    };
    if (task.within)
      trees[task.part].overlapping_pairs_within(test);
    else
      trees[task.part].overlapping_pairs(task.node, trees[task.other], test);
  });
  std::vector<Segment> segments;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    segments.insert(segments.end(), found[i].begin(), found[i].end());
    s.pairs_tested += tested[i];
  }
  s.segments = segments.size();
  s.pairs_ms = ms_since(start);
  start = std::chrono::steady_clock::now();
  std::vector<SpaceCurve> curves = chain(t, segments);
  s.chain_ms = ms_since(start);
  if (stats) *stats = s;
  return curves;
}

}  // namespace airbrush
