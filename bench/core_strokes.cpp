// Strokes on the 871k-triangle dragon, one view at 1920x1080, each figure against a floor measured in the
// same run:
//   strokes_vs_brute   = (smooth contours + chaining + visibility) / brute-force polygonal extraction, the
//                        median over 21 runs of the two, one after the other
//                        (the visibility against a depth raster made beforehand, as the renderer reads its
//                        depth back from OpenGL; the CPU raster the CLI makes is reported on its own)
//   curvature_vs_topology = curvature tensors and their derivatives / the topology build
// and the curvature's bytes per vertex, the strokes' count and how many are shorter than 6 px.
#include <benchmark/benchmark.h>

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "airbrush/geometry/curvature.h"
#include "airbrush/geometry/load_mesh.h"
#include "airbrush/lines/chains.h"
#include "airbrush/lines/extract_lines.h"
#include "airbrush/lines/line_hierarchy.h"
#include "airbrush/lines/view_strokes.h"
#include "bench_support.h"

namespace airbrush {
namespace {

void BM_DragonStrokes(benchmark::State& state) {
  const std::string path = bench::shared_path("meshes/classic/stanford_dragon_vrip.ply.gz");
  if (path.empty()) return state.SkipWithError("../shared/data is absent");
  const Mesh mesh = load_mesh(path);
  MeshTopology t;
  const double topology_s = bench::median_seconds(3, [&] { t = build_topology(mesh); });
  const LineHierarchy hierarchy(t);
  MeshCurvature curvature;
  const double curvature_s = bench::median_seconds(3, [&] { curvature = estimate_curvature(t); });

  const Bounds b = compute_bounds(t.positions);
  const float r = 0.5f * glm::length(b.max - b.min);
  StrokeCamera c;
  c.width = 1920, c.height = 1080;
  const glm::vec3 eye = b.center() + 2.5f * r * glm::normalize(glm::vec3(0.4f, 0.3f, 1.0f));
  c.view = glm::lookAt(eye, b.center(), glm::vec3(0, 1, 0));
  c.projection = glm::perspective(glm::radians(30.0f), 1920.0f / 1080.0f, 0.5f * r, 5.0f * r);
  c.line_view = View::perspective(eye);
  c.light = glm::normalize(glm::vec3(-0.5f, 0.6f, 0.6f));
  c.radius = r;
  DepthRaster depth;
  const double raster_s = bench::median_seconds(
      3, [&] { rasterize_depth(t.positions, t.triangles, c.view, c.projection, c.width, c.height, depth); });

  LineParams params;
  params.light = c.light;
  params.crease_degrees = 50.0f;
  FeatureLines lines;
  LineScratch scratch;
  StrokeSettings contours;
  contours.kinds.fill(false);
  contours.kinds[static_cast<std::size_t>(StrokeKind::contour)] = true;
  std::vector<Stroke> strokes;
  StrokeStats stats;
  ViewStrokeScratch stroke_scratch;
  double brute_s = 0, strokes_s = 0, contour_s = 0, chain_s = 0, ratio = 0;
  std::vector<ContourSegment> segments;
  HierarchyScratch hierarchy_scratch;
  ChainScratch chain_scratch;
  std::vector<ContourChain> chains;
  for (auto _ : state) {
    contour_s = bench::median_seconds(
        5, [&] { hierarchy.extract_contours(t, c.line_view, segments, hierarchy_scratch); });
    chain_s = bench::median_seconds(5, [&] {
      chain_contours(segments, ContourSurface{t, hierarchy.face_adjacency()}, chains, &chain_scratch);
    });
    const std::array<double, 3> r = bench::median_ratio(
        21,
        [&] {
          build_view_strokes(LineSearch(t, &hierarchy), c, contours, &depth, nullptr, strokes, &stats,
                             &stroke_scratch);
        },
        [&] { extract_lines(t, c.line_view, params, lines, scratch); });
    ratio = r[0], strokes_s = r[1], brute_s = r[2];
  }
  std::size_t short_strokes = 0;
  for (const Stroke& s : strokes) short_strokes += s.screen_length() < 6.0f;
  state.counters["brute_ms"] = 1e3 * brute_s;
  state.counters["strokes_ms"] = 1e3 * strokes_s;
  state.counters["of_which_contour_ms"] = 1e3 * contour_s;
  state.counters["of_which_chain_ms"] = 1e3 * chain_s;
  state.counters["strokes_vs_brute"] = ratio;
  state.counters["cpu_depth_raster_ms"] = 1e3 * raster_s;
  state.counters["topology_ms"] = 1e3 * topology_s;
  state.counters["curvature_ms"] = 1e3 * curvature_s;
  state.counters["curvature_vs_topology"] = curvature_s / topology_s;
  state.counters["curvature_bytes_per_vertex"] = double(curvature.memory_bytes()) / double(t.vertex_count());
  state.counters["contour_strokes"] = double(strokes.size());
  state.counters["contour_chains"] = double(stats.chains[0]);
  state.counters["strokes_under_6px"] = double(short_strokes);
  state.counters["dropped_under_4px"] = double(stats.dropped_short);
}
BENCHMARK(BM_DragonStrokes)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace airbrush

BENCHMARK_MAIN();
