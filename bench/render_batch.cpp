// The farm's batch: the demo head's 24-frame turntable at the demo's size as one `airbrush batch` process
// (one job per frame, so every job could go to a different machine) against 24 separate `airbrush render
// --frames i:i` calls, in the same run. The saving is what loading once buys: the head, its topology, the
// map, the GL context and the shaders.
//
//   ratio = 24 separate renders / one batch       (wall time of the whole commands)
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "bench_support.h"

namespace airbrush {
namespace {

constexpr int kFrames = 24;

void BM_BatchVsSeparateRenders(benchmark::State& state) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "airbrush_bench_batch";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  {
    std::ofstream jobs(dir / "jobs.jsonl");
    for (int i = 0; i < kFrames; ++i)
      jobs << R"({"mesh": "builtin:head", "turntable": 24, "frames": ")" << i << ":" << i
           << R"(", "out": "batch/head.png"})"
           << "\n";
  }
  const std::string cli = AIRBRUSH_CLI;
  double separate = 0, batch = 0;
  for (auto _ : state) {
    separate = bench::median_seconds(1, [&] {
      for (int i = 0; i < kFrames; ++i) {
        const std::string cmd = cli + " render builtin:head --turntable 24 --frames " + std::to_string(i) +
                                " -o " + (dir / "separate" / "head.png").string() + " 2>/dev/null";
        std::filesystem::create_directories(dir / "separate");
        benchmark::DoNotOptimize(std::system(cmd.c_str()));
      }
    });
    batch = bench::median_seconds(1, [&] {
      benchmark::DoNotOptimize(
          std::system((cli + " batch " + (dir / "jobs.jsonl").string() + " 2>/dev/null").c_str()));
    });
  }
  if (!std::filesystem::exists(dir / "batch" / "head_0023.png") ||
      !std::filesystem::exists(dir / "separate" / "head_0023.png"))
    state.SkipWithError("a command failed: no frames written");
  state.counters["separate_s"] = separate;
  state.counters["batch_s"] = batch;
  state.counters["separate_per_frame_ms"] = separate / kFrames * 1e3;
  state.counters["batch_per_frame_ms"] = batch / kFrames * 1e3;
  state.counters["ratio_separate_to_batch"] = separate / batch;
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_BatchVsSeparateRenders)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace airbrush

BENCHMARK_MAIN();
