// Maps that take a color, per frame, against the one-layer map of the same look in the same run: the Lee
// Perry-Smith head at 1920x1080 (builtin:head without ../shared/data).
//
//   ratio = a two-layer palette tinted by the look's color / the plain one-layer look   (the color applied
//           when the map is built: the frame is the same work; bound 1.05)
//   ratio = the mesh's own vertex colors on the two-layer map, per pixel / the plain look  (the surface
//           drawn corner by corner with its colors into a third target, two lookups per pixel)
//   ratio = the depth cue at full strength / the plain look
#include <benchmark/benchmark.h>

#include "airbrush/geometry/load_mesh.h"
#include "airbrush/look/look.h"
#include "airbrush/render/portrait.h"
#include "bench_support.h"

namespace airbrush {
namespace {

std::shared_ptr<const MeshData> head(bool with_colors) {
  const std::string path = bench::shared_path("meshes/human/leeperrysmith_head.glb");
  Mesh mesh = load_mesh(path.empty() ? "builtin:head" : path);
  if (with_colors) {  // a made-up two-tone skin: warmer where the face looks forward
    mesh.colors.resize(mesh.positions.size());
    const Bounds b = compute_bounds(mesh.positions);
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      const float t = (mesh.positions[v].z - b.min.z) / std::max(b.max.z - b.min.z, 1e-6f);
      mesh.colors[v] = glm::vec4(0.55f + 0.3f * t, 0.35f + 0.1f * t, 0.3f, 1.0f);
    }
  }
  return make_mesh_data(build_topology(mesh), path.empty() ? "builtin:head" : path);
}

void report(benchmark::State& state, const std::shared_ptr<const MeshData>& mesh, const Look& look) {
  PortraitRenderer portrait;
  PortraitRequest request;
  request.width = 1920, request.height = 1080;
  Image image;
  const Look plain = default_look();
  portrait.render_into(mesh, plain, request, image);  // warm-up: uploads, maps, shaders
  portrait.render_into(mesh, look, request, image);
  const auto r = bench::median_ratio(
      9, [&] { portrait.render_into(mesh, look, request, image); },
      [&] { portrait.render_into(mesh, plain, request, image); });
  for (auto _ : state) benchmark::DoNotOptimize(r);
  state.counters["ratio_to_one_layer"] = r[0];
  state.counters["colored_ms"] = 1e3 * r[1];
  state.counters["one_layer_ms"] = 1e3 * r[2];
}

void BM_HeadTwoLayerTintedVsOneLayer(benchmark::State& state) {
  Look look = default_look();
  look.color = parse_surface_color("#3050a0", "bench");
  report(state, head(false), look);
}
BENCHMARK(BM_HeadTwoLayerTintedVsOneLayer)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_HeadVertexColorsVsOneLayer(benchmark::State& state) {
  Look look = default_look();
  look.color = parse_surface_color("vertex", "bench");
  report(state, head(true), look);
}
BENCHMARK(BM_HeadVertexColorsVsOneLayer)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_HeadDepthCueVsNone(benchmark::State& state) {
  Look look = default_look();
  look.depth_cue.strength = 1.0f;
  report(state, head(false), look);
}
BENCHMARK(BM_HeadDepthCueVsNone)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace airbrush

BENCHMARK_MAIN();
