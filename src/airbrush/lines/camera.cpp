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
    const float half_w = aspect >= 1 ? r * aspect : r, half_h = aspect >= 1 ? r : r / aspect;
    const float back = p.eye ? glm::length(target - *p.eye) : 3.0f * r;
    cam.eye = p.eye ? *p.eye : target - forward * back;
    cam.view = glm::lookAt(cam.eye, target, up);
    const float depth = glm::length(target - cam.eye);
    cam.near_plane = std::max(depth - 2.0f * r, -4.0f * r);
    cam.far_plane = depth + 2.0f * r;
    cam.projection = glm::ortho(-half_w, half_w, -half_h, half_h, cam.near_plane, cam.far_plane);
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

}  // namespace airbrush
