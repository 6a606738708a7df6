#include "airbrush/lines/line_segments.h"
#include "airbrush/core/parallel.h"
#include "airbrush/lines/chains.h"

#include <algorithm>
#include <cmath>

namespace airbrush {
namespace {

constexpr std::size_t kMaxEdgesPerSegment = 32;  // bounds the cost of checking a segment's dropped vertices

// Appends the chain's segments: from each kept vertex, as far along as the dropped vertices allow.
void simplify_chain(const std::vector<glm::vec3>& positions, const SegmentParams& p, const glm::mat4& mvp,
                    bool orthographic, SegmentScratch::Kind& k, std::vector<glm::vec4>& out) {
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

std::size_t LineSegments::segment_count() const {
  std::size_t n = 0;
  for (const auto& s : endpoints) n += s.size() / 2;
  return n;
}

void build_segments(const FeatureLines& lines, const std::vector<glm::vec3>& positions,
                    const SegmentParams& params, LineSegments& out, SegmentScratch& scratch) {
  const glm::mat4 mvp = params.projection * params.view;
  const bool orthographic = params.projection[3][3] == 1.0f;
  parallel_for(std::size_t{0}, kLineKindCount, [&](std::size_t kind) {
    const std::vector<glm::uvec2>& edges = lines.edges[kind];
    SegmentScratch::Kind& k = scratch.kinds[kind];
    std::vector<glm::vec4>& segments = out.endpoints[kind];
    segments.clear();
    if (edges.empty()) return;
    // The same chains as the strokes': through junctions along the straightest branch.
    chain_edges(edges, positions, k.chains);
    for (const EdgeChain& c : k.chains) {
      k.chain.assign(c.vertices.begin(), c.vertices.end());
      if (c.closed) k.chain.push_back(c.vertices.front());  // the closing edge
      simplify_chain(positions, params, mvp, orthographic, k, segments);
    }
  });
}

}  // namespace airbrush
