// Vector export against the PNG of the same view, in the same run: the 871k-triangle dragon at 1920x1080 with
// the default look, from the render to the file written.
//
//   ratio_to_png = (render + strokes as paths + SVG or PDF file) / (render + PNG file)   (medians of the
//   runs) ratio_to_outline = (the same with tones:8 or fills instead of the embedded picture)
//                      / (the default export: outlines over the embedded picture)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>

#include "airbrush/geometry/load_mesh.h"
#include "airbrush/image/image_io.h"
#include "airbrush/render/portrait.h"
#include "airbrush/vector/vector_file.h"
#include "bench_support.h"

namespace airbrush {
namespace {

// The dragon, its look and its view at 1920x1080.
struct DragonView {
  std::shared_ptr<const MeshData> mesh;
  Look look = default_look();
  PortraitRequest request;
};
const DragonView* dragon_view() {
  static const DragonView* view = [] {
    const std::string path = bench::shared_path("meshes/classic/stanford_dragon_vrip.ply.gz");
    if (path.empty()) return static_cast<DragonView*>(nullptr);
    auto* v = new DragonView;
    v->mesh = make_mesh_data(build_topology(load_mesh(path)));
    v->request.width = 1920, v->request.height = 1080;
    return v;
  }();
  return view;
}

// Times `a` and `b` in turn, once each per iteration; their medians.
std::pair<double, double> alternate_medians(benchmark::State& state, const std::function<void()>& a,
                                            const std::function<void()>& b) {
  a(), b();  // warm-up: shaders, the line hierarchy
  std::vector<double> ta, tb;
  for (auto _ : state) {
    ta.push_back(bench::median_seconds(1, a));
    tb.push_back(bench::median_seconds(1, b));
  }
  std::sort(ta.begin(), ta.end());
  std::sort(tb.begin(), tb.end());
  return {ta[ta.size() / 2], tb[tb.size() / 2]};
}

void dragon_vector_vs_png(benchmark::State& state, VectorStrokes strokes, const char* extension) {
  const DragonView* view = dragon_view();
  if (!view) return state.SkipWithError("../shared/data is absent");
  PortraitRenderer portrait;
  VectorOptions options;
  options.strokes = strokes;
  const std::string png = "/tmp/airbrush_bench_vector.png",
                    vector = std::string("/tmp/airbrush_bench_vector") + extension;
  PenTravel pen;
  Image image;
  auto export_png = [&] {
    portrait.render_into(view->mesh, view->look, view->request, image);
    write_image(image, png);
  };
  auto export_vector = [&] {
    const VectorDrawing drawing = portrait.render_vector(view->mesh, view->look, view->request, options);
    write_vector_file(drawing, vector);
    pen = pen_travel(drawing);
  };
  const auto [p, v] = alternate_medians(state, export_png, export_vector);
  state.counters["png_ms"] = p * 1e3;
  state.counters["vector_ms"] = v * 1e3;
  state.counters["ratio_to_png"] = v / p;
  state.counters["paths"] = static_cast<double>(pen.paths);
  std::remove(png.c_str());
  std::remove(vector.c_str());
}

// tones:8 (or fills) against the default export, outlines over the embedded picture.
void dragon_regions_vs_outline(benchmark::State& state, VectorShading shading) {
  const DragonView* view = dragon_view();
  if (!view) return state.SkipWithError("../shared/data is absent");
  PortraitRenderer portrait;
  VectorOptions outline, regions;
  regions.shading = shading;
  const std::string path = "/tmp/airbrush_bench_regions.svg";
  std::size_t paths = 0, bytes = 0;
  auto export_with = [&](const VectorOptions& options) {
    const VectorDrawing drawing = portrait.render_vector(view->mesh, view->look, view->request, options);
    write_vector_file(drawing, path);
    if (drawing.regions) paths = drawing.regions->paths.size(), bytes = std::filesystem::file_size(path);
  };
  const auto [o, r] = alternate_medians(
      state, [&] { export_with(outline); }, [&] { export_with(regions); });
  state.counters["outline_ms"] = o * 1e3;
  state.counters["regions_ms"] = r * 1e3;
  state.counters["ratio_to_outline"] = r / o;
  state.counters["region_paths"] = static_cast<double>(paths);
  state.counters["svg_kb"] = static_cast<double>(bytes) / 1024.0;
  std::remove(path.c_str());
}

void BM_DragonSvgTones8VsOutline(benchmark::State& state) {
  dragon_regions_vs_outline(state, VectorShading::tones);
}
void BM_DragonSvgFillsVsOutline(benchmark::State& state) {
  dragon_regions_vs_outline(state, VectorShading::fills);
}
BENCHMARK(BM_DragonSvgTones8VsOutline)->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DragonSvgFillsVsOutline)->Iterations(5)->Unit(benchmark::kMillisecond);

void BM_DragonSvgOutlineVsPng(benchmark::State& state) {
  dragon_vector_vs_png(state, VectorStrokes::outline, ".svg");
}
void BM_DragonSvgCenterlineVsPng(benchmark::State& state) {
  dragon_vector_vs_png(state, VectorStrokes::centerline, ".svg");
}
void BM_DragonPdfOutlineVsPng(benchmark::State& state) {
  dragon_vector_vs_png(state, VectorStrokes::outline, ".pdf");
}
BENCHMARK(BM_DragonSvgOutlineVsPng)->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DragonSvgCenterlineVsPng)->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DragonPdfOutlineVsPng)->Iterations(5)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace airbrush

BENCHMARK_MAIN();
