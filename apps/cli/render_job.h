// What `airbrush render` takes, checked before anything is loaded, and a RenderSession that renders such
// jobs one after another, keeping what consecutive jobs share: the GL context, the mesh with its topology
// and renderer, the look, and its map. `render` runs one job; `batch` runs many in one process.
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <glm/vec3.hpp>

#include "airbrush/core/frame_path.h"
#include "airbrush/lines/camera.h"
#include "airbrush/lines/camera_path.h"
#include "airbrush/look/look.h"
#include "airbrush/render/gl_context.h"
#include "airbrush/render/portrait.h"
#include "airbrush/render/render_vector.h"
#include "airbrush/render/renderer.h"
#include "airbrush/video/video_file.h"
#include "cli_parse.h"
#include "render_options.h"
#include "sequence_options.h"

namespace airbrush::cli {

/// A render job with every option that needs no file parsed and checked (its sequence among them).
struct RenderJob : FrameSequence {
  RenderOptions options;
  ViewRequest view;  ///< size, camera and light, checked
  LineMethod method = LineMethod::strokes;
  std::optional<std::optional<glm::vec3>> background;  ///< --background: a color, or nullopt (transparent)
  std::optional<SurfaceColor> color;                   ///< --color
  bool vector_output = false;                          ///< -o names an .svg or .pdf
  VectorOptions vector;
  bool video_output = false;  ///< -o names an .mp4, .webm or .gif: all the frames in one file
  VideoSettings video;

  /// Frame `index` of the job as a portrait request.
  PortraitRequest request(int index) const;
  /// The files the job writes, frame by frame (none for `-o -`; one for a video).
  std::vector<std::string> outputs() const;
};

/// Checks `o`: the view, colors, the line method, the frame range and the output's format. Throws
/// Error::in_field naming the option by its key ("line_method"; the CLI prints "--line-method").
RenderJob check_render_job(const RenderOptions& o);

/// Renders jobs through one PortraitRenderer (one GL context), reusing the mesh, look and map of the
/// previous job when they are the same.
class RenderSession {
 public:
  struct Result {
    int frames = 0;  ///< frames written
    std::size_t triangles = 0, lines = 0, segments = 0;
    PenTravel pen;  ///< vector output: the last frame's pen travel
  };
  /// Renders the job's frames and writes each atomically; `on_frame` is called after each. Throws Error.
  Result run(const RenderJob& job, const std::function<void()>& on_frame = {});

  /// Renders the job's first frame once to warm up, then `frames` times, timing each (`--stats`); the last
  /// picture is written to the job's output (a vector drawing is written every frame, as part of its time).
  FrameTiming time(const RenderJob& job, int frames);

  const MeshData& mesh() const { return *mesh_; }
  /// How often a mesh, a look and a map were loaded or built (not reused from the previous job).
  int meshes_loaded() const { return meshes_loaded_; }
  int looks_loaded() const { return looks_loaded_; }
  int maps_built() const { return portrait_.maps_built(); }
  const HeadlessGl& gl() { return portrait_.gl(); }

 private:
  void load_look(const RenderJob& job);
  void use_mesh(const RenderJob& job);
  /// A mesh sequence's frame `i`: loaded and checked to have the first frame's topology (its file named
  /// otherwise).
  void use_sequence_frame(const RenderJob& job, int i);
  /// Frame `i`'s request; a mesh sequence's frame loaded and framed as the sequence's first frame.
  PortraitRequest request(const RenderJob& job, int i);
  struct SequenceStart {
    std::string key;                       ///< the options and first file it was made from
    Mesh mesh;                             ///< the first frame as loaded, to compare the others with
    std::shared_ptr<const MeshData> data;  ///< the first frame, whose bounds frame every frame
  };
  std::optional<SequenceStart> sequence_start_;
  /// An animation's frame `i`: the mesh posed at i / fps, framed as its first frame.
  void use_animation_frame(const RenderJob& job, int i);
  std::optional<SequenceStart> animation_start_;  ///< its first frame (the Mesh unused)

  PortraitRenderer portrait_;
  std::string mesh_key_;
  std::shared_ptr<const MeshData> mesh_;
  bool look_loaded_ = false;
  std::string look_path_;
  Look look_;
  /// Draws the job's frames in turn by `draw(index)`, counting them into `result`, `on_frame` after each.
  void each_frame(const RenderJob& job, Result& result, const std::function<void()>& on_frame,
                  const std::function<void(int)>& draw);
  Image spare_frame();              ///< a frame whose file is written, its memory reused, or an empty one
  void recycle_frame(Image frame);  ///< a frame written, for spare_frame to hand out again
  Image frame_;                     ///< the last timed frame, its memory reused
  std::mutex spare_mutex_;
  std::vector<Image> spare_;  ///< frames written (by run's writer thread), for the next ones
  std::string warned_for_;    ///< the mesh and look the look's unmatched part rules were last reported for
  int meshes_loaded_ = 0, looks_loaded_ = 0;
};

}  // namespace airbrush::cli
