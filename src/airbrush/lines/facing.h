// The per-view predicates every line search shares, written once so that brute force and the hierarchy
// decide each face and vertex with the very same float operations.
#pragma once

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "airbrush/lines/view.h"

namespace airbrush {

/// What the facing tests compare against: the eye point (perspective) or the direction towards the viewer
/// (orthographic, -view_dir).
inline glm::vec3 view_point(const View& view) {
  return view.orthographic ? -view.view_dir : view.eye;
}

/// A face is front-facing when dot(n, eye) > offset (perspective; offset = dot(n, any point of the face)),
/// or dot(n, -view_dir) > 0 (orthographic). `w` is view_point(view).
inline bool face_is_front(const glm::vec3& n, float offset, const glm::vec3& w, bool ortho) {
  const float s = n.x * w.x + n.y * w.y + n.z * w.z;
  return ortho ? s > 0.0f : s > offset;
}

/// A silhouette edge between faces of normals n1 and n2 is warm when dot(n1 + n2, light) > 0.
inline bool silhouette_is_warm(const glm::vec3& n1, const glm::vec3& n2, const glm::vec3& light) {
  return glm::dot(n1 + n2, light) > 0.0f;
}

/// The smooth contour's function at a vertex: g = dot(n_v, eye - p_v) (perspective) or dot(n_v, -view_dir)
/// (orthographic). The smooth contour is its zero set, linear inside each face.
inline float contour_value(const glm::vec3& n, const glm::vec3& p, const glm::vec3& w, bool ortho) {
  const glm::vec3 d = ortho ? w : w - p;
  return n.x * d.x + n.y * d.y + n.z * d.z;
}

}  // namespace airbrush
