// Strokes as a layered vector drawing: layers, outlines, centerlines, opacity matching, SVG and PDF bytes.
#include "airbrush/vector/vector_drawing.h"
#include "airbrush/look/look.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "../test_support.h"
#include "airbrush/image/color.h"
#include "airbrush/look/look_strokes.h"
#include "airbrush/vector/pdf_writer.h"
#include "airbrush/vector/svg_writer.h"
#include "airbrush/vector/vector_file.h"

namespace airbrush {
namespace {

// A horizontal open contour stroke from x = 20 to 220 at y = 50, its warm weight from `w0` to `w1`.
Stroke straight_stroke(float w0, float w1) {
  Stroke s;
  s.kind = StrokeKind::contour;
  for (int i = 0; i <= 100; ++i) {
    const float t = i / 100.0f;
    s.points.emplace_back(20.0f + 200.0f * t, 50.0f, 3.0f, w0 + (w1 - w0) * t);
  }
  return s;
}

const VectorLayer* layer_named(const VectorDrawing& d, const std::string& name) {
  for (const VectorLayer& l : d.layers)
    if (l.name == name) return &l;
  return nullptr;
}

float vertical_extent(const VectorPath& p) {
  float lo = 1e9f, hi = -1e9f;
  for (const glm::vec2& q : p.points) lo = std::min(lo, q.y), hi = std::max(hi, q.y);
  return hi - lo;
}

TEST(VectorDrawing, OneNumberedLayerPerKindTheLookDrawsInDrawingOrder) {
  Look look = default_look();
  look.strokes.suggestive.enabled = true;
  VectorOptions options;
  options.hidden = true;
  const VectorDrawing d = make_vector_drawing({}, look, 3.0f, 64, 48, options);
  std::vector<std::string> labels;
  for (const VectorLayer& l : d.layers) labels.push_back(l.label);
  const std::vector<std::string> expected = {"1 valley",       "2 ridge",        "3 suggestive",
                                             "4 contour_cool", "5 contour_warm", "6 boundary",
                                             "7 nonmanifold",  "8 hidden"};
  EXPECT_EQ(labels, expected);
  EXPECT_TRUE(d.layers.back().dashed);
  EXPECT_FALSE(d.shading.has_value());
  // Polygonal silhouettes instead of smooth contours go to the same layers: one style, one name.
  look.strokes.smooth_contours = false;
  std::vector<std::string> polygonal;
  for (const VectorLayer& l : make_vector_drawing({}, look, 3.0f, 64, 48, options).layers)
    polygonal.push_back(l.label);
  EXPECT_EQ(polygonal, expected);
}

TEST(VectorDrawing, OutlinesKeepTheWidthTheSoftProfileAndTheTaper) {
  const Look look = default_look();
  const LineStyle& cool = look.line(LineKind::contour_cool);
  const VectorDrawing d = make_vector_drawing({straight_stroke(0.0f, 0.0f)}, look, 3.0f, 240, 100, {});
  const VectorLayer* layer = layer_named(d, "contour_cool");
  ASSERT_NE(layer, nullptr);
  ASSERT_EQ(layer_named(d, "contour_warm")->paths.size(), 0u) << "a cool stroke stays in the cool layer";
  ASSERT_GE(layer->paths.size(), 3u);
  ASSERT_EQ(layer->paths.size() % 3, 0u) << "three nested outlines per piece";
  // The middle piece (full strength): nested bands, the outer within the line's width and its fringe.
  const std::size_t mid = (layer->paths.size() / 3 / 2) * 3;
  const float outer = vertical_extent(layer->paths[mid]), middle = vertical_extent(layer->paths[mid + 1]),
              inner = vertical_extent(layer->paths[mid + 2]);
  EXPECT_GT(outer, middle);
  EXPECT_GT(middle, inner);
  EXPECT_LE(outer, cool.width + 2.0f);
  EXPECT_GE(outer, cool.width * (1.0f - cool.softness));
  // Inside all three, the line's opacity, as the renderer draws it.
  float clear = 1.0f;
  for (int k = 0; k < 3; ++k) clear *= 1.0f - layer->paths[mid + k].opacity;
  EXPECT_NEAR(1.0f - clear, cool.opacity, 1.0f / 16.0f);
  for (const VectorPath& p : layer->paths) {
    EXPECT_TRUE(p.closed);
    EXPECT_EQ(p.width, 0.0f) << "filled";
  }
  // Tapered: the pieces at the ends are fainter than the middle.
  EXPECT_LT(layer->paths.front().opacity, layer->paths[mid].opacity);
  EXPECT_LT(layer->paths[layer->paths.size() - 3].opacity, layer->paths[mid].opacity);
}

TEST(VectorDrawing, WarmToCoolAlongAStrokeInStepsAndCenterlinesCutAtTheCrossing) {
  const Look look = default_look();
  const Stroke s = straight_stroke(0.0f, 1.0f);
  const VectorDrawing outline = make_vector_drawing({s}, look, 3.0f, 240, 100, {});
  const VectorLayer *cool = layer_named(outline, "contour_cool"),
                    *warm = layer_named(outline, "contour_warm");
  ASSERT_GT(cool->paths.size(), 0u);
  ASSERT_GT(warm->paths.size(), 0u);
  const glm::vec3 cool_color = look.line(LineKind::contour_cool).color,
                  warm_color = look.line(LineKind::contour_warm).color;
  auto nearer_warm = [&](const glm::vec3& c) {
    return glm::length(c - warm_color) < glm::length(c - cool_color);
  };
  for (const VectorPath& p : cool->paths) EXPECT_FALSE(nearer_warm(p.color));
  for (const VectorPath& p : warm->paths)
    EXPECT_TRUE(nearer_warm(p.color) || p.color == 0.5f * (cool_color + warm_color));

  VectorOptions centerline;
  centerline.strokes = VectorStrokes::centerline;
  const VectorDrawing lines = make_vector_drawing({s}, look, 3.0f, 240, 100, centerline);
  cool = layer_named(lines, "contour_cool"), warm = layer_named(lines, "contour_warm");
  ASSERT_EQ(cool->paths.size(), 1u);
  ASSERT_EQ(warm->paths.size(), 1u);
  const VectorPath &c = cool->paths[0], &w = warm->paths[0];
  EXPECT_EQ(c.width, look.line(LineKind::contour_cool).width);
  EXPECT_EQ(c.color, cool_color);
  EXPECT_EQ(w.color, warm_color);
  // They meet where the warm weight is 1/2, the middle of the stroke: together, the whole of it.
  const bool c_ends_there =
      std::abs(c.points.back().x - 120.0f) < 0.01f || std::abs(c.points.front().x - 120.0f) < 0.01f;
  EXPECT_TRUE(c_ends_there);
  EXPECT_NEAR(pen_travel(lines).pen_down_px, 200.0, 0.01);
}

TEST(VectorDrawing, OpacityMatchesTheRenderersLinearBlendOverThePicture) {
  const Look look = default_look();
  Image picture(240, 100, glm::vec4(0.6f, 0.5f, 0.45f, 1.0f));
  VectorOptions centerline;
  centerline.strokes = VectorStrokes::centerline;
  centerline.shading = VectorShading::none;
  const VectorDrawing d =
      make_vector_drawing({straight_stroke(0.0f, 0.0f)}, look, 3.0f, 240, 100, centerline, &picture);
  EXPECT_FALSE(d.shading.has_value()) << "not embedded";
  const VectorPath& p = layer_named(d, "contour_cool")->paths.at(0);
  const LineStyle& style = look.line(LineKind::contour_cool);
  EXPECT_LT(p.opacity, style.opacity) << "sRGB blending of a dark line looks heavier: a lower opacity";
  auto luminance = [](glm::vec3 c) { return glm::dot(c, glm::vec3(0.2126f, 0.7152f, 0.0722f)); };
  const float below = luminance(glm::vec3(picture.pixels[0])), line = luminance(style.color);
  const float renderer = linear_to_srgb(style.opacity * line + (1 - style.opacity) * below);
  const float viewer = p.opacity * linear_to_srgb(line) + (1 - p.opacity) * linear_to_srgb(below);
  EXPECT_NEAR(viewer, renderer, 1e-3f);
}

TEST(VectorDrawing, SvgAndPdfBytes) {
  const Look look = default_look();
  Image picture(240, 100, glm::vec4(0.6f, 0.5f, 0.45f, 1.0f));
  const VectorDrawing d =
      make_vector_drawing({straight_stroke(0.0f, 1.0f)}, look, 3.0f, 240, 100, {}, &picture);
  ASSERT_TRUE(d.shading.has_value());
  const std::string svg = svg_text(d);
  EXPECT_NE(svg.find("viewBox=\"0 0 240 100\""), std::string::npos);
  EXPECT_NE(svg.find("inkscape:groupmode=\"layer\" id=\"layer0-shading\" inkscape:label=\"0 shading\""),
            std::string::npos);
  EXPECT_NE(svg.find("xlink:href=\"data:image/png;base64,iVBORw0KGgo"), std::string::npos) << "a PNG";
  EXPECT_NE(svg.find("inkscape:label=\"4 contour_warm\""), std::string::npos);
  EXPECT_EQ(svg.find("e+"), std::string::npos) << "no exponents in coordinates";
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  const std::string pdf = pdf_bytes(d, "test.pdf");
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  EXPECT_NE(pdf.find("/MediaBox [ 0 0 240 100 ]"), std::string::npos);
  EXPECT_NE(pdf.find("%%EOF"), std::string::npos);
}

TEST(VectorDrawing, PdfsAreTheSameBytesWithSourceDateEpoch) {
  const VectorDrawing d =
      make_vector_drawing({straight_stroke(0.0f, 1.0f)}, default_look(), 3.0f, 240, 100, {});
  ASSERT_EQ(setenv("SOURCE_DATE_EPOCH", "1766273400", 1), 0);  // 2025-12-20 23:30:00 UTC
  const std::string first = pdf_bytes(d, "a.pdf");
  EXPECT_EQ(first, pdf_bytes(d, "a.pdf"));
  EXPECT_NE(first.find("/CreationDate (20251220233000Z)"), std::string::npos);
  for (const char* bad : {"", "soon", "-1", "12e3", "99999999999999999999"}) {
    ASSERT_EQ(setenv("SOURCE_DATE_EPOCH", bad, 1), 0);
    try {
      pdf_bytes(d, "a.pdf");
      ADD_FAILURE() << "SOURCE_DATE_EPOCH='" << bad << "' was taken";
    } catch (const Error& e) {
      EXPECT_EQ(e.where(), "SOURCE_DATE_EPOCH") << e.what();
    }
  }
  ASSERT_EQ(unsetenv("SOURCE_DATE_EPOCH"), 0);
  EXPECT_NE(pdf_bytes(d, "a.pdf").find("/CreationDate (D:"), std::string::npos) << "dated now without it";
}

TEST(VectorDrawing, FilesReplaceTheOldFileRatherThanWritingIntoIt) {
  const auto dir = test::output_dir("vector_replace");
  const VectorDrawing d =
      make_vector_drawing({straight_stroke(0.0f, 1.0f)}, default_look(), 3.0f, 240, 100, {});
  for (const char* name : {"a.svg", "a.pdf"})
    test::expect_save_replaces(dir / name, [&] { write_vector_file(d, (dir / name).string()); });
}

TEST(VectorDrawing, StrokeStylesParse) {
  EXPECT_EQ(parse_vector_strokes("centerline", "--vector-strokes"), VectorStrokes::centerline);
  EXPECT_STREQ(vector_strokes_name(VectorStrokes::outline), "outline");
  try {
    parse_vector_strokes("dotted", "--vector-strokes");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("--vector-strokes"), std::string::npos);
  }
}

// The key an Error::in_field names, or "" when `request` is taken.
std::string refused_key(const VectorRequest& request) {
  try {
    check_vector_request(request);
    return "";
  } catch (const Error& e) {
    return e.where();
  }
}

TEST(VectorDrawing, ShadingRequestsParseAndWhatDoesNotApplyIsRefused) {
  EXPECT_EQ(check_vector_request({}).shading, VectorShading::embed);
  EXPECT_EQ(check_vector_request({"fills"}).shading, VectorShading::fills);
  const VectorOptions tones = check_vector_request({"tones"});
  EXPECT_EQ(tones.shading, VectorShading::tones);
  EXPECT_EQ(tones.tone_levels, 8) << "the default";
  EXPECT_EQ(check_vector_request({"tones:12"}).tone_levels, 12);
  VectorRequest soft{"tones:4"};
  soft.soften_pixels = 1.5f;
  EXPECT_FLOAT_EQ(check_vector_request(soft).soften_pixels, 1.5f);
  for (const char* bad : {"tones:1", "tones:65", "tones:", "tones:8x", "fills:3", "embed:2", "tone", "Fills"})
    EXPECT_EQ(refused_key({bad}), "vector_shading") << bad;
  VectorRequest hard{"fills"};
  hard.soften_pixels = 1.0f;
  EXPECT_EQ(refused_key(hard), "vector_soften") << "soften is for tones";
  soft.soften_pixels = 21.0f;
  EXPECT_EQ(refused_key(soft), "vector_soften");
  soft.soften_pixels = 2.0f;
  EXPECT_NO_THROW(check_vector_file_options(check_vector_request(soft), "a.svg"));
  EXPECT_THROW(check_vector_file_options(check_vector_request(soft), "a.PDF"), Error)
      << "a PDF has no filters";
}

TEST(VectorDrawing, RegionsAreWrittenUnderTheStrokesAsClosedRingsInSvgAndPdf) {
  VectorDrawing d = make_vector_drawing({straight_stroke(0.0f, 1.0f)}, default_look(), 3.0f, 240, 100, {});
  d.shading.reset();
  VectorLayer regions;
  regions.label = "0 tones", regions.name = "tones", regions.soften = 1.5f;
  VectorPath square;  // a square with a square hole
  square.closed = square.edge = true;
  square.color = glm::vec3(0.5f);
  square.points = {{10, 10}, {90, 10}, {90, 90}, {10, 90}, {30, 30}, {30, 70}, {70, 70}, {70, 30}};
  square.ring_starts = {4};
  regions.paths.push_back(square);
  regions.clip = square;
  d.regions = regions;
  const std::string svg = svg_text(d);
  const std::size_t layer = svg.find("id=\"layer0-tones\" inkscape:label=\"0 tones\"");
  ASSERT_NE(layer, std::string::npos);
  EXPECT_LT(layer, svg.find("inkscape:label=\"1 ")) << "under the strokes";
  EXPECT_NE(svg.find("d=\"M10 10L90 10 90 90 10 90ZM30 30L30 70 70 70 70 30Z\""), std::string::npos) << svg;
  EXPECT_NE(svg.find("filter=\"url(#soften)\" clip-path=\"url(#figure-outline)\""), std::string::npos);
  EXPECT_NE(svg.find("<feGaussianBlur in=\"SourceGraphic\" stdDeviation=\"1.5\""), std::string::npos);
  EXPECT_EQ(svg.find("<image"), std::string::npos);
  const std::string pdf = pdf_bytes(d, "t.pdf");
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  const PenTravel pen = pen_travel(d);
  EXPECT_EQ(pen.region_paths, 1u);
  EXPECT_EQ(pen.region_points, 8u);
}

}  // namespace
}  // namespace airbrush
