// The options that make a run a sequence of frames, as `render`, `lines` and each batch job take them:
// --turntable N, --camera-path PATH.json and --sequence GLOB (one of them), with --frames A:B and --fps. One
// registration and one check, so that every command reads them alike.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "airbrush/geometry/mesh.h"
#include "airbrush/geometry/mesh_animation.h"
#include "airbrush/lines/camera.h"
#include "airbrush/lines/camera_path.h"
#include "airbrush/lines/view_request.h"
#include "cli_parse.h"
#include "mesh_options.h"

namespace airbrush::cli {

/// The sequence options as given, before any checking (0, empty, negative: not given).
struct SequenceOptions {
  int turntable = 0;
  std::string camera_path, sequence, frames;
  int fps = -1;
  bool animate = false;  ///< --animate: the glTF mesh's first animation
};

/// Registers --turntable, --camera-path, --sequence, --animate and --frames on `cmd` (--fps, whose meaning
/// differs by command, each command registers itself). `outputs` says what a sequence writes, for the help.
void add_sequence_options(CLI::App& cmd, SequenceOptions& o, const std::string& outputs);

/// A checked sequence: a turntable's, a camera path's or a mesh sequence's frames, or none.
struct FrameSequence {
  int turntable = 0;
  std::optional<CameraPath> camera_path;           ///< --camera-path, read when checked
  std::vector<std::string> sequence;               ///< --sequence: the files its glob matches, in name order
  std::shared_ptr<const MeshAnimation> animation;  ///< --animate: the mesh's, read when checked
  int fps = 24;                                    ///< --fps: a camera path's sampling (and a video's rate)
  FrameRange frames;                               ///< --frames (all of them by default)

  /// Frames in the sequence: a turntable's, a camera path's, a mesh sequence's, or 0 for a single picture.
  int sequence_length() const {
    return turntable > 0 ? turntable
           : camera_path ? camera_path->frame_count(fps)
           : animation   ? animation->frame_count(fps)
                         : static_cast<int>(sequence.size());
  }
  /// Frame `index`'s camera: `view` turned for a turntable, or the camera path's at index / fps, framed to
  /// `bounds` as render frames it.
  Camera camera(int index, const ViewRequest& view, const FrameBounds& bounds) const;
};

/// Checks `o` against the view (a camera path gives the camera: no --eye, --target or --dir) and the mesh
/// options (a mesh sequence gives the meshes), reads the camera path and expands the glob. Throws
/// Error::in_field naming the option by its key.
FrameSequence check_frame_sequence(const SequenceOptions& o, const ViewRequest& view,
                                   const MeshOptions& mesh);

/// Throws Error(file, ...) unless `frame` has `first`'s topology (vertex count and faces as the files give
/// them): a mesh sequence's frames must.
void check_same_topology(const Mesh& first, const std::string& first_file, const Mesh& frame,
                         const std::string& file);
/// The same for topologies given by their vertex counts and triangles.
void check_same_topology(std::size_t first_vertices, const std::vector<glm::uvec3>& first_triangles,
                         const std::string& first_file, std::size_t vertices,
                         const std::vector<glm::uvec3>& triangles, const std::string& file);

}  // namespace airbrush::cli
