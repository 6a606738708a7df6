// Figures of parts: the MakeHuman figure (its joints hidden) at 1920x1080 with five part rules (four parts
// in maps of their own, one in a line style of its own) against the same figure in one look, in the same
// run; and its intersection lines (the body against every helper) against that view's smooth contour.
//
//   ratio = five rules / one look                 (the median of frame pairs, each with its read back)
//   ratio = intersection lines / smooth contour   (the curves found from nothing, then projected and tested
//                                                  for visibility; against the contour's extraction and
//                                                  chaining)
//   ratio_both_from_nothing                       (the same, the contour's line hierarchy built too)
//   view_only_ratio                               (a later view: the curves kept, projected and tested)
#include <benchmark/benchmark.h>

#include <nlohmann/json.hpp>

#include "airbrush/lines/figure_strokes.h"
#include "airbrush/lines/intersections.h"
#include "airbrush/lines/line_hierarchy.h"
#include "airbrush/look/look.h"
#include "airbrush/render/portrait.h"
#include "bench_support.h"

namespace airbrush {
namespace {

std::shared_ptr<const MeshData> makehuman() {
  static std::shared_ptr<const MeshData> mesh = [] {
    const std::string path = bench::shared_path("meshes/human/makehuman_base_hm08.obj");
    return path.empty() ? nullptr : load_mesh_data({path}, {{}, {"joint-*"}});
  }();
  return mesh;
}

const char* kFiveRules = R"({"parts": [
  {"match": "helper-tights", "shading": {"palette": {"preset": "monk-9"}}},
  {"match": "helper-skirt", "shading": {"palette": {"preset": "monk-3"}, "rim": null}},
  {"match": "helper-hair", "shading": {"palette": {"stops": [{"color": "#302018", "t": 0}, {"color": "#705030", "t": 1}]}}},
  {"match": "helper-?-eye", "shading": {"palette": {"preset": "monk-1"}}},
  {"match": "body", "lines": {"ridge": {"width": 3}, "valley": {"width": 3}}}]})";

void BM_MakeHumanFivePartRulesVsOneLook(benchmark::State& state) {
  const auto mesh = makehuman();
  if (!mesh) return state.SkipWithError("../shared/data is absent");
  const Look one = default_look(), five = parse_look(nlohmann::json::parse(kFiveRules), "five rules", "");
  PortraitRenderer portrait;
  PortraitRequest request;
  request.width = 1920, request.height = 1080;
  Image image;
  portrait.render_into(mesh, one, request, image);  // warm-up: uploads, maps, shaders
  portrait.render_into(mesh, five, request, image);
  const auto r = bench::median_ratio(
      7, [&] { portrait.render_into(mesh, five, request, image); },
      [&] { portrait.render_into(mesh, one, request, image); });
  for (auto _ : state) benchmark::DoNotOptimize(r);
  state.counters["ratio_to_one_look"] = r[0];
  state.counters["five_rules_ms"] = 1e3 * r[1];
  state.counters["one_look_ms"] = 1e3 * r[2];
  state.counters["maps_built"] = portrait.maps_built();
}
BENCHMARK(BM_MakeHumanFivePartRulesVsOneLook)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_MakeHumanIntersectionLinesVsContour(benchmark::State& state) {
  const auto mesh = makehuman();
  if (!mesh) return state.SkipWithError("../shared/data is absent");
  const MeshTopology& t = mesh->topology();
  ViewRequest view;
  view.width = 1920, view.height = 1080;
  const Camera camera = frame_view(view, mesh->frame_bounds());
  DepthRaster depth;
  rasterize_figure_depth(t, camera, depth);
  StrokeSettings intersections;
  intersections.kinds.fill(false);
  intersections.kinds[static_cast<std::size_t>(StrokeKind::intersection)] = true;
  StrokeSettings contours = intersections;
  contours.kinds.fill(false);
  contours.kinds[static_cast<std::size_t>(StrokeKind::contour)] = true;
  std::vector<Stroke> out;
  IntersectionStats stats;
  // A view's intersection strokes: the curves found from nothing (the trees, the pairs, the chains), then
  // projected and tested against the figure's depth; a view's contour: extracted through the mesh's line
  // hierarchy and chained into this view's strokes. `mesh` keeps what it found, so the strokes alone are
  // what a second view of either costs.
  const auto view_strokes = [&](const StrokeSettings& settings) {
    find_figure_strokes(*mesh, camera, kDefaultKeyLight, {settings}, {}, &depth, SearchMethod::hierarchy,
                        out);
  };
  const auto lines = [&] {
    benchmark::DoNotOptimize(intersection_curves(t, false, &stats));
    view_strokes(intersections);
  };
  const auto contour = [&] { view_strokes(contours); };
  lines(), contour();
  const auto r = bench::median_ratio(7, lines, contour);
  const double view_only = bench::median_seconds(7, [&] { view_strokes(intersections); });
  // Both from nothing: the contour's line hierarchy is view-independent too, and built once per mesh.
  const auto contour_from_nothing = [&] {
    benchmark::DoNotOptimize(LineHierarchy(t));
    contour();
  };
  const auto fresh = bench::median_ratio(7, lines, contour_from_nothing);
  for (auto _ : state) benchmark::DoNotOptimize(r);
  state.counters["ratio_to_contour"] = r[0];
  state.counters["intersection_ms"] = 1e3 * r[1];
  state.counters["contour_ms"] = 1e3 * r[2];
  state.counters["ratio_both_from_nothing"] = fresh[0];
  state.counters["contour_from_nothing_ms"] = 1e3 * fresh[2];
  state.counters["view_only_ms"] = 1e3 * view_only;
  state.counters["view_only_ratio"] = view_only / r[2];
  state.counters["bvh_ms"] = stats.bvh_ms;
  state.counters["pairs_ms"] = stats.pairs_ms;
  state.counters["chain_ms"] = stats.chain_ms;
  state.counters["bvh_bytes_per_triangle"] = double(stats.bvh_bytes) / double(stats.triangles);
  state.counters["pairs_tested"] = double(stats.pairs_tested);
  state.counters["segments"] = double(stats.segments);
}
BENCHMARK(BM_MakeHumanIntersectionLinesVsContour)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace airbrush

BENCHMARK_MAIN();
