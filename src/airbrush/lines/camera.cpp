#include "airbrush/lines/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "airbrush/core/error.h"
#include "airbrush/geometry/mesh.h"

namespace airbrush {

BoundingSphere bounding_sphere(const std::vector<glm::vec3>& positions) {
  BoundingSphere s;
  s.center = compute_bounds(positions).center();
  s.radius = 0.0f;
  for (const glm::vec3& p : positions) s.radius = std::max(s.radius, glm::length(p - s.center));
  return s;
}

glm::vec3 Camera::eye_to_mesh(const glm::vec3& eye_dir) const {
  return glm::normalize(glm::transpose(glm::mat3(view)) * eye_dir);
}

namespace {

// An orthographic camera looking along `forward` at `target` (from params.eye where given, else backed off
// by 3r), its frame half_w x half_h, its clip planes 2r either side of the target (r: the framed radius).
void place_orthographic(Camera& cam, const CameraParams& params, const glm::vec3& target,
                        const glm::vec3& forward, const glm::vec3& up, float r, float half_w, float half_h) {
  const float back = params.eye ? glm::length(target - *params.eye) : 3.0f * r;
  cam.eye = params.eye ? *params.eye : target - forward * back;
  cam.view = glm::lookAt(cam.eye, target, up);
  const float depth = glm::length(target - cam.eye);
  cam.near_plane = std::max(depth - 2.0f * r, -4.0f * r);
  cam.far_plane = depth + 2.0f * r;
  cam.projection = glm::ortho(-half_w, half_w, -half_h, half_h, cam.near_plane, cam.far_plane);
}

}  // namespace

Camera frame_camera(const CameraParams& p, const BoundingSphere& sphere, int width, int height) {
  Camera cam;
  cam.width = width;
  cam.height = height;
  cam.orthographic = p.orthographic;
  const glm::vec3 target = p.target.value_or(sphere.center);
  glm::vec3 forward = p.eye ? target - *p.eye : p.looking();
  if (!(glm::length(forward) >= 1e-12f))
    throw Error::in_field(p.eye ? "eye" : "view_dir",
                          p.eye ? "the eye is at the target" : "the view direction is zero");
  forward = glm::normalize(forward);
  glm::vec3 up = p.up;
  if (glm::length(glm::cross(forward, up)) < 1e-4f)
    up = std::abs(forward.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  cam.forward = forward;

  const float r = std::max(sphere.radius, 1e-6f) * (1.0f + std::max(p.margin, 0.0f));
  cam.radius = std::max(sphere.radius, 1e-6f);
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  if (p.orthographic) {
    place_orthographic(cam, p, target, forward, up, r, aspect >= 1 ? r * aspect : r,
                       aspect >= 1 ? r : r / aspect);
    return cam;
  }
  const float half_fov = 0.5f * std::clamp(p.fov_degrees, 1.0f, 170.0f) * 3.14159265f / 180.0f;
  const float distance = p.eye ? glm::length(target - *p.eye) : r / std::sin(half_fov);
  cam.eye = p.eye ? *p.eye : target - forward * distance;
  cam.view = glm::lookAt(cam.eye, target, up);
  // The field of view is across the shorter side.
  const float fovy = aspect >= 1 ? 2.0f * half_fov : 2.0f * std::atan(std::tan(half_fov) / aspect);
  const float near_plane = std::max(distance - 1.5f * r, distance * 1e-3f);
  cam.near_plane = near_plane;
  cam.far_plane = distance + 1.5f * r;
  cam.projection = glm::perspective(fovy, aspect, near_plane, cam.far_plane);
  return cam;
}

namespace {

// The camera's axes for a view looking along `forward` with `up` (up made perpendicular to it).
struct Axes {
  glm::vec3 right, up, forward;
};
Axes axes_of(const glm::vec3& forward, glm::vec3 up) {
  if (glm::length(glm::cross(forward, up)) < 1e-4f)
    up = std::abs(forward.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  const glm::vec3 right = glm::normalize(glm::cross(forward, up));
  return {right, glm::cross(right, forward), forward};
}

// The points in the camera's frame about `origin`: (x right, y up, z along the view). For a turntable, each
// point as the worst it gets over a whole turn about the up axis through the origin: at its distance from
// the axis both across and towards the camera.
struct Extent {
  float x_lo = 1e30f, x_hi = -1e30f, y_lo = 1e30f, y_hi = -1e30f;
};
Extent extent_of(std::span<const glm::vec3> points, const glm::vec3& origin, const Axes& a, bool turntable) {
  Extent e;
  for (const glm::vec3& p : points) {
    const glm::vec3 q = p - origin;
    const float y = glm::dot(q, a.up);
    const float x = turntable ? glm::length(q - y * a.up) : glm::dot(q, a.right);
    e.x_lo = std::min(e.x_lo, turntable ? -x : x), e.x_hi = std::max(e.x_hi, x);
    e.y_lo = std::min(e.y_lo, y), e.y_hi = std::max(e.y_hi, y);
  }
  return e;
}

}  // namespace

Camera frame_camera(const CameraParams& p, const FrameBounds& bounds, int width, int height, bool turntable) {
  if (p.framing == Framing::sphere || bounds.points.empty())
    return frame_camera(p, bounds.sphere, width, height);
  const BoundingSphere& sphere = bounds.sphere;
  glm::vec3 target = p.target.value_or(sphere.center);
  glm::vec3 forward = p.eye ? target - *p.eye : p.looking();
  if (!(glm::length(forward) >= 1e-12f))
    throw Error::in_field(p.eye ? "eye" : "view_dir",
                          p.eye ? "the eye is at the target" : "the view direction is zero");
  forward = glm::normalize(forward);
  const Axes axes = axes_of(forward, p.up);
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const float grow = 1.0f + std::max(p.margin, 0.0f);
  // Centred on the projected bounds unless a target or an eye is given (a turntable centres only in height:
  // its axis stays where it is).
  Extent e = extent_of(bounds.points, target, axes, turntable);
  if (!p.target && !p.eye) {
    const glm::vec3 shift =
        (turntable ? 0.0f : 0.5f * (e.x_lo + e.x_hi)) * axes.right + 0.5f * (e.y_lo + e.y_hi) * axes.up;
    target += shift;
    e = extent_of(bounds.points, target, axes, turntable);
  }
  const float half_x = std::max(std::abs(e.x_lo), std::abs(e.x_hi)) * grow,
              half_y = std::max(std::abs(e.y_lo), std::abs(e.y_hi)) * grow;
  if (!(half_x > 0.0f || half_y > 0.0f)) return frame_camera(p, sphere, width, height);
  Camera cam;
  cam.width = width, cam.height = height;
  cam.orthographic = p.orthographic;
  cam.forward = forward;
  cam.radius = std::max(sphere.radius, 1e-6f);
  const float r = cam.radius * grow;
  if (p.orthographic) {
    const float half_h = std::max(half_y, half_x / aspect);
    place_orthographic(cam, p, target, forward, axes.up, r, half_h * aspect, half_h);
    return cam;
  }
  // The field of view is across the shorter side; each point must lie inside it, less the margin.
  const float half_fov = 0.5f * std::clamp(p.fov_degrees, 1.0f, 170.0f) * 3.14159265f / 180.0f;
  const float fovy = aspect >= 1 ? 2.0f * half_fov : 2.0f * std::atan(std::tan(half_fov) / aspect);
  const float tan_y = std::tan(0.5f * fovy) / grow, tan_x = std::tan(0.5f * fovy) * aspect / grow;
  float distance = 0.0f;
  if (p.eye) {
    distance = glm::length(target - *p.eye);
  } else {
    for (const glm::vec3& point : bounds.points) {
      const glm::vec3 q = point - target;
      const float y = glm::dot(q, axes.up);
      const float across = turntable ? glm::length(q - y * axes.up) : std::abs(glm::dot(q, axes.right));
      const float z = turntable ? -across : glm::dot(q, forward);  // its nearest over a turn
      distance = std::max(distance, std::max(across / tan_x, std::abs(y) / tan_y) - z);
    }
    distance = std::max(distance, 1e-3f * r);
  }
  cam.eye = target - forward * distance;
  cam.view = glm::lookAt(cam.eye, target, axes.up);
  const glm::vec3 to_centre = sphere.center - cam.eye;
  const float centre_depth = glm::dot(to_centre, forward);
  cam.near_plane = std::max(centre_depth - 1.5f * r, std::max(distance, centre_depth) * 1e-3f);
  cam.far_plane = centre_depth + 1.5f * r;
  cam.projection = glm::perspective(fovy, aspect, cam.near_plane, cam.far_plane);
  return cam;
}

}  // namespace airbrush
