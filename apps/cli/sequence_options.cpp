#include "sequence_options.h"

#include <glob.h>

#include <algorithm>

#include "airbrush/core/error.h"
#include "cli_common.h"

namespace airbrush::cli {

void add_sequence_options(CLI::App& cmd, SequenceOptions& o, const std::string& outputs) {
  cmd.add_option("--turntable", o.turntable, "N frames around the vertical axis" + outputs)
      ->check(CLI::Range(1, 100000));
  cmd.add_option("--camera-path", o.camera_path,
                 "The camera moving through keyframes (JSON: {\"keys\": [{\"time\": 0, \"eye\": [x, y, z], "
                 "\"target\": [...], \"up\": [...], \"fov\": 30}, ...]}) at --fps" +
                     outputs + "; see docs/ANIMATION.md")
      ->type_name("PATH.json");
  cmd.add_option("--sequence", o.sequence,
                 "A mesh sequence of one topology, a frame a file, in name order, instead of a mesh: a glob "
                 "('frames/*.obj', quoted), framed as its first frame")
      ->type_name("GLOB");
  cmd.add_flag(
      "--animate", o.animate,
      "Play the glTF or GLB mesh's first animation (skinned and morph targets, on the CPU) at --fps, "
      "framed as its first frame; see docs/ANIMATION.md");
  cmd.add_option("--frames", o.frames,
                 "With --turntable N, --camera-path or --sequence: only frames A:B (inclusive, 0-based), "
                 "named and drawn as in the full run");
}

Camera FrameSequence::camera(int index, const ViewRequest& view, const FrameBounds& bounds) const {
  return sequence_view(view, bounds, index, turntable, camera_path ? &*camera_path : nullptr, fps);
}

FrameSequence check_frame_sequence(const SequenceOptions& o, const ViewRequest& view,
                                   const MeshOptions& mesh) {
  FrameSequence s;
  s.turntable = o.turntable;
  if (o.fps >= 0) s.fps = o.fps;
  // --camera-path: read (a bad file is an error now, before the mesh loads), one sequence at a time, and
  // the camera is the path's alone.
  if (!o.camera_path.empty()) {
    if (o.turntable > 0) throw Error::in_field("camera_path", "one sequence at a time: not with --turntable");
    const CameraParams& c = view.camera;
    for (const auto& [key, set] :
         {std::pair{"eye", c.eye.has_value()}, std::pair{"target", c.target.has_value()},
          std::pair{"dir", c.view_dir.has_value()}})
      if (set) throw Error::in_field(key, "the camera path gives the camera (not with --camera-path)");
    s.camera_path = load_camera_path(o.camera_path);
    if (s.camera_path->frame_count(s.fps) > 1000000)
      throw Error::in_field("camera_path", "over a million frames at " + std::to_string(s.fps) + " fps");
  }
  // --sequence: its glob's files in name order, one sequence at a time, and in place of a mesh.
  if (!o.sequence.empty()) {
    if (o.turntable > 0 || !o.camera_path.empty())
      throw Error::in_field("sequence", "one sequence at a time: not with --turntable or --camera-path");
    if (mesh.meshes != MeshOptions{}.meshes)
      throw Error::in_field("sequence", "gives the meshes: give a mesh or --sequence, not both");
    glob_t found{};
    const int r = ::glob(o.sequence.c_str(), GLOB_NOSORT, nullptr, &found);
    for (std::size_t i = 0; r == 0 && i < found.gl_pathc; ++i) s.sequence.emplace_back(found.gl_pathv[i]);
    ::globfree(&found);
    if (s.sequence.empty())
      throw Error::in_field("sequence", "'" + printable_line(o.sequence) + "' matches no file");
    std::sort(s.sequence.begin(), s.sequence.end());
  }
  // --animate: the one mesh's animation, read now (a file without one is an error before anything renders).
  if (o.animate) {
    if (o.turntable > 0 || !o.camera_path.empty() || !o.sequence.empty())
      throw Error::in_field("animate",
                            "one sequence at a time: not with --turntable, --camera-path or --sequence");
    if (mesh.meshes.size() != 1 || mesh.meshes.front().rfind("builtin:", 0) == 0)
      throw Error::in_field("animate", "plays one glTF or GLB file's animation: give one such mesh");
    s.animation = std::make_shared<const MeshAnimation>(MeshAnimation::load(mesh.meshes.front()));
    if (s.animation->frame_count(s.fps) > 1000000)
      throw Error::in_field("animate", "over a million frames at " + std::to_string(s.fps) + " fps");
  }
  s.frames = parse_frames(o.frames, s.sequence_length());
  return s;
}

void check_same_topology(std::size_t first_vertices, const std::vector<glm::uvec3>& first_triangles,
                         const std::string& first_file, std::size_t vertices,
                         const std::vector<glm::uvec3>& triangles, const std::string& file) {
  if (vertices == first_vertices && triangles == first_triangles) return;
  throw Error(file, "has another topology than the sequence's first frame " + first_file + " (" +
                        std::to_string(vertices) + " vertices and " + std::to_string(triangles.size()) +
                        " triangles against " + std::to_string(first_vertices) + " and " +
                        std::to_string(first_triangles.size()) + ", or other faces)");
}

void check_same_topology(const Mesh& first, const std::string& first_file, const Mesh& frame,
                         const std::string& file) {
  check_same_topology(first.positions.size(), first.triangles, first_file, frame.positions.size(),
                      frame.triangles, file);
}

}  // namespace airbrush::cli
