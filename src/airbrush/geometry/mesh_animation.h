// MeshAnimation: a glTF's first animation played on the CPU, as assimp reads it: node transforms from their
// keys (positions and scales linear, rotations slerped), morph-target weights from theirs, and linear blend
// skinning (each vertex the weighted sum of its joints' transforms of it). pose(t) is the mesh load_mesh
// reads from the file, its vertices moved to time t: the same vertices and faces, frame after frame, so a
// played animation is a mesh sequence. Step and cubic-spline keys are interpolated linearly (their values
// at the keys are exact); only the first animation plays; cameras and lights in the file are not used.
#pragma once

#include <memory>
#include <string>

#include "airbrush/geometry/mesh.h"

namespace airbrush {

class MeshAnimation {
 public:
  /// The first animation of the glTF or GLB file at `path` (optionally .gz). Throws Error naming the file
  /// when it cannot be read or holds no animation.
  static MeshAnimation load(const std::string& path);
  MeshAnimation(MeshAnimation&&) noexcept;
  MeshAnimation& operator=(MeshAnimation&&) noexcept;
  ~MeshAnimation();

  /// Its name in the file ("" for none) and length in seconds.
  const std::string& name() const;
  double duration_seconds() const;
  /// Frames at `fps` from 0 to the end, both included: floor(duration x fps) + 1.
  int frame_count(int fps) const;

  /// The mesh at `seconds` (clamped to 0 .. the duration): load_mesh's mesh of the file, posed.
  Mesh pose(double seconds) const;

 private:
  struct State;
  explicit MeshAnimation(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace airbrush
