// Stroke strips: one continuous strip per stroke, tapered at open ends, closed strokes without a seam.
#include <gtest/gtest.h>

#include <cmath>

#include "airbrush/lines/stroke_strips.h"

namespace airbrush {
namespace {

Stroke circle(int n, bool repeat_first) {
  Stroke s;
  s.closed = true;
  for (int i = 0; i < n; ++i) {
    const float a = 2.0f * 3.14159265f * float(i) / float(n);
    s.points.push_back({100.0f + 50.0f * std::cos(a), 100.0f + 50.0f * std::sin(a), 1.0f, 1.0f});
  }
  if (repeat_first) s.points.push_back(s.points.front());
  return s;
}

TEST(StrokeStrips, AClosedStrokeIsOneSeamlessUntaperedStrip) {
  StrokeStyle style;
  style.taper_pixels = 20.0f;
  for (bool repeat : {false, true}) {
    std::vector<StripVertex> v;
    ASSERT_EQ(append_stroke_strip(circle(64, repeat), style, v), 2u * 65u) << repeat;
    for (const StripVertex& x : v) EXPECT_FLOAT_EQ(x.opacity, style.warm_opacity) << repeat;
    // The last pair is the first again.
    EXPECT_EQ(v[v.size() - 2].position, v[0].position);
    EXPECT_EQ(v[v.size() - 1].position, v[1].position);
  }
}

TEST(StrokeStrips, AnOpenStrokeTapersFromNothingAndBlendsWarmToCool) {
  Stroke s;
  for (int i = 0; i <= 100; ++i) s.points.push_back({float(i), 10.0f, 1.0f, float(i) / 100.0f});
  StrokeStyle style;
  style.cool_width = 2.0f, style.warm_width = 4.0f;
  style.taper_pixels = 10.0f;
  std::vector<StripVertex> v;
  ASSERT_EQ(append_stroke_strip(s, style, v), 2u * 103u);
  EXPECT_EQ(v.front().opacity, 0.0f);
  EXPECT_EQ(v.back().opacity, 0.0f);
  const StripVertex& middle = v[2 * 51];  // point 50 (after the fringe pair)
  EXPECT_FLOAT_EQ(middle.opacity, style.cool_opacity);
  EXPECT_FLOAT_EQ(middle.half_width, 0.5f * 3.0f);  // half way from cool to warm
  EXPECT_FLOAT_EQ(middle.warm, 0.5f);
  // Straight: the strip's sides are parallel to the stroke, a half width plus a pixel of fringe away.
  EXPECT_NEAR(std::abs(middle.position.y - 10.0f), 1.5f + 1.0f, 1e-4f);
}

TEST(StrokeStrips, AnEndWhereTheStrokeGoesBehindSomethingIsNotTapered) {
  Stroke s;
  for (int i = 0; i <= 100; ++i) s.points.push_back({float(i), 10.0f, 1.0f, 1.0f});
  s.cut_end = true;
  StrokeStyle style;
  style.taper_pixels = 10.0f;
  std::vector<StripVertex> v;
  append_stroke_strip(s, style, v);
  EXPECT_EQ(v.front().opacity, 0.0f);                     // the line's own end: tapered
  EXPECT_FLOAT_EQ(v.back().opacity, style.warm_opacity);  // where it is cut: full
}

TEST(StrokeStrips, WidthByDepthWidensNearerPoints) {
  Stroke s;
  for (int i = 0; i <= 10; ++i) s.points.push_back({float(10 * i), 10.0f, 2.0f + 0.2f * float(i), 1.0f});
  StrokeStyle style;
  style.width_by_depth = 1.0f;
  style.depth_reference = 3.0f;
  std::vector<StripVertex> v;
  append_stroke_strip(s, style, v);
  // Point i is pair i + 1 (after the fringe): depth 2 is 1.5 times the width of depth 3, depth 4 0.75 times.
  EXPECT_FLOAT_EQ(v[2].half_width, 0.5f * style.warm_width * 1.5f);
  EXPECT_FLOAT_EQ(v[2 * 6].half_width, 0.5f * style.warm_width);
  EXPECT_FLOAT_EQ(v[2 * 11].half_width, 0.5f * style.warm_width * 0.75f);
}

TEST(StrokeStrips, WidthByCurvatureThinsTightTurns) {
  // A straight run, then a tight corner: with width by curvature the corner point is thinner, the straight
  // points keep their width.
  Stroke s;
  s.points = {{0, 0, 1, 1}, {10, 0, 1, 1}, {20, 0, 1, 1}, {20, 2, 1, 1}, {20, 12, 1, 1}};
  StrokeStyle style;
  style.width_by_curvature = 1.0f;
  std::vector<StripVertex> v;
  append_stroke_strip(s, style, v);
  EXPECT_FLOAT_EQ(v[2 * 2].half_width, 0.5f * style.warm_width);   // point 1: straight
  EXPECT_LT(v[2 * 3].half_width, 0.5f * 0.5f * style.warm_width);  // point 2: a right angle over 6 px
}

TEST(StrokeStrips, FewerThanTwoDistinctPointsDrawNothing) {
  Stroke s;
  s.points = {{1, 1, 1, 1}, {1, 1, 1, 1}};
  std::vector<StripVertex> v;
  EXPECT_EQ(append_stroke_strip(s, StrokeStyle{}, v), 0u);
  EXPECT_TRUE(v.empty());
}

}  // namespace
}  // namespace airbrush

namespace airbrush {
namespace {

TEST(StrokeStrips, VerticesCarryTheirDistanceAlongTheStrokeForDashes) {
  Stroke s;
  for (int i = 0; i <= 10; ++i) s.points.emplace_back(10.0f + 3.0f * i, 20.0f, 1.0f, 0.5f);
  StrokeStyle style;
  style.dash_pixels = 6.0f;
  std::vector<StripVertex> strip;
  append_stroke_strip(s, style, strip);
  ASSERT_FALSE(strip.empty());
  for (std::size_t i = 0; i + 1 < strip.size(); ++i) {
    EXPECT_LE(strip[i].arc, strip[i + 1].arc) << i;
    EXPECT_EQ(strip[i].dash, 6.0f);
    EXPECT_NEAR(strip[i].arc, strip[i].position.x - 10.0f, 1e-4f) << "pixels along a straight stroke";
  }
  EXPECT_NEAR(strip.back().arc, 31.0f, 1e-4f) << "the end's fringe a pixel beyond it";
}

}  // namespace
}  // namespace airbrush
