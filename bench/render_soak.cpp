// A soak: 10000 frames through one PortraitRenderer (the demo head at 160x200, turning, with lines and blur),
// the process's resident memory sampled every 500 frames. Flat memory means no leak per frame in our code or
// in the GL driver's use of it.
//
//   growth = RSS at the end / RSS after a warm-up of 500 frames - 1      (target: under 5%)
#include <benchmark/benchmark.h>

#include <fstream>
#include <string>

#include "airbrush/geometry/load_mesh.h"
#include "airbrush/render/portrait.h"

namespace airbrush {
namespace {

double rss_mib() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0.0;
}

void BM_TenThousandFramesFlatMemory(benchmark::State& state) {
  auto mesh = make_mesh_data(build_topology(load_mesh("builtin:head")));
  PortraitRenderer portrait;
  const Look look = default_look();
  PortraitRequest request;
  request.width = 160, request.height = 200;
  constexpr int kFrames = 10000, kWarmUp = 500, kEvery = 500;
  double warm = 0, last = 0, most = 0;
  std::string curve;
  for (auto _ : state) {
    for (int i = 0; i < kFrames; ++i) {
      request.turntable_degrees = static_cast<float>(i % 360);
      benchmark::DoNotOptimize(portrait.render(mesh, look, request).pixels.data());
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
