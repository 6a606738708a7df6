#include "airbrush/lines/line_strokes.h"
#include "airbrush/core/parallel.h"

#include <algorithm>
#include <cmath>

namespace airbrush {
namespace {

constexpr std::size_t kMaxEdgesPerSegment = 32;  // bounds the cost of checking a segment's dropped vertices

// Links every edge end to the one other edge of the kind that meets it there, if exactly one does.
void link_ends(const std::vector<glm::uvec2>& edges, StrokeScratch::Kind& k) {
  const std::size_t n = edges.size();
  k.ends.resize(2 * n);
  for (std::size_t e = 0; e < n; ++e) {
    k.ends[2 * e] = std::uint64_t(edges[e].x) << 32 | e;
    k.ends[2 * e + 1] = std::uint64_t(edges[e].y) << 32 | e;
  }
  std::sort(k.ends.begin(), k.ends.end());
  k.next.assign(2 * n, -1);
  for (std::size_t i = 0; i < k.ends.size();) {
    std::size_t j = i + 1;
    while (j < k.ends.size() && k.ends[j] >> 32 == k.ends[i] >> 32) ++j;
    if (j - i == 2) {
      const auto v = static_cast<std::uint32_t>(k.ends[i] >> 32);
      const auto a = static_cast<std::uint32_t>(k.ends[i]), b = static_cast<std::uint32_t>(k.ends[i + 1]);
      k.next[2 * a + (edges[a].x == v ? 0 : 1)] = static_cast<std::int32_t>(b);
      k.next[2 * b + (edges[b].x == v ? 0 : 1)] = static_cast<std::int32_t>(a);
    }
    i = j;
  }
}

// Collects the chain that leaves vertex `start` along edge `first` into k.chain (its vertices in order).
void walk_chain(const std::vector<glm::uvec2>& edges, std::uint32_t start, std::uint32_t first,
                StrokeScratch::Kind& k) {
  k.chain.assign(1, start);
  std::uint32_t v = start;
  for (std::int32_t e = static_cast<std::int32_t>(first); e >= 0 && !k.taken[e];) {
    k.taken[e] = 1;
    const glm::uvec2 edge = edges[e];
    const int far_side = edge.x == v ? 1 : 0;
    v = far_side ? edge.y : edge.x;
    k.chain.push_back(v);
    e = k.next[2 * e + far_side];
  }
}

// Appends the chain's segments: from each kept vertex, as far along as the dropped vertices allow.
void simplify_chain(const std::vector<glm::vec3>& positions, const StrokeParams& p, const glm::mat4& mvp,
                    bool orthographic, StrokeScratch::Kind& k, std::vector<glm::vec4>& out) {
  const std::size_t n = k.chain.size();
  k.clip.resize(n);
  k.screen.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec4 c = mvp * glm::vec4(positions[k.chain[i]], 1.0f);
    const float depth = -(p.view * glm::vec4(positions[k.chain[i]], 1.0f)).z;
    k.clip[i] = c;
    k.screen[i] =
        c.w > 0.0f ? glm::vec3(glm::vec2(c) / c.w * (0.5f * p.viewport), depth) : glm::vec3(0, 0, -1);
  }
  // Whether vertex m lies close enough to the segment a-b, on screen and in depth (along a segment, depth is
  // linear in screen position with an orthographic camera, and its reciprocal is with a perspective one).
  const auto close = [&](std::size_t a, std::size_t b, std::size_t m) {
    const glm::vec3 sa = k.screen[a], sb = k.screen[b], sm = k.screen[m];
    const glm::vec2 d(sb - sa), q(sm - sa);
    const float len2 = glm::dot(d, d);
    const float t = len2 > 0.0f ? std::clamp(glm::dot(q, d) / len2, 0.0f, 1.0f) : 0.0f;
    const glm::vec2 off = q - t * d;
    if (glm::dot(off, off) > p.tolerance_pixels * p.tolerance_pixels) return false;
    const float depth =
        orthographic ? sa.z + t * (sb.z - sa.z) : 1.0f / (1.0f / sa.z + t * (1.0f / sb.z - 1.0f / sa.z));
    return std::abs(depth - sm.z) <= p.depth_tolerance;
  };
  for (std::size_t a = 0; a + 1 < n;) {
    std::size_t b = a + 1;
    if (k.screen[a].z > 0.0f)
      while (b + 1 < n && b + 1 - a <= kMaxEdgesPerSegment && k.screen[b + 1].z > 0.0f) {
        bool ok = true;
        for (std::size_t m = a + 1; m <= b && ok; ++m) ok = close(a, b + 1, m);
        if (!ok) break;
        ++b;
      }
    out.push_back(k.clip[a]);
    out.push_back(k.clip[b]);
    a = b;
  }
}

}  // namespace

std::size_t Strokes::segment_count() const {
  std::size_t n = 0;
  for (const auto& s : segments) n += s.size() / 2;
  return n;
}

void build_strokes(const FeatureLines& lines, const std::vector<glm::vec3>& positions,
                   const StrokeParams& params, Strokes& out, StrokeScratch& scratch) {
  const glm::mat4 mvp = params.projection * params.view;
  const bool orthographic = params.projection[3][3] == 1.0f;
  parallel_for(std::size_t{0}, kLineKindCount, [&](std::size_t kind) {
    const std::vector<glm::uvec2>& edges = lines.edges[kind];
    StrokeScratch::Kind& k = scratch.kinds[kind];
    std::vector<glm::vec4>& segments = out.segments[kind];
    segments.clear();
    if (edges.empty()) return;
    link_ends(edges, k);
    k.taken.assign(edges.size(), 0);
    // Open chains from their ends (a vertex that does not join exactly two edges), then closed loops.
    for (std::size_t e = 0; e < edges.size(); ++e)
      for (int side = 0; side < 2; ++side)
        if (!k.taken[e] && k.next[2 * e + side] < 0) {
          walk_chain(edges, side ? edges[e].y : edges[e].x, static_cast<std::uint32_t>(e), k);
          simplify_chain(positions, params, mvp, orthographic, k, segments);
        }
    for (std::size_t e = 0; e < edges.size(); ++e)
      if (!k.taken[e]) {
        walk_chain(edges, edges[e].x, static_cast<std::uint32_t>(e), k);
        simplify_chain(positions, params, mvp, orthographic, k, segments);
      }
  });
}

}  // namespace airbrush
