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

// A mesh of the shared data at 1920x1080 with the default look, or null where the data is absent.
Scene* load_scene(const std::string& relative) {
  const std::string path = bench::shared_path(relative);
  if (path.empty()) return nullptr;
  auto* s = new Scene;
  s->mesh = make_mesh_data(build_topology(load_mesh(path)));
  s->request.width = 1920, s->request.height = 1080;
  return s;
}

Scene* dragon_scene() {
  static Scene* scene = load_scene("meshes/classic/stanford_dragon_vrip.ply.gz");
  return scene;
}

Scene* head_scene() {
  static Scene* scene = load_scene("meshes/human/leeperrysmith_head.glb");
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
  // Pairs in turn (bare, then full, under the same load): the median of the pairs' ratios, steadier on a
  // noisy machine than the ratio of two medians.
  std::vector<double> t_full, t_bare, ratios;
  for (auto _ : state) {
    t_bare.push_back(bench::median_seconds(1, [&] { render(bare); }));
    t_full.push_back(bench::median_seconds(1, [&] { render(full); }));
    ratios.push_back(t_full.back() / t_bare.back());
  }
  for (std::vector<double>* v : {&t_full, &t_bare, &ratios}) std::sort(v->begin(), v->end());
  state.counters["full_ms"] = t_full[t_full.size() / 2] * 1e3;
  state.counters["bare_ms"] = t_bare[t_bare.size() / 2] * 1e3;
  state.counters["ratio_to_bare"] = ratios[ratios.size() / 2];
  render(full);
  state.counters["strokes"] = static_cast<double>(s->portrait.stats().strokes_drawn);
  state.counters["stroke_points"] = static_cast<double>(s->portrait.stats().stroke_points);
}
BENCHMARK(BM_DragonFullLookVsBare)->Iterations(15)->Unit(benchmark::kMillisecond);

// Where a frame's time goes on this machine (llvmpipe here): the same view of the head and of the dragon
// at 1920x1080 drawn bare, then with the look's shading alone (no lines, no blur), with its blur, and in
// full; each step's cost is the difference (medians of runs taken in turn, so that all see the same load).
// The head is where the look's cost shows: geometry is cheap, so the full-screen passes and the strokes
// are most of the frame.
void frame_breakdown(benchmark::State& state, Scene* s) {
  if (!s) return state.SkipWithError("../shared/data is absent");
  PortraitRequest bare = s->request, shaded = s->request, blurred = s->request, full = s->request;
  bare.bare = true;
  shaded.lines = false, shaded.blur = false;
  blurred.lines = false;
  Image image;
  const PortraitRequest* steps[] = {&bare, &shaded, &blurred, &full};
  for (const PortraitRequest* r : steps) s->portrait.render_into(s->mesh, s->look, *r, image);  // warm-up
  std::vector<std::vector<double>> t(4);
  for (auto _ : state)
    for (std::size_t k = 0; k < 4; ++k)
      t[k].push_back(
          bench::median_seconds(1, [&] { s->portrait.render_into(s->mesh, s->look, *steps[k], image); }));
  std::vector<double> ms(4);
  for (std::size_t k = 0; k < 4; ++k) {
    std::sort(t[k].begin(), t[k].end());
    ms[k] = t[k][t[k].size() / 2] * 1e3;
  }
  state.counters["bare_ms"] = ms[0];
  state.counters["shading_ms"] = ms[1] - ms[0];
  state.counters["blur_ms"] = ms[2] - ms[1];
  state.counters["lines_ms"] = ms[3] - ms[2];
  state.counters["full_ms"] = ms[3];
  state.counters["ratio_to_bare"] = ms[3] / ms[0];
}

void BM_HeadFrameBreakdown(benchmark::State& state) {
  frame_breakdown(state, head_scene());
}
void BM_DragonFrameBreakdown(benchmark::State& state) {
  frame_breakdown(state, dragon_scene());
}
BENCHMARK(BM_HeadFrameBreakdown)->Iterations(7)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DragonFrameBreakdown)->Iterations(5)->Unit(benchmark::kMillisecond);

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
