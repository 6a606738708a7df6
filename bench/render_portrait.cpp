// The renderer: the full default look against --bare (same geometry, depth test, one constant color) on the
// 871k-triangle dragon at 1920x1080, in the same run; and the demo's first picture, start-up to file, against
// the same command with --bare.
//
//   ratio = full frame / bare frame       (each the median of the runs; a frame ends with its read back)
#include <benchmark/benchmark.h>

#include <cstdlib>

#include <glm/geometric.hpp>

#include "airbrush/geometry/load_mesh.h"
#include "airbrush/render/portrait.h"
#include "bench_support.h"

namespace airbrush {
namespace {

struct Scene {
  PortraitRenderer portrait;
  std::shared_ptr<const MeshData> mesh;
  Look look = default_look();
  PortraitRequest request;
};

Scene* dragon_scene() {
  static Scene* scene = [] {
    const std::string path = bench::shared_path("meshes/classic/stanford_dragon_vrip.ply.gz");
    if (path.empty()) return static_cast<Scene*>(nullptr);
    auto* s = new Scene;
    s->mesh = make_mesh_data(build_topology(load_mesh(path)));
    s->request.width = 1920, s->request.height = 1080;
    return s;
  }();
  return scene;
}

void BM_DragonFullLookVsBare(benchmark::State& state) {
  Scene* s = dragon_scene();
  if (!s) return state.SkipWithError("../shared/data is absent");
  PortraitRequest full = s->request, bare = s->request;
  bare.bare = true;
  Image image;
  const auto render = [&](const PortraitRequest& request) {
    s->portrait.render_into(s->mesh, s->look, request, image);
  };
  render(full);  // warm-up: the upload, the map, shader compilation
  render(bare);
  std::vector<double> t_full, t_bare;
  for (auto _ : state) {
    t_bare.push_back(bench::median_seconds(1, [&] { render(bare); }));
    t_full.push_back(bench::median_seconds(1, [&] { render(full); }));
  }
  std::sort(t_full.begin(), t_full.end());
  std::sort(t_bare.begin(), t_bare.end());
  const double f = t_full[t_full.size() / 2], b = t_bare[t_bare.size() / 2];
  state.counters["full_ms"] = f * 1e3;
  state.counters["bare_ms"] = b * 1e3;
  state.counters["ratio_to_bare"] = f / b;
  render(full);
  state.counters["strokes"] = static_cast<double>(s->portrait.stats().strokes_drawn);
  state.counters["stroke_points"] = static_cast<double>(s->portrait.stats().stroke_points);
}
BENCHMARK(BM_DragonFullLookVsBare)->Iterations(5)->Unit(benchmark::kMillisecond);

// The README's first picture: the whole command (start-up, the head, the map, the context, one frame, the
// PNG).
void BM_DemoFirstPicture(benchmark::State& state) {
  const std::string out = "/tmp/airbrush_bench_demo.png";
  const std::string cli = AIRBRUSH_CLI;
  std::vector<double> demo, bare;
  for (auto _ : state) {
    demo.push_back(bench::median_seconds(1, [&] {
      benchmark::DoNotOptimize(std::system((cli + " render -o " + out + " 2>/dev/null").c_str()));
    }));
    bare.push_back(bench::median_seconds(1, [&] {
      benchmark::DoNotOptimize(std::system((cli + " render --bare -o " + out + " 2>/dev/null").c_str()));
    }));
  }
  std::sort(demo.begin(), demo.end());
  std::sort(bare.begin(), bare.end());
  state.counters["demo_s"] = demo[demo.size() / 2];
  state.counters["bare_command_s"] = bare[bare.size() / 2];
  state.counters["ratio_to_bare_command"] = demo[demo.size() / 2] / bare[bare.size() / 2];
}
BENCHMARK(BM_DemoFirstPicture)->Iterations(5)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace airbrush

BENCHMARK_MAIN();
