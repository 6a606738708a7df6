// CameraPath: a camera moving through keyframes (eye, target, up and field of view at given times), for
// sequences (`render --camera-path`): interpolated by a cubic through every key, so the camera is exactly a
// key's at that key's time and moves smoothly between.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "airbrush/lines/camera.h"

namespace airbrush {

struct CameraKey {
  double time = 0.0;  ///< seconds from the start, increasing from key to key
  glm::vec3 eye{0.0f};
  std::optional<glm::vec3> target;  ///< given in every key or in none (then: the mesh's centre)
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  std::optional<float> fov_degrees;  ///< given in every key or in none (then: the view's)

  bool operator==(const CameraKey&) const = default;
};

struct CameraPath {
  std::vector<CameraKey> keys;  ///< at least two; the first at time 0

  /// The last key's time.
  double duration() const { return keys.empty() ? 0.0 : keys.back().time; }
  /// Frames at `fps` from time 0 to the last key, both included: floor(duration * fps) + 1.
  int frame_count(double fps) const;
  bool operator==(const CameraPath&) const = default;
};

/// Reads {"keys": [{"time": 0, "eye": [x, y, z], "target": [x, y, z], "up": [0, 1, 0], "fov": 30}, ...]}.
/// Strict: unknown keys, a first time other than 0, times that do not increase, a target or fov in some
/// keys only, an eye on its target, an up along the view and non-finite numbers are Errors naming `where`
/// and the JSON path.
CameraPath parse_camera_path(const nlohmann::json& json, const std::string& where);
/// Reads a camera path file.
CameraPath load_camera_path(const std::string& path);

/// The camera at time `t` (clamped to the path): `base` (size, projection, margin) with the eye, target, up
/// and field of view of the path at t. Eye and target follow a Catmull-Rom cubic in time (tangents from the
/// neighbouring keys, by their times; the ends flat), up the same made unit, the field of view the same.
CameraParams camera_at(const CameraPath& path, double t, const CameraParams& base);

}  // namespace airbrush
