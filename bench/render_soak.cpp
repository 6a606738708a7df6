// A soak: 10000 frames through one Renderer (the demo head at 160x200, turning, with lines and blur), the
// process's resident memory sampled every 500 frames. Flat memory means no leak per frame in our code or in
// the GL driver's use of it.
//
//   growth = RSS at the end / RSS after a warm-up of 500 frames - 1      (target: under 5%)
#include <benchmark/benchmark.h>

#include <fstream>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "airbrush/geometry/load_mesh.h"
#include "airbrush/look/look_map.h"
#include "airbrush/render/gl_context.h"
#include "airbrush/render/renderer.h"

namespace airbrush {
namespace {

double rss_mib() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0.0;
}

void BM_TenThousandFramesFlatMemory(benchmark::State& state) {
  auto gl = HeadlessGl::create();
  auto mesh = std::make_shared<const MeshTopology>(build_topology(load_mesh("builtin:head")));
  Renderer renderer(mesh);
  const Look look = default_look();
  renderer.set_map(build_map(look));
  renderer.set_style(look);
  const BoundingSphere sphere = bounding_sphere(mesh->positions);
  constexpr int kFrames = 10000, kWarmUp = 500, kEvery = 500;
  double warm = 0, last = 0, most = 0;
  std::string curve;
  for (auto _ : state) {
    for (int i = 0; i < kFrames; ++i) {
      CameraParams cp;
      const float a = glm::radians(360.0f * static_cast<float>(i % 360) / 360.0f);
      cp.view_dir = glm::vec3(std::sin(a), 0.0f, -std::cos(a));
      FrameSettings frame;
      frame.camera = frame_camera(cp, sphere, 160, 200);
      benchmark::DoNotOptimize(renderer.render(frame).pixels.data());
      if ((i + 1) % kEvery == 0) {
        last = rss_mib();
        if (i + 1 == kWarmUp) warm = last;
        if (i + 1 > kWarmUp) most = std::max(most, last);
        if (!curve.empty()) curve += ' ';
        curve += std::to_string(static_cast<int>(last));
      }
    }
  }
  state.counters["rss_after_warmup_MiB"] = warm;
  state.counters["rss_end_MiB"] = last;
  state.counters["rss_peak_MiB"] = most;
  state.counters["growth_percent"] = 100.0 * (last / warm - 1.0);
  state.SetLabel("RSS MiB every 500 frames: " + curve);
}
BENCHMARK(BM_TenThousandFramesFlatMemory)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace airbrush

BENCHMARK_MAIN();
