// Vector export against the PNG of the same view, in the same run: the 871k-triangle dragon at 1920x1080 with
// the default look, from the render to the file written.
//
//   ratio = (render + strokes as paths + SVG or PDF file) / (render + PNG file)   (medians of the runs)
#include <benchmark/benchmark.h>

#include <cstdio>

#include "airbrush/geometry/load_mesh.h"
#include "airbrush/image/image_io.h"
#include "airbrush/render/portrait.h"
#include "airbrush/vector/vector_file.h"
#include "bench_support.h"

namespace airbrush {
namespace {

void dragon_vector_vs_png(benchmark::State& state, VectorStrokes strokes, const char* extension) {
  const std::string path = bench::shared_path("meshes/classic/stanford_dragon_vrip.ply.gz");
  if (path.empty()) return state.SkipWithError("../shared/data is absent");
  static auto mesh = make_mesh_data(build_topology(load_mesh(path)));
  PortraitRenderer portrait;
  const Look look = default_look();
  PortraitRequest request;
  request.width = 1920, request.height = 1080;
  VectorOptions options;
  options.strokes = strokes;
  const std::string png = "/tmp/airbrush_bench_vector.png",
                    vector = std::string("/tmp/airbrush_bench_vector") + extension;
  PenTravel pen;
  Image image;
  auto export_png = [&] {
    portrait.render_into(mesh, look, request, image);
    write_image(image, png);
  };
  auto export_vector = [&] {
    const VectorDrawing drawing = portrait.render_vector(mesh, look, request, options, true);
    write_vector_file(drawing, vector);
    pen = pen_travel(drawing);
  };
  export_png();  // warm-up: shaders, the line hierarchy
  export_vector();
  std::vector<double> t_png, t_vector;
  for (auto _ : state) {
    t_png.push_back(bench::median_seconds(1, export_png));
    t_vector.push_back(bench::median_seconds(1, export_vector));
  }
  std::sort(t_png.begin(), t_png.end());
  std::sort(t_vector.begin(), t_vector.end());
  const double p = t_png[t_png.size() / 2], v = t_vector[t_vector.size() / 2];
  state.counters["png_ms"] = p * 1e3;
  state.counters["vector_ms"] = v * 1e3;
  state.counters["ratio_to_png"] = v / p;
  state.counters["paths"] = static_cast<double>(pen.paths);
  std::remove(png.c_str());
  std::remove(vector.c_str());
}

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
