// Turntables: the Lee Perry-Smith head's 24-frame turntable at 1024x1280, written to PNGs as `airbrush
// render --turntable` writes them (each frame encoded and written on the writer's thread while the next one
// renders), against the same 24 frames rendered with no file at all, and against writing each PNG before
// rendering the next (how it was before), in the same run.
//
//   ratio_to_no_files = pipelined to PNG / no files        (the bound: at most 1.1)
//   serial_ratio_to_no_files = render, then write, frame by frame / no files
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <vector>

#include "airbrush/core/background_writer.h"
#include "airbrush/geometry/load_mesh.h"
#include "airbrush/image/image_io.h"
#include "airbrush/render/portrait.h"
#include "airbrush/video/video_file.h"
#include "bench_support.h"

namespace airbrush {
namespace {

// The head, its look and a renderer, turned in `frames` steps at 1024x1280, with a folder for its files.
struct HeadTurntable {
  std::shared_ptr<const MeshData> mesh;
  Look look = default_look();
  PortraitRenderer portrait;
  std::filesystem::path dir;
  int frames = 0;
  // One rendering, two waiting, one being written, as in the CLI; kept from turntable to turntable, as the
  // CLI keeps its spare frames (a fresh frame's pages each cost a fault on first touch: a tenth of a
  // turntable).
  std::vector<Image> images = std::vector<Image>(4);

  void render(int i, Image& into) {
    PortraitRequest r;
    r.width = 1024, r.height = 1280;
    r.turntable = true, r.turntable_degrees = 360.0f * static_cast<float>(i) / static_cast<float>(frames);
    portrait.render_into(mesh, look, r, into);
  }
  std::string png(int i) const { return (dir / ("head_" + std::to_string(i) + ".png")).string(); }
  // Every frame to a PNG, each written while the next renders, as `airbrush render --turntable` does.
  void to_pngs() {
    BackgroundWriter writer(2);
    for (int i = 0; i < frames; ++i) {
      Image& image = images[static_cast<std::size_t>(i) % images.size()];
      render(i, image);
      writer.push([&image, f = png(i)] { write_image(image, f); });
    }
    writer.finish();
  }
  ~HeadTurntable() { std::filesystem::remove_all(dir); }
};

// The head's turntable of `frames`, warmed up (upload, map, shaders), or null where the data is absent.
std::unique_ptr<HeadTurntable> head_turntable(int frames, const std::string& folder) {
  const std::string path = bench::shared_path("meshes/human/leeperrysmith_head.glb");
  if (path.empty()) return nullptr;
  auto t = std::make_unique<HeadTurntable>();
  t->mesh = make_mesh_data(build_topology(load_mesh(path)));
  t->frames = frames;
  t->dir = std::filesystem::temp_directory_path() / folder;
  std::filesystem::create_directories(t->dir);
  Image image;
  t->render(0, image);
  return t;
}

void BM_HeadTurntableToPngVsNoFiles(benchmark::State& state) {
  const auto t = head_turntable(24, "airbrush_bench_turntable");
  if (!t) return state.SkipWithError("../shared/data is absent");
  Image image;
  const auto no_files = [&] {
    for (int i = 0; i < t->frames; ++i) t->render(i, image);
  };
  const auto serial = [&] {
    for (int i = 0; i < t->frames; ++i) {
      t->render(i, image);
      write_image(image, t->png(i));
    }
  };
  double p = 0, s = 0, n = 0, r = 0;
  for (auto _ : state) {
    // Five pairs, each pipelined then no files under the same load: the median of the pairs' ratios.
    const auto ratio = bench::median_ratio(
        5, [&] { t->to_pngs(); }, no_files);
    r = ratio[0], p = ratio[1], n = ratio[2];
    s = bench::median_seconds(3, serial);
  }
  state.counters["no_files_s"] = n;
  state.counters["pipelined_s"] = p;
  state.counters["serial_s"] = s;
  state.counters["ratio_to_no_files"] = r;
  state.counters["serial_ratio_to_no_files"] = s / n;
  state.counters["fps"] = t->frames / p;
  state.counters["png_kb"] = static_cast<double>(std::filesystem::file_size(t->png(0))) / 1024.0;
}
BENCHMARK(BM_HeadTurntableToPngVsNoFiles)->Iterations(1)->Unit(benchmark::kSecond);

// A 360-frame, 1-degree-a-frame turntable of the head at 1024x1280 to one MP4 (H.264, the CLI's settings)
// against the same turntable to 360 PNGs (pipelined, as the CLI writes them), in the same run; both written
// as the CLI writes them.
//
//   ratio_mp4_to_png = MP4 / PNGs        (issue 29's bound: at most 1.2)
void BM_HeadTurntableToMp4VsPngs(benchmark::State& state) {
  const auto t = head_turntable(360, "airbrush_bench_mp4");
  if (!t) return state.SkipWithError("../shared/data is absent");
  const std::string mp4 = (t->dir / "turn.mp4").string();
  // As the CLI writes a video: each frame encoded while the next renders, in turn.
  const auto to_mp4 = [&] {
    VideoWriter video(mp4, mp4, 1024, 1280, VideoSettings{});
    BackgroundWriter encoder(2, /*in_turn=*/true);
    for (int i = 0; i < t->frames; ++i) {
      Image& image = t->images[static_cast<std::size_t>(i) % t->images.size()];
      t->render(i, image);
      encoder.push([&video, &image] { video.add(image); });
    }
    encoder.finish();
    video.finish();
  };
  double png_s = 0, mp4_s = 0, r = 0;
  for (auto _ : state) {
    // Three pairs, each PNGs then MP4 under the same load: the median of the pairs' ratios (one pair moved
    // from 1.16 to 1.38 with the machine's load, run to run).
    const auto ratio = bench::median_ratio(3, to_mp4, [&] { t->to_pngs(); });
    r = ratio[0], mp4_s = ratio[1], png_s = ratio[2];
  }
  state.counters["pngs_s"] = png_s;
  state.counters["mp4_s"] = mp4_s;
  state.counters["ratio_mp4_to_png"] = r;
  state.counters["mp4_mb"] = static_cast<double>(std::filesystem::file_size(mp4)) / 1048576.0;
}
BENCHMARK(BM_HeadTurntableToMp4VsPngs)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace airbrush

BENCHMARK_MAIN();
