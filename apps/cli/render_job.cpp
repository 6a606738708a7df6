#include "render_job.h"

#include <algorithm>

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <tuple>

#include <glm/geometric.hpp>

#include "airbrush/core/atomic_file.h"
#include "airbrush/core/background_writer.h"
#include "airbrush/core/error.h"
#include "airbrush/core/file_kind.h"
#include "airbrush/core/limits.h"
#include "airbrush/geometry/load_mesh.h"
#include "airbrush/image/color.h"
#include "airbrush/image/image_io.h"
#include "airbrush/look/look_map.h"
#include "airbrush/vector/vector_file.h"
#include "cli_common.h"

namespace airbrush::cli {

std::vector<std::string> RenderJob::outputs() const {
  std::vector<std::string> files;
  if (options.out.empty() || options.out == "-") return files;
  if (sequence_length() == 0 || video_output) return {options.out};
  for (int i = frames.first; i <= frames.last; ++i) files.push_back(frame_path(options.out, i));
  return files;
}

namespace {

// The --vector-* options: checked, defaulted, and an error where the output is not a drawing (or, for
// --vector-merge, not one of centerlines), so that none is silently ignored.
void check_vector_options(const RenderOptions& o, RenderJob& job) {
  const std::pair<const char*, bool> given[] = {{"vector_shading", !o.vector_shading.empty()},
                                                {"vector_strokes", !o.vector_strokes.empty()},
                                                {"vector_hidden", o.vector_hidden},
                                                {"vector_merge", o.vector_merge >= 0.0f},
                                                {"vector_soften", o.vector_soften >= 0.0f}};
  if (!job.vector_output)
    for (const auto& [key, set] : given)
      if (set)
        throw Error::in_field(key, "is for SVG and PDF output; " +
                                       (o.out == "-" ? std::string("'-' writes no file")
                                                     : "'" + printable_line(o.out) + "' is an image") +
                                       " (it would change nothing)");
  VectorRequest request{o.vector_shading, o.vector_strokes, o.vector_hidden, std::nullopt};
  if (o.vector_merge >= 0.0f) request.merge_pixels = o.vector_merge;
  if (o.vector_soften >= 0.0f) request.soften_pixels = o.vector_soften;
  job.vector = check_vector_request(request);
  check_vector_file_options(job.vector, o.out);
}

// --fps and --video-crf: checked against the format and the size, and an error for any other output.
void check_video_options(const RenderOptions& o, RenderJob& job) {
  if (!job.video_output) {
    for (const auto& [key, set] : {std::pair{"fps", o.fps >= 0 && !job.camera_path && !job.animation},
                                   std::pair{"video_crf", o.video_crf >= 0}})
      if (set) throw Error::in_field(key, "is for video output (.mp4, .webm, .gif; it would change nothing)");
    return;
  }
  if (o.stats || o.repeat > 0)
    throw Error::in_field("stats",
                          "times frames to an image or a drawing, not to a video (use -o - or a PNG)");
  if (o.bare) throw Error::in_field("bare", "is for timing PNG renders, not for videos");
  if (o.fps >= 0) job.video.fps = o.fps;
  if (o.video_crf >= 0) job.video.crf = o.video_crf;
  check_video_output(o.out, job.view.width, job.view.height, job.video);
}

}  // namespace

RenderJob check_render_job(const RenderOptions& o) {
  RenderJob job;
  job.options = o;
  job.view = view_request(o.view);
  if (!o.color.empty())
    job.color =
        parse_field("color", [&](const std::string& key) { return parse_surface_color(o.color, key); });
  if (!o.background.empty())
    job.background = o.background == "transparent"
                         ? std::nullopt
                         : std::optional<glm::vec3>(parse_field("background", [&](const std::string& key) {
                             return parse_hex_color(o.background, key);
                           }));
  job.method = parse_field("line_method",
                           [&](const std::string& key) { return parse_line_method(o.line_method, key); });
  static_cast<FrameSequence&>(job) = check_frame_sequence(o, job.view, o.mesh);
  job.video.fps = job.fps;

  if (o.profile && !o.stats) throw Error::in_field("profile", "times the passes of --stats (add --stats)");
  if (o.out.empty()) throw Error::in_field("output", "must not be empty");
  if (o.out == "-") {
    if (!o.stats && o.repeat == 0)
      throw Error::in_field("output", "'-' writes nothing; it is only for --stats");
  } else {
    const std::string ext = lower_extension(o.out);
    job.vector_output = is_vector_path(o.out);
    job.video_output = is_video_path(o.out);
    if (ext != ".png" && ext != ".exr" && !job.vector_output && !job.video_output)
      throw Error(
          o.out, "unsupported output format '" + ext + "' (use .png, .exr, .svg, .pdf, .mp4, .webm or .gif)");
  }
  check_vector_options(o, job);
  check_video_options(o, job);
  if (job.vector_output && job.method != LineMethod::strokes)
    throw Error::in_field("line_method", std::string("an SVG or PDF drawing is made of strokes; '") +
                                             line_method_name(job.method) +
                                             "' draws pixels only (use strokes)");
  if (job.vector_output && o.bare)
    throw Error::in_field("bare", "is for timing PNG renders, not for SVG or PDF");
  if (o.profile && job.vector_output)
    throw Error::in_field("profile", "times the passes of a picture, not of an SVG or PDF drawing");
  return job;
}

void RenderSession::use_sequence_frame(const RenderJob& job, int i) {
  MeshOptions options = job.options.mesh;
  options.meshes = {job.sequence.front()};
  const std::string start_key = options.key();
  if (!sequence_start_ || sequence_start_->key != start_key)
    sequence_start_ = SequenceStart{start_key, airbrush::load_mesh(job.sequence.front()), load_mesh(options)};
  const std::string& file = job.sequence[static_cast<std::size_t>(i)];
  if (i > 0)
    check_same_topology(sequence_start_->mesh, job.sequence.front(), airbrush::load_mesh(file), file);
  options.meshes = {file};
  if (mesh_ && mesh_key_ == options.key()) return;
  mesh_ = i == 0 ? sequence_start_->data : load_mesh(options);
  mesh_key_ = options.key();
  ++meshes_loaded_;
}

void RenderSession::use_animation_frame(const RenderJob& job, int i) {
  const std::string key = job.options.mesh.key() + "\nanimate";
  if (!animation_start_ || animation_start_->key != key)
    animation_start_ = SequenceStart{key, {}, posed_mesh(*job.animation, 0.0, job.options.mesh)};
  mesh_ = i == 0 ? animation_start_->data : posed_mesh(*job.animation, double(i) / job.fps, job.options.mesh);
  mesh_key_ = key + "\n" + std::to_string(i);
  ++meshes_loaded_;
}

PortraitRequest RenderSession::request(const RenderJob& job, int i) {
  PortraitRequest r = job.request(i);
  if (!job.sequence.empty()) {
    use_sequence_frame(job, i);
    r.framed_to = sequence_start_->data->frame_bounds();
  }
  if (job.animation) {
    use_animation_frame(job, i);
    r.framed_to = animation_start_->data->frame_bounds();
  }
  return r;
}

void RenderSession::use_mesh(const RenderJob& job) {
  if (!job.sequence.empty()) return use_sequence_frame(job, job.frames.first);
  if (job.animation) return use_animation_frame(job, job.frames.first);
  const std::string key = job.options.mesh.key();
  if (mesh_ && key == mesh_key_) return;
  mesh_.reset();
  mesh_key_.clear();
  mesh_ = load_mesh(job.options.mesh);
  mesh_key_ = key;
  ++meshes_loaded_;
}

void RenderSession::load_look(const RenderJob& job) {
  if (look_loaded_ && job.options.look == look_path_) return;
  look_loaded_ = false;
  look_ = job.options.look.empty() ? default_look() : airbrush::load_look(job.options.look);
  look_path_ = job.options.look;
  look_loaded_ = true;
  ++looks_loaded_;
}

PortraitRequest RenderJob::request(int index) const {
  PortraitRequest r;
  static_cast<ViewRequest&>(r) = view;
  r.matcap = options.matcap;
  r.background = background;
  r.color = color;
  r.lines = !options.no_lines;
  r.blur = !options.no_blur;
  r.bare = options.bare;
  r.profile = options.profile;
  r.method = method;
  if (options.turntable > 0)
    r.turntable_degrees = 360.0f * static_cast<float>(index) / static_cast<float>(options.turntable),
    r.turntable = true;
  if (camera_path) r.camera = camera_at(*camera_path, static_cast<double>(index) / fps, view.camera);
  if (sequence_length() > 0) r.sequence_frame = index;
  return r;
}

FrameTiming RenderSession::time(const RenderJob& job, int frames) {
  load_look(job);  // first: a bad look is reported before a large mesh is loaded
  use_mesh(job);
  const std::vector<std::string> files = job.outputs();
  const PortraitRequest request = job.request(job.frames.first);
  if (job.vector_output)
    return portrait_.time_vector(mesh_, look_, request, job.vector, frames,
                                 [&](const VectorDrawing& drawing) {
                                   if (!files.empty()) write_vector_file(drawing, files.front());
                                 });
  FrameTiming timing = portrait_.time_frames(mesh_, look_, request, frames, frame_);
  if (!files.empty()) write_image(frame_, files.front());
  return timing;
}

void RenderSession::recycle_frame(Image frame) {
  std::lock_guard lock(spare_mutex_);
  spare_.push_back(std::move(frame));
}

Image RenderSession::spare_frame() {
  std::lock_guard lock(spare_mutex_);
  if (spare_.empty()) return {};
  Image frame = std::move(spare_.back());
  spare_.pop_back();
  return frame;
}

void RenderSession::each_frame(const RenderJob& job, Result& result, const std::function<void()>& on_frame,
                               const std::function<void(int)>& draw) {
  for (int i = job.frames.first; i <= job.frames.last; ++i) {
    draw(i);
    if (result.frames == 0 && warned_for_ != mesh_key_ + "\n" + look_path_) {
      warn_unmatched_rules(look_path_, look_, portrait_.unmatched_rules(), mesh_->name());
      warned_for_ = mesh_key_ + "\n" + look_path_;
    }
    ++result.frames;
    result.lines = portrait_.stats().lines_drawn;
    result.segments = portrait_.stats().segments_drawn;
    if (on_frame) on_frame();
  }
}

RenderSession::Result RenderSession::run(const RenderJob& job, const std::function<void()>& on_frame) {
  Result result;
  const std::vector<std::string> files = job.outputs();
  load_look(job);  // first: a bad look is reported before a large mesh is loaded
  use_mesh(job);
  if (job.video_output) {
    // One file for all the frames, in place of the old one only once the last frame is in it.
    replace_file_atomically(files.front(), [&](const std::string& temp) {
      VideoWriter video(temp, files.front(), job.view.width, job.view.height, job.video);
      // Each frame encoded while the next renders, in turn (the encoder takes them one at a time, in
      // order): two waiting at most.
      BackgroundWriter encoder(2, /*in_turn=*/true);
      each_frame(job, result, on_frame, [&](int i) {
        Image frame = spare_frame();
        portrait_.render_into(mesh_, look_, request(job, i), frame);
        encoder.push([this, &video, frame = std::move(frame)]() mutable {
          video.add(frame);
          recycle_frame(std::move(frame));
        });
      });
      encoder.finish();
      video.finish();
    });
  } else {
    // Each picture is encoded and written while the next renders (on the writer's idle-priority thread,
    // or here where it has fallen two behind): two waiting at most, so that at most four frames are alive
    // (rendering, two waiting, being written). One waiting had this thread do a fifth of a turntable's
    // frames itself, whenever a file's fsync held the writer up. Files are still written atomically,
    // started in order.
    BackgroundWriter writer(2);
    each_frame(job, result, on_frame, [&](int i) {
      const std::string file = files.empty() ? "" : files[static_cast<std::size_t>(i - job.frames.first)];
      if (job.vector_output) {
        const VectorDrawing drawing = portrait_.render_vector(mesh_, look_, request(job, i), job.vector);
        result.pen = pen_travel(drawing);
        if (!file.empty()) write_vector_file(drawing, file);
        return;
      }
      Image frame = spare_frame();
      portrait_.render_into(mesh_, look_, request(job, i), frame);
      if (!file.empty())
        writer.push([this, file, frame = std::move(frame)]() mutable {
          write_image(frame, file);
          recycle_frame(std::move(frame));
        });
    });
    writer.finish();
  }
  result.triangles = portrait_.shown_mesh() ? portrait_.shown_mesh()->topology().face_count() : 0;
  return result;
}

}  // namespace airbrush::cli
