// Map building for the studio's live editing: regions (splat plus push-pull) from a one-megapixel painting,
// and the blur on the sphere. Each figure is reported with a floor measured in the same run: the time to
// touch every texel of the map once (a plain fill of the same size), and the ratio to it.
#include <benchmark/benchmark.h>

#include <glm/geometric.hpp>

#include "airbrush/shading/blur_on_sphere.h"
#include "airbrush/shading/key_light.h"
#include "airbrush/shading/palette.h"
#include "airbrush/shading/regions_builder.h"
#include "bench_support.h"

namespace airbrush {
namespace {

// A 1024x1024 painting with smooth color, and 8 regions of about 20k pixels each spread over the hemisphere.
struct RegionsCase {
  Image art{1024, 1024};
  std::vector<Region> regions;
  RegionsCase() {
    for (int y = 0; y < 1024; ++y)
      for (int x = 0; x < 1024; ++x)
        art.at(x, y) = {x / 1024.0f, y / 1024.0f, 0.5f + 0.3f * std::sin(x * 0.01f), 1.0f};
    for (int i = 0; i < 8; ++i) {
      const float a = 6.2831853f * i / 8, b = a + 0.7f;
      Region r;
      const glm::vec2 o(120.0f + 100.0f * (i % 4) * 2, 200.0f + 400.0f * (i / 4));
      r.source = {o, o + glm::vec2(200, 0), o + glm::vec2(0, 200)};
      r.target = {glm::vec3(0, 0, 1), glm::normalize(glm::vec3(std::cos(a), std::sin(a), 0.3f)),
                  glm::normalize(glm::vec3(std::cos(b), std::sin(b), 0.3f))};
      regions.push_back(r);
    }
  }
};

double fill_floor_seconds(int size) {
  std::vector<glm::vec4> buf(std::size_t(size) * size);
  return bench::median_seconds(21, [&] {
    std::fill(buf.begin(), buf.end(), glm::vec4(0.5f));
    benchmark::DoNotOptimize(buf.data());
  });
}

// Times `run` once per iteration and reports the median as `name`, with the fill floor of a size x size map.
template <class Run>
void time_against_fill(benchmark::State& state, int size, const char* name, Run&& run) {
  std::vector<double> times;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    run(state);
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(times.begin(), times.end());
  const double floor = fill_floor_seconds(size);
  state.counters[name] = times[times.size() / 2] * 1e3;
  state.counters["fill_floor_ms"] = floor * 1e3;
  state.counters["ratio_to_fill"] = times[times.size() / 2] / floor;
}

void BM_RegionsRebuild(benchmark::State& state) {
  static const RegionsCase c;
  const int size = static_cast<int>(state.range(0));
  // As the studio does while the user drags: one builder and one map, rebuilt again and again.
  RegionsBuilder builder;
  SphereMap m;
  time_against_fill(state, size, "rebuild_ms", [&](benchmark::State&) {
    builder.build(c.art, c.regions, size, Parameterization::orthographic, m);
    benchmark::DoNotOptimize(m.image.pixels.data());
  });
}
BENCHMARK(BM_RegionsRebuild)->Arg(512)->Arg(1024)->Unit(benchmark::kMillisecond)->MinTime(1.0);

// The same with a fresh builder and map every time, as `airbrush envmap regions` builds once.
void BM_RegionsOneShot(benchmark::State& state) {
  static const RegionsCase c;
  const int size = static_cast<int>(state.range(0));
  time_against_fill(state, size, "rebuild_ms", [&](benchmark::State&) {
    SphereMap m = from_regions(c.art, c.regions, size, Parameterization::orthographic);
    benchmark::DoNotOptimize(m.image.pixels.data());
  });
}
BENCHMARK(BM_RegionsOneShot)->Arg(512)->Unit(benchmark::kMillisecond)->MinTime(1.0);

void BM_BlurOnSphere(benchmark::State& state) {
  PaletteParams pal = preset_palette("monk-5", "bench");
  const SphereMap base = from_palette(pal, kDefaultKeyLight, 512, Parameterization::orthographic);
  // range(1) = 1: a sigma the blur has not planned for every time (as when the user drags the slider).
  const float sigma = static_cast<float>(state.range(0));
  const bool cold = state.range(1) != 0;
  int iteration = 0;
  SphereMap m = base;
  time_against_fill(state, 512, "blur_ms", [&](benchmark::State& s) {
    s.PauseTiming();
    m = base;
    s.ResumeTiming();
    blur_on_sphere(m, cold ? sigma + 1e-3f * (++iteration % 2) : sigma);
    benchmark::DoNotOptimize(m.image.pixels.data());
  });
}
BENCHMARK(BM_BlurOnSphere)
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({3, 0})
    ->Args({8, 0})
    ->Args({20, 0})
    ->Args({3, 1})
    ->ArgNames({"sigma_deg", "new_sigma"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);

}  // namespace
}  // namespace airbrush

BENCHMARK_MAIN();
