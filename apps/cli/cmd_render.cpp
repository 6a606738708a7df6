// airbrush render [MESH] [options] -o OUT: the main job, a mesh rendered as an air-brushed portrait.
#include <chrono>
#include <iostream>
#include <memory>

#include "airbrush/image/image_io.h"
#include "airbrush/vector/vector_file.h"
#include "cli_common.h"
#include "progress.h"
#include "render_job.h"

namespace airbrush::cli {
namespace {

/// --stats / --repeat: renders the first frame N times after a warm-up and prints the timing JSON.
void run_timed(const RenderJob& job) {
  RenderSession session;
  const int n = std::max(job.options.repeat, 1);
  const FrameTiming timing = session.time(job, n);
  nlohmann::json stats = {{"frame_ms_median", median(timing.frame_ms)},
                          {"frames", n},
                          {"width", job.view.width},
                          {"height", job.view.height},
                          {"triangles", session.mesh().topology().face_count()},
                          {"lines", timing.stats.lines_drawn},
                          {"line_segments", timing.stats.segments_drawn},
                          {"line_method", line_method_name(job.method)},
                          {"bare", job.options.bare},
                          {"gl", session.gl().description()}};
  if (!timing.passes.empty()) {  // --profile: in the order run
    nlohmann::json passes = nlohmann::json::array();
    for (const auto& [name, ms] : timing.passes) passes.push_back({{"pass", name}, {"ms", median(ms)}});
    stats["passes_ms"] = std::move(passes);
  }
  if (job.vector_output) {
    nlohmann::json layers = nlohmann::json::array();
    for (const PenTravel::Layer& l : timing.pen.layers)
      layers.push_back({{"layer", l.label},
                        {"paths", l.paths},
                        {"points", l.points},
                        {"pen_up_px", l.pen_up_px},
                        {"pen_down_px", l.pen_down_px}});
    stats.update({{"vector_shading", vector_shading_name(job.vector.shading)},
                  {"region_paths", timing.pen.region_paths},
                  {"region_points", timing.pen.region_points},
                  {"vector_strokes", vector_strokes_name(job.vector.strokes)},
                  {"paths", timing.pen.paths},
                  {"points", timing.pen.points},
                  {"pen_up_px", timing.pen.pen_up_px},
                  {"pen_down_px", timing.pen.pen_down_px},
                  {"layers", std::move(layers)}});
  }
  print_json(stats);
}

void run_render(const RenderOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const RenderJob job = check_render_job(o);
  if (o.stats || o.repeat > 0) return run_timed(job);
  RenderSession session;
  const std::vector<std::string> files = job.outputs();
  if (job.sequence_length() > 0) {
    Progress progress(job.camera_path        ? "camera path"
                      : job.sequence.empty() ? "turntable"
                                             : "sequence",
                      job.frames.count());
    session.run(job, [&] { progress.step(); });
    std::cerr << "airbrush: wrote ";
    if (job.video_output)
      std::cerr << files.front() << " (" << job.frames.count() << " frames at " << job.video.fps << " fps, ";
    else if (files.size() == 1)
      std::cerr << "frame " << files.front() << " (";
    else
      std::cerr << files.size() << " frames " << files.front() << " .. " << files.back() << " (";
    std::cerr << static_cast<int>(ms_since(start)) << " ms)\n";
    return;
  }
  const RenderSession::Result r = session.run(job);
  std::cerr << "airbrush: wrote " << o.out << " (" << job.view.width << "x" << job.view.height << ", "
            << r.triangles << " triangles, ";
  if (job.vector_output)
    std::cerr << r.pen.paths << " paths"
              << (r.pen.region_paths ? " over " + std::to_string(r.pen.region_paths) + " " +
                                           vector_shading_name(job.vector.shading)
                                     : std::string());
  else
    std::cerr << r.lines << " lines";
  std::cerr << ", " << static_cast<int>(ms_since(start)) << " ms)\n";
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Render a mesh as an air-brushed portrait (headless; PNG, EXR, or SVG and PDF drawings)");
  add_render_options(*cmd, *o);
  cmd->callback([o] { run_render(*o); });
}

}  // namespace airbrush::cli
