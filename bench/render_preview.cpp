// The studio's stand-in while dragging, on the 871k-triangle dragon in a studio-sized viewport (700x750, the
// default window less its panels), each figure measured in the same run:
//   preview_fps      frames per second with the stand-in (what a drag shows; the target is 10 or more)
//   full_ms          a frame of the full mesh: what the viewport shows again after the drag (target: < 1000)
//   full_vs_preview  the two frames' ratio
//   stand_in_ms      simplifying and building the stand-in once, when the mesh is opened
#include <benchmark/benchmark.h>

#include "airbrush/geometry/load_mesh.h"
#include "airbrush/geometry/simplify.h"
#include "airbrush/look/look_map.h"
#include "airbrush/render/portrait.h"
#include "bench_support.h"

namespace airbrush {
namespace {

constexpr std::size_t kStandInFaces = 60000;  // as the studio (apps/studio/studio_app.cpp) makes it

void BM_DragonPreviewWhileDragging(benchmark::State& state) {
  const std::string path = bench::shared_path("meshes/classic/stanford_dragon_vrip.ply.gz");
  if (path.empty()) return state.SkipWithError("../shared/data is absent");
  const auto mesh = make_mesh_data(build_topology(load_mesh(path)));
  std::shared_ptr<const MeshData> stand_in;
  const double stand_in_s = bench::median_seconds(1, [&] {
    stand_in = make_mesh_data(build_topology(simplified_mesh(mesh->topology(), kStandInFaces)));
  });
  const Look look = default_look();
  const SphereMap map = build_map(look);  // as the studio gives its map: built once, uploaded once
  PortraitRenderer full, preview;
  PortraitRequest request;
  request.width = 700, request.height = 750;
  request.framed_to = mesh->frame_bounds();  // the stand-in framed as the dragon
  Image out;
  const auto draw = [&](PortraitRenderer& portrait, const std::shared_ptr<const MeshData>& drawn) {
    portrait.render_into(drawn, look, request, out, {map, 1});
  };
  draw(full, mesh);  // warm-up: the upload, shader compilation, the stroke scratch
  draw(preview, stand_in);
  double full_s = 0, preview_s = 0;
  for (auto _ : state) {
    preview_s = bench::median_seconds(9, [&] { draw(preview, stand_in); });
    full_s = bench::median_seconds(3, [&] { draw(full, mesh); });
  }
  state.counters["preview_fps"] = 1.0 / preview_s;
  state.counters["preview_ms"] = 1e3 * preview_s;
  state.counters["full_ms"] = 1e3 * full_s;
  state.counters["full_vs_preview"] = full_s / preview_s;
  state.counters["stand_in_ms"] = 1e3 * stand_in_s;
  state.counters["stand_in_faces"] = double(stand_in->topology().face_count());
  state.counters["full_faces"] = double(mesh->topology().face_count());
}
BENCHMARK(BM_DragonPreviewWhileDragging)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace airbrush

BENCHMARK_MAIN();
