// LineSegments: chains of feature edges, straight runs joined, against hand-made polylines and a sphere.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "airbrush/geometry/procedural.h"
#include "airbrush/lines/extract_lines.h"
#include "airbrush/lines/line_segments.h"

namespace airbrush {
namespace {

// Looking down -z at the square [-10, 10]^2 on a 200 x 200 image: 10 pixels per unit.
SegmentParams top_view(bool perspective = false) {
  SegmentParams p;
  p.view = glm::lookAt(glm::vec3(0, 0, 20), glm::vec3(0), glm::vec3(0, 1, 0));
  p.projection = perspective ? glm::perspective(glm::radians(53.13f), 1.0f, 1.0f, 100.0f)
                             : glm::ortho(-10.0f, 10.0f, -10.0f, 10.0f, 1.0f, 100.0f);
  p.viewport = {200.0f, 200.0f};
  p.tolerance_pixels = 0.3f;
  p.depth_tolerance = 0.01f;
  return p;
}

// A polyline through `points` as boundary edges.
FeatureLines polyline(std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& points) {
  FeatureLines l;
  const auto first = static_cast<std::uint32_t>(positions.size());
  positions.insert(positions.end(), points.begin(), points.end());
  for (std::uint32_t i = 0; i + 1 < points.size(); ++i)
    l[LineKind::boundary].push_back({first + i, first + i + 1});
  return l;
}

glm::vec2 pixel(const glm::vec4& clip, const SegmentParams& p) {
  return glm::vec2(clip) / clip.w * (0.5f * p.viewport);
}

TEST(LineStrokes, AStraightRunBecomesOneSegmentAndCornersStay) {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> points;
  for (int i = 0; i <= 8; ++i) points.push_back({-4.0f + i, 0.0f, 0.0f});
  for (int i = 1; i <= 4; ++i) points.push_back({4.0f, float(i), 0.0f});
  const FeatureLines l = polyline(positions, points);
  for (bool perspective : {false, true}) {
    const SegmentParams p = top_view(perspective);
    LineSegments s;
    SegmentScratch scratch;
    build_segments(l, positions, p, s, scratch);
    const auto& seg = s.endpoints[static_cast<std::size_t>(LineKind::boundary)];
    ASSERT_EQ(seg.size(), 4u);  // two segments: along x, then up from the corner
    std::vector<glm::vec2> ends;
    for (const glm::vec4& c : seg) ends.push_back(pixel(c, p));
    std::sort(ends.begin(), ends.end(),
              [](glm::vec2 a, glm::vec2 b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
    const glm::vec2 corner = pixel(p.projection * p.view * glm::vec4(4, 0, 0, 1), p);
    EXPECT_LT(glm::length(ends[1] - corner), 1e-3f);
    EXPECT_LT(glm::length(ends[2] - corner), 1e-3f);
  }
  // A zig-zag half a pixel either side of a line (its points a pixel off the chords): joined at a tolerance
  // of 1.2 pixels, not at 0.3.
  std::vector<glm::vec3> zig;
  std::vector<glm::vec3> zag;
  for (int i = 0; i <= 10; ++i) zag.push_back({-5.0f + i, (i % 2 ? 0.05f : -0.05f), 0.0f});
  const FeatureLines z = polyline(zig, zag);
  SegmentParams p = top_view();
  LineSegments s;
  SegmentScratch scratch;
  build_segments(z, zig, p, s, scratch);
  EXPECT_EQ(s.segment_count(), 10u);
  p.tolerance_pixels = 1.2f;
  build_segments(z, zig, p, s, scratch);
  EXPECT_EQ(s.segment_count(), 1u);
}

// Arms of three unit edges (ridges) from a vertex at the origin, one along each of `dirs`.
FeatureLines arms(std::vector<glm::vec3>& positions, std::initializer_list<glm::vec3> dirs) {
  positions.assign(1, glm::vec3(0.0f));
  FeatureLines l;
  for (glm::vec3 dir : dirs) {
    std::uint32_t prev = 0;
    for (int i = 1; i <= 3; ++i) {
      positions.push_back(dir * float(i));
      l[LineKind::ridge].push_back({prev, static_cast<std::uint32_t>(positions.size() - 1)});
      prev = static_cast<std::uint32_t>(positions.size() - 1);
    }
  }
  return l;
}

TEST(LineStrokes, ChainsGoStraightThroughJunctionsAndBreakAtDepthKinksAndBehindTheEye) {
  // Two straight lines of six edges crossing at a vertex: a chain goes straight through the junction, as a
  // stroke's does, so each line is one segment.
  std::vector<glm::vec3> positions;
  LineSegments s;
  SegmentScratch scratch;
  FeatureLines l = arms(positions, {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}});
  build_segments(l, positions, top_view(), s, scratch);
  EXPECT_EQ(s.segment_count(), 2u);
  // Three straight arms from one vertex, none straight on from another: three segments, none through the
  // junction.
  l = arms(positions, {{1, 0, 0}, {0, 1, 0}, {-1, -1, 0}});
  build_segments(l, positions, top_view(), s, scratch);
  EXPECT_EQ(s.segment_count(), 3u);

  // Straight on screen, but one vertex is 0.5 nearer the viewer: the run breaks there.
  std::vector<glm::vec3> kink;
  FeatureLines k = polyline(kink, {{-3, 0, 0}, {-2, 0, 0}, {-1, 0, 0}, {0, 0, 0.5f}, {1, 0, 0}, {2, 0, 0}});
  build_segments(k, kink, top_view(), s, scratch);
  EXPECT_EQ(s.segment_count(), 4u);  // -3..-1, then each edge next to the raised vertex alone, then 1..2
  // A run through a vertex behind the eye is not joined.
  std::vector<glm::vec3> behind;
  FeatureLines b = polyline(behind, {{0, 0, 30}, {0, 0, 25}, {0, 0, 19}, {0, 0, 10}});
  build_segments(b, behind, top_view(true), s, scratch);
  EXPECT_EQ(s.segment_count(), 3u);
}

TEST(LineStrokes, ASphereSilhouetteStaysWithinTheToleranceAndCloses) {
  const MeshTopology t = build_topology(make_sphere(48));
  SegmentParams p;
  p.view = glm::lookAt(glm::vec3(0.3f, 0.4f, 4.0f), glm::vec3(0), glm::vec3(0, 1, 0));
  p.projection = glm::perspective(glm::radians(40.0f), 1.0f, 0.5f, 10.0f);
  p.viewport = {512.0f, 512.0f};
  p.depth_tolerance = 0.01f;
  LineParams lp;
  lp.light = {1.0f, 0.0f, 0.0f};  // warm on one side, cool on the other
  const FeatureLines lines = extract_lines(t, View::perspective({0.3f, 0.4f, 4.0f}), lp);
  LineSegments s;
  SegmentScratch scratch;
  build_segments(lines, t.positions, p, s, scratch);
  for (LineKind kind : {LineKind::contour_warm, LineKind::contour_cool}) {
    const auto& edges = lines[kind];
    const auto& seg = s.endpoints[static_cast<std::size_t>(kind)];
    ASSERT_FALSE(edges.empty());
    EXPECT_LT(seg.size() / 2, edges.size());
    // Every silhouette vertex lies within the tolerance of some segment.
    for (const glm::uvec2& e : edges) {
      const glm::vec2 v = pixel(p.projection * p.view * glm::vec4(t.positions[e.x], 1.0f), p);
      float best = 1e9f;
      for (std::size_t i = 0; i < seg.size(); i += 2) {
        const glm::vec2 a = pixel(seg[i], p), b = pixel(seg[i + 1], p), d = b - a;
        const float u = std::clamp(glm::dot(v - a, d) / std::max(glm::dot(d, d), 1e-12f), 0.0f, 1.0f);
        best = std::min(best, glm::length(v - a - u * d));
      }
      EXPECT_LT(best, 0.3f + 1e-3f);
    }
  }
  // Warm and cool together form closed loops: every segment end meets another segment's end.
  std::map<std::pair<int, int>, int> ends;
  for (LineKind kind : {LineKind::contour_warm, LineKind::contour_cool})
    for (const glm::vec4& c : s.endpoints[static_cast<std::size_t>(kind)]) {
      const glm::vec2 q = pixel(c, p) * 1000.0f;
      ++ends[{static_cast<int>(std::lround(q.x)), static_cast<int>(std::lround(q.y))}];
    }
  for (const auto& [where, n] : ends) EXPECT_EQ(n % 2, 0) << where.first << "," << where.second;
  // The same again (the scratch reused) gives the same segments.
  LineSegments again;
  build_segments(lines, t.positions, p, again, scratch);
  EXPECT_EQ(again.endpoints, s.endpoints);
}

}  // namespace
}  // namespace airbrush
