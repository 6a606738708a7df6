// Output-sensitive line extraction: LineHierarchy against brute force over a sweep of 32 views around the
// 871k-triangle dragon and a 4.2M-triangle procedural torus, both measured in the same run, view by view;
// plus the hierarchy's build and refit against the topology build, and its memory.
//
//   speedup = brute-force time / hierarchy time, per view      (reported: the sweep's median and worst view)
//
// Also builtin:head:200 (575k triangles, a smooth scan-like bust) for a mesh between the two.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "airbrush/geometry/load_mesh.h"
#include "airbrush/lines/line_hierarchy.h"
#include "bench_support.h"

namespace airbrush {
namespace {

struct Subject {
  MeshTopology topology;
  LineHierarchy hierarchy;
  double topology_s = 0, build_s = 0;
};

/// Loads a mesh (a shared file, or builtin:NAME) once per process, timing its topology and hierarchy builds.
const Subject* subject(const std::string& spec) {
  static std::map<std::string, Subject*> cache;
  if (auto it = cache.find(spec); it != cache.end()) return it->second;
  const std::string path = spec.rfind("builtin:", 0) == 0 ? spec : bench::shared_path(spec);
  if (path.empty()) return cache[spec] = nullptr;
  auto* s = new Subject;
  const Mesh mesh = load_mesh(path);
  s->topology_s = bench::median_seconds(3, [&] { s->topology = build_topology(mesh); });
  // Forced (always = true): the numbers are the hierarchy's own even where the default would hand the mesh to
  // brute force.
  s->build_s = bench::median_seconds(3, [&] { s->hierarchy = LineHierarchy(s->topology, true); });
  return cache[spec] = s;
}

/// 32 eyes around the object: four rings of eight at elevations -40..50 degrees, 2.5 radii from its centre.
std::vector<View> sweep(const MeshTopology& t) {
  const Bounds b = compute_bounds(t.positions);
  const float r = 0.5f * glm::length(b.max - b.min);
  std::vector<View> views;
  for (int ring = 0; ring < 4; ++ring)
    for (int k = 0; k < 8; ++k) {
      const float el = glm::radians(-40.0f + 30.0f * ring),
                  az = 2.0f * std::numbers::pi_v<float> * (k + 0.5f * ring) / 8;
      views.push_back(View::perspective(
          b.center() +
          2.5f * r * glm::vec3(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az))));
    }
  return views;
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * (v.size() - 1) + 0.5)];
}

void BM_SweepVsBruteForce(benchmark::State& state, const std::string& spec, bool contours) {
  const Subject* s = subject(spec);
  if (!s) return state.SkipWithError("../shared/data is absent");
  const MeshTopology& t = s->topology;
  LineParams params;
  params.light = glm::normalize(glm::vec3(-1, 1, 1));
  params.crease_degrees = 50.0f;
  FeatureLines lines;
  LineScratch brute_scratch;
  HierarchyScratch scratch;
  std::vector<ContourSegment> segments;
  ContourScratch contour_scratch;
  std::vector<double> speedups, brute_ms, fast_ms, visited;
  for (auto _ : state) {
    speedups.clear();
    for (const View& v : sweep(t)) {
      SearchStats stats;
      double b, f;
      if (contours) {
        extract_contours(t, v, segments, contour_scratch);  // warm
        b = bench::median_seconds(5, [&] { extract_contours(t, v, segments, contour_scratch); });
        s->hierarchy.extract_contours(t, v, segments, scratch, false, &stats);
        f = bench::median_seconds(5, [&] { s->hierarchy.extract_contours(t, v, segments, scratch); });
        visited.push_back(stats.contour_faces_visited);
      } else {
        extract_lines(t, v, params, lines, brute_scratch);
        b = bench::median_seconds(5, [&] { extract_lines(t, v, params, lines, brute_scratch); });
        s->hierarchy.extract(t, v, params, lines, scratch, &stats);
        f = bench::median_seconds(5, [&] { s->hierarchy.extract(t, v, params, lines, scratch); });
        visited.push_back(stats.faces_visited);
      }
      brute_ms.push_back(b * 1e3);
      fast_ms.push_back(f * 1e3);
      speedups.push_back(b / f);
    }
  }
  state.counters["triangles"] = static_cast<double>(t.face_count());
  state.counters["brute_ms_median"] = percentile(brute_ms, 0.5);
  state.counters["hierarchy_ms_median"] = percentile(fast_ms, 0.5);
  state.counters["hierarchy_ms_worst"] = percentile(fast_ms, 1.0);
  state.counters["speedup_median"] = percentile(speedups, 0.5);
  state.counters["speedup_worst"] = percentile(speedups, 0.0);
  state.counters["faces_visited_median"] = percentile(visited, 0.5);
  state.counters["faces_visited_worst"] = percentile(visited, 1.0);
  // 1 where the default hierarchy would use brute force on this mesh (its probe views skip too little).
  state.counters["default_uses_brute"] =
      (contours ? s->hierarchy.probe_contour_faces_visited() : s->hierarchy.probe_faces_visited()) >
      LineHierarchy::kWorthwhile;
}

void BM_BuildAndRefit(benchmark::State& state, const std::string& spec) {
  const Subject* s = subject(spec);
  if (!s) return state.SkipWithError("../shared/data is absent");
  LineHierarchy h = s->hierarchy;
  double refit = 0;
  for (auto _ : state) refit = bench::median_seconds(5, [&] { h.refit(s->topology); });
  state.counters["topology_ms"] = s->topology_s * 1e3;
  state.counters["build_ms"] = s->build_s * 1e3;
  state.counters["refit_ms"] = refit * 1e3;
  state.counters["build_to_topology"] = s->build_s / s->topology_s;
  state.counters["refit_to_topology"] = refit / s->topology_s;
  state.counters["refit_to_build"] = refit / s->build_s;
  state.counters["bytes_per_face"] = static_cast<double>(h.memory_bytes()) / s->topology.face_count();
}

const std::string kDragon = "meshes/classic/stanford_dragon_vrip.ply.gz";
const std::string kTorus = "builtin:torus:1024";  // 4.2M triangles
const std::string kHead = "builtin:head:200";     // 575k triangles

BENCHMARK_CAPTURE(BM_SweepVsBruteForce, dragon_lines, kDragon, false)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SweepVsBruteForce, dragon_contours, kDragon, true)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildAndRefit, dragon, kDragon)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SweepVsBruteForce, head575k_lines, kHead, false)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SweepVsBruteForce, head575k_contours, kHead, true)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SweepVsBruteForce, torus4M_lines, kTorus, false)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SweepVsBruteForce, torus4M_contours, kTorus, true)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildAndRefit, torus4M, kTorus)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace airbrush

BENCHMARK_MAIN();
