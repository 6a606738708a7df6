// Turntables: the Lee Perry-Smith head's 24-frame turntable at 1024x1280, written to PNGs as `airbrush
// render --turntable` writes them (each frame encoded and written on the writer's thread while the next one
// renders), against the same 24 frames rendered with no file at all, and against writing each PNG before
// rendering the next (how it was before), in the same run.
//
//   ratio_to_no_files = pipelined to PNG / no files        (the bound: at most 1.1)
//   serial_ratio_to_no_files = render, then write, frame by frame / no files
#include <benchmark/benchmark.h>

#include <filesystem>

#include "airbrush/core/background_writer.h"
#include "airbrush/geometry/load_mesh.h"
#include "airbrush/image/image_io.h"
#include "airbrush/render/portrait.h"
#include "airbrush/video/video_file.h"
#include "bench_support.h"

namespace airbrush {
namespace {

constexpr int kFrames = 24;

void BM_HeadTurntableToPngVsNoFiles(benchmark::State& state) {
  const std::string path = bench::shared_path("meshes/human/leeperrysmith_head.glb");
  if (path.empty()) return state.SkipWithError("../shared/data is absent");
  const auto mesh = make_mesh_data(build_topology(load_mesh(path)));
  const Look look = default_look();
  PortraitRenderer portrait;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "airbrush_bench_turntable";
  std::filesystem::create_directories(dir);
  const auto request = [](int i) {
    PortraitRequest r;
    r.width = 1024, r.height = 1280;
    r.turntable = true, r.turntable_degrees = 360.0f * static_cast<float>(i) / kFrames;
    return r;
  };
  const auto file = [&](int i) { return (dir / ("head_" + std::to_string(i) + ".png")).string(); };
  Image image;
  const auto no_files = [&] {
    for (int i = 0; i < kFrames; ++i) portrait.render_into(mesh, look, request(i), image);
  };
  const auto serial = [&] {
    for (int i = 0; i < kFrames; ++i) {
      portrait.render_into(mesh, look, request(i), image);
      write_image(image, file(i));
    }
  };
  const auto pipelined = [&] {
    BackgroundWriter writer(1);
    std::vector<Image> frames(3);
    for (int i = 0; i < kFrames; ++i) {
      Image& frame = frames[static_cast<std::size_t>(i) % frames.size()];  // free: the writer keeps one
      portrait.render_into(mesh, look, request(i), frame);                 // waiting and one being written
      writer.push([&frame, f = file(i)] { write_image(frame, f); });
    }
    writer.finish();
  };
  portrait.render_into(mesh, look, request(0), image);  // warm-up: upload, map, shaders
  double p = 0, s = 0, n = 0;
  for (auto _ : state) {
    const auto ratio = bench::median_ratio(1, pipelined, no_files);
    p = ratio[1], n = ratio[2];
    s = bench::median_seconds(1, serial);
  }
  state.counters["no_files_s"] = n;
  state.counters["pipelined_s"] = p;
  state.counters["serial_s"] = s;
  state.counters["ratio_to_no_files"] = p / n;
  state.counters["serial_ratio_to_no_files"] = s / n;
  state.counters["fps"] = kFrames / p;
  state.counters["png_kb"] = static_cast<double>(std::filesystem::file_size(file(0))) / 1024.0;
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_HeadTurntableToPngVsNoFiles)->Iterations(3)->Unit(benchmark::kSecond);

// A 360-frame, 1-degree-a-frame turntable of the head at 1024x1280 to one MP4 (H.264, the CLI's settings)
// against the same turntable to 360 PNGs (pipelined, as the CLI writes them), in the same run.
//
//   ratio_mp4_to_png = MP4 / PNGs        (issue 29's bound: at most 1.2)
void BM_HeadTurntableToMp4VsPngs(benchmark::State& state) {
  constexpr int kTurn = 360;
  const std::string path = bench::shared_path("meshes/human/leeperrysmith_head.glb");
  if (path.empty()) return state.SkipWithError("../shared/data is absent");
  const auto mesh = make_mesh_data(build_topology(load_mesh(path)));
  const Look look = default_look();
  PortraitRenderer portrait;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "airbrush_bench_mp4";
  std::filesystem::create_directories(dir);
  const auto request = [](int i) {
    PortraitRequest r;
    r.width = 1024, r.height = 1280;
    r.turntable = true, r.turntable_degrees = 360.0f * static_cast<float>(i) / kTurn;
    return r;
  };
  const auto to_pngs = [&] {
    BackgroundWriter writer(1);
    std::vector<Image> frames(3);
    for (int i = 0; i < kTurn; ++i) {
      Image& frame = frames[static_cast<std::size_t>(i) % frames.size()];
      portrait.render_into(mesh, look, request(i), frame);
      writer.push(
          [&frame, f = (dir / ("f_" + std::to_string(i) + ".png")).string()] { write_image(frame, f); });
    }
    writer.finish();
  };
  const std::string mp4 = (dir / "turn.mp4").string();
  const auto to_mp4 = [&] {
    VideoWriter video(mp4, mp4, 1024, 1280, VideoSettings{});
    Image frame;
    for (int i = 0; i < kTurn; ++i) {
      portrait.render_into(mesh, look, request(i), frame);
      video.add(frame);
    }
    video.finish();
  };
  Image image;
  portrait.render_into(mesh, look, request(0), image);  // warm-up
  double png_s = 0, mp4_s = 0;
  for (auto _ : state) {
    const auto ratio = bench::median_ratio(1, to_mp4, to_pngs);
    mp4_s = ratio[1], png_s = ratio[2];
  }
  state.counters["pngs_s"] = png_s;
  state.counters["mp4_s"] = mp4_s;
  state.counters["ratio_mp4_to_png"] = mp4_s / png_s;
  state.counters["mp4_mb"] = static_cast<double>(std::filesystem::file_size(mp4)) / 1048576.0;
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_HeadTurntableToMp4VsPngs)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace airbrush

BENCHMARK_MAIN();
