#include "airbrush/lines/camera_path.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "airbrush/core/error.h"
#include "airbrush/core/json_object.h"

namespace airbrush {
namespace {

std::optional<glm::vec3> optional_point(JsonObject& o, const std::string& key) {
  const auto p = o.optional_triple(key);
  return p ? std::optional<glm::vec3>(glm::vec3((*p)[0], (*p)[1], (*p)[2])) : std::nullopt;
}

glm::vec3 required_point(JsonObject& o, const std::string& key) {
  if (const auto p = optional_point(o, key)) return *p;
  throw Error(o.where(), o.path_of(key) + ": missing");
}

// A cubic Hermite through values at the keys, Catmull-Rom tangents over non-uniform times, flat ends.
template <class T, class Get>
T spline(const std::vector<CameraKey>& keys, std::size_t i, double u, Get&& get) {
  const std::size_t n = keys.size();
  const auto tangent = [&](std::size_t k) {
    if (k == 0 || k + 1 == n) return T(0.0f);
    const double span = keys[k + 1].time - keys[k - 1].time;
    return T((get(keys[k + 1]) - get(keys[k - 1])) / float(span));
  };
  const double dt = keys[i + 1].time - keys[i].time;
  const float s = float(u), s2 = s * s, s3 = s2 * s;
  return get(keys[i]) * (2 * s3 - 3 * s2 + 1) + tangent(i) * float(dt) * (s3 - 2 * s2 + s) +
         get(keys[i + 1]) * (-2 * s3 + 3 * s2) + tangent(i + 1) * float(dt) * (s3 - s2);
}

}  // namespace

int CameraPath::frame_count(double fps) const {
  return static_cast<int>(std::floor(duration() * fps + 1e-6)) + 1;
}

CameraPath parse_camera_path(const nlohmann::json& json, const std::string& where) {
  JsonObject root(json, where, "");
  const nlohmann::json& keys = root.required_array("keys");
  root.finish();
  if (keys.size() < 2) throw Error(where, "keys: a camera path needs at least two keys");
  if (keys.size() > 100000) throw Error(where, "keys: at most 100000 keys");
  CameraPath path;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const std::string at = "keys[" + std::to_string(i) + "]";
    JsonObject k(keys[i], where, at);
    CameraKey key;
    key.time = k.required_float("time");
    key.eye = required_point(k, "eye");
    key.target = optional_point(k, "target");
    key.up = optional_point(k, "up").value_or(key.up);
    if (k.has("fov")) key.fov_degrees = k.required_float("fov");
    k.finish();
    if (i == 0 && key.time != 0.0) throw Error(where, at + ".time: the first key is at time 0");
    if (i > 0 && !(key.time > path.keys.back().time))
      throw Error(where, at + ".time: times must increase from key to key");
    if (i > 0 && key.target.has_value() != path.keys.front().target.has_value())
      throw Error(where, at + ".target: give a target in every key or in none");
    if (i > 0 && key.fov_degrees.has_value() != path.keys.front().fov_degrees.has_value())
      throw Error(where, at + ".fov: give a field of view in every key or in none");
    if (key.fov_degrees && !(*key.fov_degrees >= 1.0f && *key.fov_degrees <= 170.0f))
      throw Error(where, at + ".fov: must be from 1 to 170 degrees");
    if (glm::length(key.up) == 0.0f) throw Error(where, at + ".up: must not be zero");
    if (key.target && glm::length(*key.target - key.eye) == 0.0f)
      throw Error(where, at + ".eye: the eye is on its target");
    if (key.target && glm::length(glm::cross(*key.target - key.eye, key.up)) <=
                          1e-6f * glm::length(key.up) * glm::length(*key.target - key.eye))
      throw Error(where, at + ".up: lies along the view");
    path.keys.push_back(key);
  }
  return path;
}

CameraPath load_camera_path(const std::string& path) {
  return parse_camera_path(read_json_file(path, "a camera path"), path);
}

CameraParams camera_at(const CameraPath& path, double t, const CameraParams& base) {
  CameraParams out = base;
  const std::vector<CameraKey>& keys = path.keys;
  t = std::clamp(t, 0.0, path.duration());
  std::size_t i = 0;
  while (i + 2 < keys.size() && t >= keys[i + 1].time) ++i;
  const double u = std::clamp((t - keys[i].time) / (keys[i + 1].time - keys[i].time), 0.0, 1.0);
  out.view_dir.reset();
  out.eye = spline<glm::vec3>(keys, i, u, [](const CameraKey& k) { return k.eye; });
  if (keys.front().target)
    out.target = spline<glm::vec3>(keys, i, u, [](const CameraKey& k) { return *k.target; });
  const glm::vec3 up = spline<glm::vec3>(keys, i, u, [](const CameraKey& k) { return glm::normalize(k.up); });
  out.up = glm::length(up) > 1e-6f ? glm::normalize(up) : keys[i].up;
  if (keys.front().fov_degrees)
    out.fov_degrees = std::clamp(spline<float>(keys, i, u, [](const CameraKey& k) { return *k.fov_degrees; }),
                                 1.0f, 170.0f);
  return out;
}

}  // namespace airbrush
