// `--vector-shading fills` and `tones[:N]`: the shading as closed, filled paths, checked as a user would:
// rasterized by librsvg against the PNG render of the same view, and parsed as Inkscape would read it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "airbrush/image/color.h"
#include "airbrush/image/image_io.h"
#include "render_support.h"
#include "vector_test_support.h"

namespace airbrush {
namespace {

namespace fs = std::filesystem;
using test::have, test::head_mesh, test::q, test::render, test::run, test::svg_layers;

std::vector<std::uint8_t> covered(const Image& image) {
  std::vector<std::uint8_t> mask(image.pixels.size());
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = image.pixels[i].w >= 0.5f;
  return mask;
}

// The mask less its outermost pixels (those with a 4-neighbour outside).
std::vector<std::uint8_t> eroded(const std::vector<std::uint8_t>& mask, int w, int h) {
  std::vector<std::uint8_t> out(mask.size(), 0);
  for (int y = 1; y + 1 < h; ++y)
    for (int x = 1; x + 1 < w; ++x) {
      const std::size_t i = std::size_t(y) * w + x;
      out[i] = mask[i] && mask[i - 1] && mask[i + 1] && mask[i - w] && mask[i + w];
    }
  return out;
}

// The widest hole: of the 4-connected pieces of `hole`, the largest of their bounding boxes' smaller sides.
int widest_hole(const std::vector<std::uint8_t>& hole, int w, int h) {
  std::vector<std::uint8_t> seen(hole.size(), 0);
  int widest = 0;
  for (std::size_t seed = 0; seed < hole.size(); ++seed) {
    if (!hole[seed] || seen[seed]) continue;
    int x0 = w, x1 = -1, y0 = h, y1 = -1;
    std::vector<std::size_t> todo{seed};
    seen[seed] = 1;
    while (!todo.empty()) {
      const std::size_t i = todo.back();
      todo.pop_back();
      const int x = static_cast<int>(i % w), y = static_cast<int>(i / w);
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      for (const std::size_t j : {i - 1, i + 1, i - w, i + w})
        if (j < hole.size() && hole[j] && !seen[j]) seen[j] = 1, todo.push_back(j);
    }
    widest = std::max(widest, std::min(x1 - x0, y1 - y0) + 1);
  }
  return widest;
}

TEST(VectorRegions, FillsTileTheFigureTheRenderCoversAndComeFirst) {
  if (!have("rsvg-convert")) GTEST_SKIP() << "rsvg-convert (librsvg2-bin) is not installed";
  const fs::path dir = test::output_dir("vector_fills");
  const std::string view = (head_mesh().empty() ? std::string("builtin:head") : q(head_mesh())) +
                           " --size 256x320 --background transparent";
  render(view + " --no-lines -o " + q(dir / "head.png"));  // the figure: its surface alone
  render(view + " --no-lines --vector-shading fills -o " + q(dir / "fills.svg"));
  render(view + " --vector-shading fills -o " + q(dir / "drawing.svg"));
  ASSERT_TRUE(run("rsvg-convert " + q(dir / "fills.svg") + " -o " + q(dir / "fills_svg.png")));
  const Image raster = read_image((dir / "head.png").string()),
              fills = read_image((dir / "fills_svg.png").string());
  ASSERT_EQ(fills.width, raster.width);
  ASSERT_EQ(fills.height, raster.height);
  const auto figure = covered(raster), filled = covered(fills);
  const double score = test::iou(figure, filled);
  EXPECT_GE(score, 0.99) << "the fills, rasterized by librsvg, against the render's figure";
  std::vector<std::uint8_t> hole(figure.size());
  const auto inside = eroded(figure, raster.width, raster.height);
  for (std::size_t i = 0; i < hole.size(); ++i) hole[i] = inside[i] && !filled[i];
  const int widest = widest_hole(hole, raster.width, raster.height);
  EXPECT_LE(widest, 1) << "no hole wider than a pixel inside the figure";
  std::cout << "[ fills ] iou " << score << ", widest hole " << widest << " px\n";

  const nlohmann::json j = svg_layers(dir / "drawing.svg");
  EXPECT_EQ(j["images"], 0) << "no embedded picture";
  const auto& layers = j["layers"];
  ASSERT_GE(layers.size(), 3u);
  EXPECT_EQ(layers[0]["label"], "0 fills");
  ASSERT_GE(layers[0]["paths"].size(), 1u);
  for (const auto& p : layers[0]["paths"]) {
    EXPECT_EQ(p["rings"], p["rings_closed"]) << "every ring of a fill closes";
    EXPECT_EQ(p["fill"], p["stroke"]) << "the hairline edge is the fill's own color";
  }
  for (std::size_t i = 1; i < layers.size(); ++i) {
    const std::string label = layers[i]["label"];
    EXPECT_EQ(label.substr(0, label.find(' ')), std::to_string(i)) << "then the strokes, by kind: " << label;
  }
}

double mean_error_inside(const Image& a, const Image& b) {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    if (a.pixels[i].w < 0.5f) continue;
    const glm::vec3 d =
        glm::abs(linear_to_srgb(glm::vec3(a.pixels[i])) - linear_to_srgb(glm::vec3(b.pixels[i])));
    sum += (d.x + d.y + d.z) / 3.0, ++n;
  }
  return n ? 255.0 * sum / double(n) : 1e9;
}

TEST(VectorRegions, SoftenedTonesReproduceTheRenderOnThreeMeshes) {
  AIRBRUSH_REQUIRE_SHARED_DATA();
  if (test::kUnderSanitizers)
    GTEST_SKIP()
        << "a quality measure on three large meshes: the Release suite runs it (the tones' code runs "
           "under the sanitizers in APdfOfTonesShowsTheRender and the vector tests)";
  if (!have("rsvg-convert")) GTEST_SKIP() << "rsvg-convert (librsvg2-bin) is not installed";
  const fs::path dir = test::output_dir("vector_tones");
  for (const char* name :
       {"leeperrysmith_head.glb", "demosthenes_bust_lowres.obj", "makehuman_base_hm08.obj"}) {
    const fs::path mesh = test::shared_data() / "meshes/human" / name;
    if (!fs::exists(mesh)) GTEST_SKIP() << mesh << " is absent";
    const std::string view = q(mesh) + " --size 320x400 --background transparent --no-lines";
    const fs::path png = dir / (std::string(name) + ".png"), svg = dir / (std::string(name) + ".svg"),
                   embedded = dir / (std::string(name) + "_embed.svg");
    render(view + " -o " + q(png));
    render(view + " --vector-shading tones:8 --vector-soften 1.5 -o " + q(svg));
    render(view + " -o " + q(embedded));
    ASSERT_TRUE(run("rsvg-convert " + q(svg) + " -o " + q(dir / (std::string(name) + "_svg.png"))));
    const Image raster = read_image(png.string()),
                drawing = read_image((dir / (std::string(name) + "_svg.png")).string());
    ASSERT_EQ(drawing.width, raster.width);
    const double error = mean_error_inside(raster, drawing);
    EXPECT_LE(error, 6.0) << name << ": tones:8 softened 1.5 px against the render, in 1/255 of sRGB";
    const nlohmann::json j = svg_layers(svg);
    EXPECT_EQ(j["layers"][0]["label"], "0 tones");
    for (std::size_t l = 1; l < j["layers"].size(); ++l)
      EXPECT_EQ(j["layers"][l]["paths"].size(), 0u) << "no lines: the tones alone";
    EXPECT_EQ(j["layers"][0]["filter"], "url(#soften)");
    EXPECT_EQ(j["images"], 0);
    if (std::string(name) == "leeperrysmith_head.glb" && have("chromium")) {  // and in a browser
      const fs::path shot = dir / "chromium.png";
      ASSERT_TRUE(test::chromium_screenshot(svg, shot, raster.width, raster.height));
      const Image browser = read_image(shot.string());
      ASSERT_EQ(browser.width, raster.width);
      const double in_browser = mean_error_inside(raster, browser);
      EXPECT_LE(in_browser, 6.0) << "Chromium shows the softened tones as the render (over white)";
      std::cout << "[ tones ] in Chromium: mean error " << in_browser << "/255\n";
    }
    std::cout << "[ tones ] " << name << ": mean error " << error << "/255, "
              << j["layers"][0]["paths"].size() << " paths, " << fs::file_size(svg) / 1024 << " KB against "
              << fs::file_size(embedded) / 1024 << " KB with the picture embedded\n";
  }
}

TEST(VectorRegions, APdfOfTonesShowsTheRender) {
  if (!have("pdftoppm")) GTEST_SKIP() << "poppler-utils is not installed";
  const fs::path dir = test::output_dir("vector_tones_pdf");
  const std::string view = "builtin:head --size 240x300 --no-lines";  // over the look's background
  render(view + " -o " + q(dir / "head.png"));
  render(view + " --vector-shading tones -o " + q(dir / "head.pdf"));
  ASSERT_TRUE(run("pdftoppm -png -r 72 -singlefile " + q(dir / "head.pdf") + " " + q(dir / "page")));
  const Image page = read_image((dir / "page.png").string()), png = read_image((dir / "head.png").string());
  ASSERT_EQ(page.width, png.width);
  // The PNG is opaque: the whole page is compared, the look's background (a rectangle) with it.
  EXPECT_LE(mean_error_inside(png, page), 6.0) << "tones:8, unsoftened, in 1/255 of sRGB";
  EXPECT_LE(glm::length(glm::vec3(page.pixels[0]) - glm::vec3(png.pixels[0])), 0.01f) << "the background";
}

}  // namespace
}  // namespace airbrush
