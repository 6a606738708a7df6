// A 3-vertex OBJ padded with 600 MB of empty lines, loaded plain and as a 0.6 MB gzip, each against reading
// the same 600 MB from the page cache in the same run (the floor). Both must answer in at most 3x the floor:
// the plain file loads, the gzip is refused as a likely bomb once it has inflated past its ratio limit.
#include <benchmark/benchmark.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>

#include "airbrush/core/error.h"
#include "airbrush/core/read_file.h"
#include "airbrush/geometry/load_mesh.h"
#include "bench_support.h"

namespace airbrush {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kNewlines = 600'000'000;
const char kHead[] = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
const char kTail[] = "f 1 2 3\n";

// The two files, written once per run into the temporary folder, and removed at exit.
struct BombFiles {
  fs::path dir = fs::temp_directory_path() / ("airbrush_bench_bomb_" + std::to_string(::getpid()));
  fs::path plain = dir / "newlines.obj", packed = dir / "newlines.obj.gz";
  BombFiles() {
    fs::create_directories(dir);
    const std::string block(1 << 20, '\n');
    std::ofstream out(plain, std::ios::binary);
    gzFile gz = gzopen(packed.c_str(), "wb9");
    const auto put = [&](const char* data, std::size_t n) {
      out.write(data, static_cast<std::streamsize>(n));
      gzwrite(gz, data, static_cast<unsigned>(n));
    };
    put(kHead, sizeof kHead - 1);
    for (std::size_t done = 0; done < kNewlines; done += block.size())
      put(block.data(), std::min(block.size(), kNewlines - done));
    put(kTail, sizeof kTail - 1);
    gzclose(gz);
  }
  ~BombFiles() { fs::remove_all(dir); }
};

const BombFiles& files() {
  static const BombFiles f;
  return f;
}

void report(benchmark::State& state, const std::array<double, 3>& r) {
  state.counters["ratio_to_page_cache_read"] = r[0];
  state.counters["load_ms"] = r[1] * 1e3;
  state.counters["page_cache_read_ms"] = r[2] * 1e3;
}

void BM_NewlinesObj(benchmark::State& state) {
  const BombFiles& f = files();
  for (auto _ : state) {
    const auto r = bench::median_ratio(
        5, [&] { benchmark::DoNotOptimize(load_mesh(f.plain.string()).triangles.size()); },
        [&] { benchmark::DoNotOptimize(read_file_bytes(f.plain.string(), "a file").size()); });
    report(state, r);
  }
}

void BM_NewlinesObjGz(benchmark::State& state) {
  const BombFiles& f = files();
  for (auto _ : state) {
    const auto r = bench::median_ratio(
        5,
        [&] {
          try {
            load_mesh(f.packed.string());
          } catch (const Error& e) {
            benchmark::DoNotOptimize(e.what());
          }
        },
        [&] { benchmark::DoNotOptimize(read_file_bytes(f.plain.string(), "a file").size()); });
    report(state, r);
  }
}

BENCHMARK(BM_NewlinesObj)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NewlinesObjGz)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace airbrush

BENCHMARK_MAIN();
