// `airbrush render -o X.svg / X.pdf`, checked with real consumers: Python's XML parser for the layers,
// librsvg's rsvg-convert for the drawing against the raster render, poppler's pdfinfo and pdftoppm for the
// PDF, and headless Chromium for the SVG in a browser.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "../test_support.h"
#include "airbrush/image/color.h"
#include "airbrush/image/image_io.h"
#include "render_support.h"
#include "vector_test_support.h"

namespace airbrush {
namespace {

namespace fs = std::filesystem;
using test::have, test::head_mesh, test::q, test::render, test::run, test::svg_layers;

// Pixels where `a` differs from `base` by more than a tenth in some sRGB channel: the lines.
std::vector<std::uint8_t> line_mask(const Image& a, const Image& base) {
  std::vector<std::uint8_t> mask(a.pixels.size());
  for (std::size_t i = 0; i < mask.size(); ++i) {
    const glm::vec3 d =
        glm::abs(linear_to_srgb(glm::vec3(a.pixels[i])) - linear_to_srgb(glm::vec3(base.pixels[i])));
    mask[i] = std::max({d.x, d.y, d.z}) > 0.1f;
  }
  return mask;
}

double mean_difference(const Image& a, const Image& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    sum += glm::length(linear_to_srgb(glm::vec3(a.pixels[i])) - linear_to_srgb(glm::vec3(b.pixels[i])));
  return sum / double(a.pixels.size());
}

TEST(VectorExport, TheDrawingsLinesMatchTheRasterRendersLines) {
  if (!have("rsvg-convert")) GTEST_SKIP() << "rsvg-convert (librsvg2-bin) is not installed";
  std::vector<std::pair<std::string, std::string>> cases = {
      {"sphere", "builtin:sphere --size 320x320"},
      {"torus", "builtin:torus --size 320x320 --view-dir 0,-1,-1"}};
  if (!head_mesh().empty()) cases.push_back({"head", "'" + head_mesh() + "' --size 320x400"});
  const fs::path dir = test::output_dir("vector_iou");
  for (const auto& [name, view] : cases) {
    const fs::path png = dir / (name + ".png"), bare = dir / (name + "_nolines.png"),
                   svg = dir / (name + ".svg"), svg_png = dir / (name + "_svg.png");
    render(view + " --no-blur -o " + q(png));
    render(view + " --no-blur --no-lines -o " + q(bare));
    render(view + " --no-blur -o " + q(svg));
    ASSERT_TRUE(run("rsvg-convert " + q(svg) + " -o " + q(svg_png))) << name;
    const Image raster = read_image(png.string()), surface = read_image(bare.string()),
                drawing = read_image(svg_png.string());
    ASSERT_EQ(drawing.width, raster.width);
    ASSERT_EQ(drawing.height, raster.height);
    const auto raster_lines = line_mask(raster, surface), drawing_lines = line_mask(drawing, surface);
    const double score = test::iou(raster_lines, drawing_lines);
    EXPECT_GE(score, 0.9) << name << ": the SVG's lines, rasterized by librsvg, against the PNG's";
    std::cout << "[ iou ] " << name << " " << score << "\n";
    EXPECT_LT(mean_difference(drawing, raster), 0.01) << name << ": the SVG alone reproduces the render";
  }
}

TEST(VectorExport, SvgLayersParseAndTheBrowserShowsTheRender) {
  const fs::path dir = test::output_dir("vector_svg");
  const std::string mesh = head_mesh().empty() ? "builtin:head" : "'" + head_mesh() + "'";
  render(mesh + " --size 300x360 -o " + q(dir / "head.svg"));
  render(mesh + " --size 300x360 -o " + q(dir / "head.png"));
  const nlohmann::json j = svg_layers(dir / "head.svg");
  ASSERT_TRUE(j.contains("layers"));
  EXPECT_EQ(j["viewBox"], "0 0 300 360");
  const auto& layers = j["layers"];
  ASSERT_GE(layers.size(), 4u);
  EXPECT_EQ(layers[0]["label"], "0 shading");
  EXPECT_EQ(layers[0]["images"], 1);
  std::stringstream text;
  text << std::ifstream(dir / "head.svg").rdbuf();
  const std::string svg = text.str();
  for (const char* attribute : {"fill-opacity=\"", "stroke-opacity=\""})
    for (std::size_t at = svg.find(attribute); at != std::string::npos; at = svg.find(attribute, at + 1))
      EXPECT_GE(std::stod(svg.substr(at + std::strlen(attribute), 8)), 0.02) << "no invisible path";
  std::size_t paths = 0;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const std::string label = layers[i]["label"];
    EXPECT_EQ(label.substr(0, label.find(' ')), std::to_string(i)) << "layers numbered in order: " << label;
    paths += layers[i]["paths"].size();
  }
  EXPECT_GT(paths, 10u);
  bool warm = false, cool = false;
  for (const auto& l : layers)
    warm |= l["label"] == std::to_string(&l - &layers[0]) + " contour_warm",
        cool |= l["label"] == std::to_string(&l - &layers[0]) + " contour_cool";
  EXPECT_TRUE(warm && cool) << "the contour's warm and cool layers";

  if (!have("chromium")) GTEST_SKIP() << "chromium is not installed";
  const fs::path shot = dir / "chromium.png";
  ASSERT_TRUE(test::chromium_screenshot(dir / "head.svg", shot, 300, 360));
  const Image browser = read_image(shot.string()), png = read_image((dir / "head.png").string());
  ASSERT_EQ(browser.width, 300);
  ASSERT_EQ(browser.height, 360);
  EXPECT_LT(mean_difference(browser, png), 0.02) << "Chromium shows what the PNG shows";
  // Not blank: the portrait's pixels differ from its corner's.
  std::size_t differing = 0;
  for (const glm::vec4& p : browser.pixels)
    differing += glm::length(glm::vec3(p - browser.pixels[0])) > 0.05f;
  EXPECT_GT(differing, browser.pixels.size() / 10);
}

TEST(VectorExport, PdfIsOnePageOfTheImageSize) {
  if (!have("pdfinfo") || !have("pdftoppm")) GTEST_SKIP() << "poppler-utils is not installed";
  const fs::path dir = test::output_dir("vector_pdf");
  render("builtin:head --size 240x300 -o " + q(dir / "head.pdf"));
  render("builtin:head --size 240x300 -o " + q(dir / "head.png"));
  const auto info = run("pdfinfo " + q(dir / "head.pdf"));
  ASSERT_TRUE(info) << "pdfinfo opens it";
  EXPECT_NE(info->find("Pages:           1\n"), std::string::npos) << *info;
  EXPECT_NE(info->find("Page size:       240 x 300 pts"), std::string::npos) << *info;
  ASSERT_TRUE(run("pdftoppm -png -r 72 -singlefile " + q(dir / "head.pdf") + " " + q(dir / "page")));
  const Image page = read_image((dir / "page.png").string()), png = read_image((dir / "head.png").string());
  ASSERT_EQ(page.width, 240);
  EXPECT_LT(mean_difference(page, png), 0.02) << "the page shows the render";
}

// The pen-up travel of a plain nearest-neighbour order of the layer's paths, from the origin.
double nearest_neighbour(const nlohmann::json& paths) {
  std::vector<bool> done(paths.size(), false);
  double x = 0, y = 0, travel = 0;
  for (std::size_t step = 0; step < paths.size(); ++step) {
    double best = 1e300, nx = 0, ny = 0;
    std::size_t bi = 0;
    for (std::size_t i = 0; i < paths.size(); ++i) {
      if (done[i]) continue;
      const auto& p = paths[i];
      const double fx = p["first"][0], fy = p["first"][1], lx = p["last"][0], ly = p["last"][1];
      const bool closed = p["closed"];
      const double df = std::hypot(fx - x, fy - y), dl = std::hypot(lx - x, ly - y);
      if (df < best) best = df, bi = i, nx = closed ? fx : lx, ny = closed ? fy : ly;
      if (!closed && dl < best) best = dl, bi = i, nx = fx, ny = fy;
    }
    done[bi] = true, travel += best, x = nx, y = ny;
  }
  return travel;
}

double travel_in_order(const nlohmann::json& paths) {
  double x = 0, y = 0, travel = 0;
  for (const auto& p : paths) {
    travel += std::hypot(double(p["first"][0]) - x, double(p["first"][1]) - y);
    const auto& exit = p["closed"] ? p["first"] : p["last"];
    x = exit[0], y = exit[1];
  }
  return travel;
}

TEST(VectorExport, CenterlinesMergeAndKeepPenTravelShort) {
  AIRBRUSH_REQUIRE_SHARED_DATA();
  const fs::path dir = test::output_dir("vector_centerline");
  const std::string mesh =
      "'" + (test::shared_data() / "meshes/human/demosthenes_bust_lowres.obj").string() + "'";
  auto stats = [&](const std::string& extra, const fs::path& out) {
    const test::CliResult r = test::run_cli(
        "render " + mesh + " --size 800x1000 --vector-strokes centerline --stats " + extra + " -o " + q(out),
        300);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out);
  };
  const nlohmann::json unmerged = stats("--vector-merge 0", dir / "unmerged.svg");
  const nlohmann::json merged = stats("", dir / "merged.svg");
  std::cout << "[ paths ] strokes " << unmerged["paths"] << ", merged " << merged["paths"] << "; pen up "
            << merged["pen_up_px"] << " px, down " << merged["pen_down_px"] << " px\n";
  EXPECT_LT(merged["paths"].get<int>(), unmerged["paths"].get<int>()) << "strokes that meet end to end join";
  EXPECT_GT(merged["paths"].get<int>(), 10);
  EXPECT_NEAR(merged["pen_down_px"].get<double>(), unmerged["pen_down_px"].get<double>(),
              0.05 * unmerged["pen_down_px"].get<double>())
      << "merging loses no line";
  const nlohmann::json j = svg_layers(dir / "merged.svg");
  double travel = 0, nn = 0;
  std::size_t paths = 0;
  for (const auto& layer : j["layers"]) {
    travel += travel_in_order(layer["paths"]);
    nn += nearest_neighbour(layer["paths"]);
    paths += layer["paths"].size();
  }
  EXPECT_EQ(paths, merged["paths"].get<std::size_t>());
  EXPECT_NEAR(travel, merged["pen_up_px"].get<double>(), 1.0) << "the reported travel is the file's";
  // --stats per layer, as the file has them; and no path doubles back or repeats a point, merged or not.
  std::vector<std::string> labels;
  for (const auto& layer : j["layers"])
    if (layer["images"].get<int>() == 0) labels.push_back(layer["label"]);  // not the picture's layer
  std::vector<std::string> stat_labels;
  std::size_t stat_paths = 0;
  for (const auto& layer : merged["layers"])
    stat_labels.push_back(layer["layer"]), stat_paths += layer["paths"].get<std::size_t>();
  EXPECT_EQ(stat_labels, labels);
  EXPECT_EQ(stat_paths, merged["paths"].get<std::size_t>());
  EXPECT_GT(merged["lines"].get<int>(), 0) << "the strokes' points, as for a PNG";
  for (const fs::path& svg : {dir / "merged.svg", dir / "unmerged.svg"}) {
    int reversals = 0, repeats = 0;
    const nlohmann::json file = svg_layers(svg);  // kept: a loop over a temporary's member dangles
    for (const auto& layer : file["layers"])
      for (const auto& p : layer["paths"])
        reversals += p["reversals"].get<int>(), repeats += p["repeats"].get<int>();
    EXPECT_EQ(reversals, 0) << svg;
    EXPECT_EQ(repeats, 0) << svg;
  }
  std::cout << "[ pen up ] ours " << travel << " px, nearest neighbour " << nn << " px\n";
  EXPECT_LE(travel, nn + 1.0) << "no longer than a plain nearest-neighbour order";
}

TEST(VectorExport, HiddenLinesOnlyOnRequestInADashedLayer) {
  const fs::path dir = test::output_dir("vector_hidden");
  const std::string view = "builtin:torus --size 200x200 --view-dir 0,-0.5,-1";
  render(view + " -o " + q(dir / "plain.svg"));
  render(view + " --vector-hidden -o " + q(dir / "hidden.svg"));
  const nlohmann::json plain =
      svg_layers(dir / "plain.svg");  // kept: a loop over a temporary's member dangles
  for (const auto& l : plain["layers"]) EXPECT_EQ(std::string(l["label"]).find("hidden"), std::string::npos);
  const auto layers = svg_layers(dir / "hidden.svg")["layers"];
  ASSERT_FALSE(layers.empty());
  const auto& last = layers.back();
  EXPECT_EQ(last["label"], std::to_string(layers.size() - 1) + " hidden");
  EXPECT_TRUE(last["dashed"].get<bool>());
  EXPECT_GT(last["paths"].size(), 0u) << "a torus seen from above hides part of its inner contour";
}

TEST(VectorExport, TurntablesWriteOneFilePerFrameAndErrorsAreOneLine) {
  const fs::path dir = test::output_dir("vector_turntable");
  render("builtin:head --size 96x120 --turntable 3 -o " + q(dir / "t.svg"));
  render("builtin:head --size 96x120 --turntable 3 --frames 1:1 -o " + q(dir / "t.pdf"));
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(fs::exists(dir / ("t_000" + std::to_string(i) + ".svg"))) << i;
  EXPECT_TRUE(fs::exists(dir / "t_0001.pdf"));
  EXPECT_FALSE(fs::exists(dir / "t_0000.pdf"));
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find("tmp"), std::string::npos) << "no temp files: " << e.path();

  auto one_line_error = [&](const std::string& args, const std::string& starts) {
    const test::CliResult r = test::run_cli("render builtin:sphere --size 64x64 " + args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(r.err.rfind("airbrush: " + starts, 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  };
  const fs::path kept = dir / "kept.svg";
  test::write_file(kept, "<svg/>");
  one_line_error("--line-method cpu -o " + q(kept), "--line-method:");
  one_line_error("--vector-strokes dotted -o " + q(kept), "--vector-strokes:");
  one_line_error("--vector-shading maybe -o " + q(kept), "--vector-shading:");
  one_line_error("--vector-merge -1 -o " + q(kept), "--vector-merge:");
  // Options that would change nothing are errors naming them: a drawing's for an image, merging outlines.
  const fs::path png = dir / "image.png";
  one_line_error("--vector-merge 2 -o " + q(png), "--vector-merge: is for SVG and PDF output");
  one_line_error("--vector-hidden -o " + q(png), "--vector-hidden: is for SVG and PDF output");
  one_line_error("--vector-shading none --stats -o -", "--vector-shading: is for SVG and PDF output");
  one_line_error("--vector-merge 2 -o " + q(kept), "--vector-merge: joins centerlines");
  one_line_error("--vector-shading tones:99 -o " + q(kept), "--vector-shading: tones:N takes 2 to 64");
  one_line_error("--vector-soften 1 -o " + q(kept), "--vector-soften: blurs the tone bands");
  one_line_error("--vector-shading tones --vector-soften 1 -o " + q(dir / "x.pdf"),
                 "--vector-soften: is an SVG");
  one_line_error("--vector-soften 2 -o " + q(png), "--vector-soften: is for SVG and PDF output");
  EXPECT_FALSE(fs::exists(png));
  one_line_error("-o /nonexistent-folder/x.svg", "/nonexistent-folder/x.svg:");
  one_line_error("-o " + q(dir / "x.eps"), (dir / "x.eps").string() + ":");
  std::stringstream still;
  still << std::ifstream(kept).rdbuf();
  EXPECT_EQ(still.str(), "<svg/>") << "a failed export leaves the old file as it was";
}

}  // namespace
}  // namespace airbrush
