// Per-view line extraction on the 871k-triangle dragon against a memory-bandwidth floor measured in the same
// run; plus load time, topology build time and memory per triangle.
//
//   floor = (24 bytes per face + 8 bytes per edge) / copy bandwidth;   ratio = extraction time / floor
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <glm/geometric.hpp>

#include "airbrush/geometry/load_mesh.h"
#include "airbrush/lines/extract_lines.h"
#include "bench_support.h"

namespace airbrush {
namespace {

const char* kDragon = "meshes/classic/stanford_dragon_vrip.ply.gz";

struct Dragon {
  Mesh mesh;
  MeshTopology topology;
  double load_s = 0, topology_s = 0;
};

const Dragon* dragon() {
  static Dragon* d = [] {
    const std::string path = bench::shared_path(kDragon);
    if (path.empty()) return static_cast<Dragon*>(nullptr);
    auto* out = new Dragon;
    out->load_s = bench::median_seconds(3, [&] { out->mesh = load_mesh(path); });
    out->topology_s = bench::median_seconds(3, [&] { out->topology = build_topology(out->mesh); });
    return out;
  }();
  return d;
}

void BM_DragonExtractVsBandwidthFloor(benchmark::State& state) {
  const Dragon* d = dragon();
  if (!d) return state.SkipWithError("../shared/data is absent");
  const MeshTopology& t = d->topology;
  const Bounds b = compute_bounds(t.positions);
  // A view from the front at a distance: about half of the faces face it.
  const View view = View::perspective(b.center() + glm::vec3(0, 0, 4.0f * glm::length(b.max - b.min)));
  LineParams params;
  params.light = glm::normalize(glm::vec3(-1, 1, 1));
  params.serial = state.range(0) == 1;
  FeatureLines lines;
  LineScratch scratch;
  extract_lines(t, view, params, lines, scratch);
  std::size_t front = 0;
  for (auto f : scratch.front) front += f;

  const double bandwidth = bench::copy_bandwidth();
  const double floor_s = (24.0 * t.face_count() + 8.0 * t.edge_count()) / bandwidth;
  std::vector<double> times;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    extract_lines(t, view, params, lines, scratch);
    benchmark::DoNotOptimize(lines.edges[0].data());
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(times.begin(), times.end());
  const double median = times[times.size() / 2];
  state.counters["front_fraction"] = static_cast<double>(front) / t.face_count();
  state.counters["bandwidth_GBps"] = bandwidth / 1e9;
  state.counters["floor_ms"] = floor_s * 1e3;
  state.counters["extract_ms"] = median * 1e3;
  state.counters["ratio_to_floor"] = median / floor_s;
  state.counters["lines"] = static_cast<double>(lines.total());
}
BENCHMARK(BM_DragonExtractVsBandwidthFloor)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("serial")
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);

void BM_DragonLoadAndTopology(benchmark::State& state) {
  const Dragon* d = dragon();
  if (!d) return state.SkipWithError("../shared/data is absent");
  for (auto _ : state) benchmark::DoNotOptimize(d->topology.face_count());
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double faces = static_cast<double>(d->topology.face_count());
  state.counters["load_ms"] = d->load_s * 1e3;
  state.counters["topology_ms"] = d->topology_s * 1e3;
  state.counters["topology_bytes_per_triangle"] = d->topology.memory_bytes() / faces;
  state.counters["peak_rss_bytes_per_triangle"] = usage.ru_maxrss * 1024.0 / faces;
}
BENCHMARK(BM_DragonLoadAndTopology)->Iterations(1);

}  // namespace
}  // namespace airbrush

BENCHMARK_MAIN();
