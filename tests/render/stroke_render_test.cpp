// The strokes line method: smooth, even, tapered strokes, and the same lines as the edge-by-edge method.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numeric>
#include <string>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "airbrush/geometry/procedural.h"
#include "airbrush/look/look.h"
#include "airbrush/shading/sphere_map.h"
#include "render_support.h"

namespace airbrush {
namespace {

using test::luminance;

using test::bounding_sphere;
using test::mesh_of;

// A flat light-grey surface on a white ground, one black line style for every kind, no blur: whatever a
// line darkens is the line.
Look flat_look() {
  Look look = default_look();
  look.post.rim.reset();
  look.blur_pixels = 0.0f;
  look.background = glm::vec3(1.0f);
  for (LineStyle& s : look.lines) s = LineStyle{true, glm::vec3(0.0f), 3.0f, 0.9f, 0.6f};
  return look;
}

SphereMap flat_map() {
  return make_sphere_map(64, Parameterization::orthographic,
                         [](const glm::vec3&) { return glm::vec3(0.8f); });
}

Image render(Renderer& r, const MeshTopology& t, const CameraParams& cp, int size, bool lines,
             LineMethod method = LineMethod::strokes) {
  FrameSettings f;
  f.lines = lines;
  f.blur = false;
  f.method = method;
  f.camera = frame_camera(cp, bounding_sphere(t), size, size);
  return r.render(f);
}

// How much the lines darken each pixel: the view rendered without lines, then with them (in that order,
// so that the renderer's stats are the frame with lines).
std::vector<float> darkness_of_lines(Renderer& r, const MeshTopology& t, const CameraParams& cp, int size) {
  const Image without = render(r, t, cp, size, false);
  const Image with = render(r, t, cp, size, true);
  std::vector<float> d(with.pixels.size());
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = luminance(without.pixels[i]) - luminance(with.pixels[i]);
  return d;
}

TEST(StrokeRender, ASpheresContourIsEvenAllAround) {
  test::gl();
  auto sphere = mesh_of("builtin:sphere:128");
  Renderer r(sphere);
  r.set_map(flat_map());
  r.set_style(flat_look());
  CameraParams cp;
  cp.orthographic = true;
  const int size = 512;
  const std::vector<float> d = darkness_of_lines(r, sphere->topology(), cp, size);
  EXPECT_EQ(r.stats().strokes_per_kind[static_cast<std::size_t>(StrokeKind::contour)], 1u);
  // The darkness summed over 10-degree wedges of the annulus around the contour.
  const float c = 0.5f * size, radius = c / 1.15f;  // the default margin
  std::vector<double> wedge(36, 0.0);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const float dx = float(x) + 0.5f - c, dy = float(y) + 0.5f - c;
      if (std::abs(std::hypot(dx, dy) - radius) > 6.0f) continue;
      const double angle = std::atan2(dy, dx) + M_PI;
      wedge[std::min(35, int(angle / (2.0 * M_PI) * 36.0))] += d[std::size_t(y) * size + x];
    }
  const double mean = std::accumulate(wedge.begin(), wedge.end(), 0.0) / 36.0;
  double var = 0.0;
  for (double w : wedge) var += (w - mean) * (w - mean);
  const double cv = std::sqrt(var / 36.0) / mean;
  std::cout << "darkness along the contour: mean " << mean << " per wedge, coefficient of variation " << cv
            << "\n";
  EXPECT_GT(mean, 10.0);
  EXPECT_LE(cv, 0.03);
}

TEST(StrokeRender, EachFrameIsItsOwnThoughItsChainsAreFoundDuringTheSurfacePassAndItsLayersKeptZero) {
  // The view's chains are searched on another thread while the surface is drawn, and each stroke layer is
  // left zero by the lay-over that reads it: frames of other views, sizes and line methods, frames without
  // lines and bare frames in between leave nothing of theirs in the next one's strokes or pixels.
  test::gl();
  // A light head (each frame's work in turn) and a dense one (over the renderer's 200k faces: the chains
  // and the shade pass's tiles found on side threads).
  for (const std::string spec : {"builtin:head:48", "builtin:head:128"}) {
    auto head = mesh_of(spec);
    if (spec.ends_with("128")) ASSERT_GT(head->topology().face_count(), 200000u);
    Renderer turning(head);
    turning.set_map(flat_map()), turning.set_style(flat_look());
    struct Step {
      float degrees;
      bool lines, bare;
      LineMethod method;
      int size;
    };
    const auto frame = [&](const Step& step) {
      CameraParams cp;
      const float a = glm::radians(step.degrees);
      cp.view_dir = glm::vec3(std::sin(a), 0.0f, -std::cos(a));
      FrameSettings f;
      f.lines = step.lines, f.bare = step.bare, f.blur = false;
      f.method = step.method;
      f.camera = frame_camera(cp, bounding_sphere(head->topology()), step.size, step.size);
      return f;
    };
    const LineMethod strokes = LineMethod::strokes;
    const Step steps[] = {{0, true, false, strokes, 320},
                          {60, true, false, strokes, 320},
                          {120, false, false, strokes, 320},
                          {90, true, true, strokes, 320},
                          {30, true, false, strokes, 320},
                          {30, true, false, strokes, 320},
                          {45, true, false, LineMethod::stencil, 320},
                          {45, true, false, strokes, 320},
                          {10, true, false, strokes, 256},
                          {70, true, false, strokes, 320}};
    for (const Step& step : steps) {
      const Image got_image = turning.render(frame(step));
      if (!step.lines || step.bare || step.method != strokes) continue;
      Renderer alone(head);
      alone.set_map(flat_map()), alone.set_style(flat_look());
      const Image expected_image = alone.render(frame(step));
      const std::vector<Stroke>& got = turning.view_strokes();
      const std::vector<Stroke>& expected = alone.view_strokes();
      ASSERT_FALSE(expected.empty());
      ASSERT_EQ(got.size(), expected.size()) << step.degrees << " degrees";
      for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_EQ(got[i].kind, expected[i].kind);
        EXPECT_EQ(got[i].points, expected[i].points)
            << "stroke " << i << " at " << step.degrees << " degrees";
      }
      EXPECT_EQ(got_image.pixels, expected_image.pixels)
          << spec << ", " << step.degrees << " degrees, " << step.size << " pixels";
    }
  }
}

TEST(StrokeRender, AOneSidedContourFadesIntoTheSurface) {
  test::gl();
  auto sphere = mesh_of("builtin:sphere:96");
  Renderer r(sphere);
  r.set_map(flat_map());
  Look look = flat_look();
  CameraParams cp;
  cp.orthographic = true;
  const int size = 400;
  const float c = 0.5f * size, radius = c / 1.15f;
  // The darkness-weighted mean distance of the line from the contour circle: 0 when centred on it, about
  // half the width inside when one-sided.
  auto offset = [&](bool one_sided) {
    look.strokes.one_sided_contours = one_sided;
    r.set_style(look);
    const std::vector<float> d = darkness_of_lines(r, sphere->topology(), cp, size);
    double sum = 0.0, weight = 0.0;
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const float dist = std::hypot(float(x) + 0.5f - c, float(y) + 0.5f - c) - radius;
        const float w = std::max(0.0f, d[std::size_t(y) * size + x]);
        if (std::abs(dist) < 8.0f) sum += w * dist, weight += w;
      }
    return sum / weight;
  };
  const double centred = offset(false), inside = offset(true);
  std::cout << "mean offset from the contour: centred " << centred << " px, one-sided " << inside << " px\n";
  EXPECT_NEAR(centred, 0.0, 0.35);
  EXPECT_LT(inside, -0.5);  // width 3: most of the line inside
}

// A folded sheet: two planes meeting at a 45-degree ridge along x (from -2 to 2), seen from above.
std::shared_ptr<const MeshData> ridge_sheet() {
  return test::folded_sheet(0.3927f);
}

TEST(StrokeRender, AnOpenStrokeTapersToNothingAtItsEnds) {
  test::gl();
  auto sheet = ridge_sheet();
  Renderer r(sheet);
  r.set_map(flat_map());
  Look look = flat_look();
  for (LineKind k : {LineKind::boundary, LineKind::contour_warm, LineKind::contour_cool})
    look.line(k).enabled = false;
  look.crease_degrees = 30.0f;
  look.strokes.taper_pixels = 20.0f;
  r.set_style(look);
  CameraParams cp;
  cp.orthographic = true;
  const int size = 400;
  const std::vector<float> d = darkness_of_lines(r, sheet->topology(), cp, size);
  EXPECT_EQ(r.stats().strokes_per_kind[static_cast<std::size_t>(StrokeKind::ridge)], 1u);
  // Column sums of the darkness over the rows around the ridge.
  std::vector<double> column(size, 0.0);
  for (int y = size / 2 - 8; y < size / 2 + 8; ++y)
    for (int x = 0; x < size; ++x) column[x] += d[std::size_t(y) * size + x];
  const double peak = *std::max_element(column.begin(), column.end());
  ASSERT_GT(peak, 1.0);
  // The ridge's ends on screen: the sheet's bounding sphere (radius sqrt(5) with the fold) fills the image
  // less the margin.
  const double scale = 0.5 * size / (std::sqrt(4.0 + 1.0 + std::pow(std::tan(0.3927), 2)) * 1.15);
  const int left = int(std::floor(0.5 * size - 2.0 * scale)),
            right = int(std::ceil(0.5 * size + 2.0 * scale));
  for (int x : {left, left + 1, right - 1, right})
    EXPECT_LE(column[x], 0.1 * peak) << "column " << x << " of " << size << ", peak " << peak;
  EXPECT_GE(column[size / 2], 0.9 * peak);
}

TEST(StrokeRender, PolygonalStrokesCoverWhatTheEdgeByEdgeMethodDraws) {
  test::gl();
  for (const char* mesh : {"builtin:sphere:64", "builtin:torus:24"}) {
    auto t = mesh_of(mesh);
    Renderer r(t);
    r.set_map(flat_map());
    Look look = flat_look();
    look.crease_degrees = 25.0f;
    // As a version 1 look draws: polygonal silhouettes, no hysteresis, taper or minimum length.
    look.strokes.smooth_contours = false;
    look.strokes.crease_low_degrees = look.crease_degrees;
    look.strokes.taper_pixels = look.strokes.min_length_pixels = 0.0f;
    r.set_style(look);
    CameraParams cp;
    cp.view_dir = glm::normalize(glm::vec3(0.2f, -0.3f, -1.0f));
    const Image none = render(r, t->topology(), cp, 384, false);
    const auto edges =
        test::difference_mask(render(r, t->topology(), cp, 384, true, LineMethod::cpu), none, 0.1f);
    const auto strokes =
        test::difference_mask(render(r, t->topology(), cp, 384, true, LineMethod::strokes), none, 0.1f);
    const double overlap = test::iou(edges, strokes);
    std::cout << mesh << ": IoU(cpu, strokes) = " << overlap << "\n";
    EXPECT_GE(overlap, 0.85) << mesh;
  }
}

}  // namespace
}  // namespace airbrush

namespace airbrush {
namespace {

TEST(StrokeRender, HiddenLinesAreDrawnFaintOrDashedOnRequest) {
  test::gl();
  auto torus = mesh_of("builtin:torus:48");
  Renderer r(torus);
  r.set_map(flat_map());
  CameraParams cp;
  cp.orthographic = true;
  cp.view_dir = glm::vec3(0.0f, -0.5f, -1.0f);  // part of the inner contour lies behind the tube
  auto total_darkness = [&](float hidden_opacity, float dash) {
    Look look = flat_look();
    look.strokes.hidden_opacity = hidden_opacity;
    look.strokes.hidden_dash_pixels = dash;
    r.set_style(look);
    const std::vector<float> d = darkness_of_lines(r, torus->topology(), cp, 256);
    double sum = 0;
    for (float v : d) sum += std::max(v, 0.0f);
    return sum;
  };
  const double none = total_darkness(0.0f, 0.0f), solid = total_darkness(1.0f, 0.0f),
               dashed = total_darkness(1.0f, 10.0f);
  const double hidden_solid = solid - none, hidden_dashed = dashed - none;
  EXPECT_GT(hidden_solid, 0.01 * none) << "the hidden parts show when asked for";
  std::cout << "[ hidden ] solid " << hidden_solid << ", dashed " << hidden_dashed << " (visible " << none
            << ")\n";
  // Dashes are on for 60% of their period (their ends softened): a little over half the ink.
  EXPECT_GT(hidden_dashed, 0.4 * hidden_solid);
  EXPECT_LT(hidden_dashed, 0.8 * hidden_solid);
}

}  // namespace
}  // namespace airbrush
