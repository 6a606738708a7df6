#include "airbrush/lines/view_request.h"

#include <cmath>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "airbrush/core/error.h"
#include "airbrush/core/limits.h"

namespace airbrush {
namespace {

void check_finite(const glm::vec3& v, const char* key) {
  for (int k = 0; k < 3; ++k)
    if (!fits_float(v[k])) throw Error::in_field(key, "expected three finite numbers X, Y, Z");
}

void check_direction(const glm::vec3& v, const char* key) {
  check_finite(v, key);
  if (!(glm::length(v) > 0.0f)) throw Error::in_field(key, "must not be zero");
}

}  // namespace

ViewRequest checked(ViewRequest r) {
  const long long pixels = static_cast<long long>(r.width) * r.height;
  if (r.width < 1 || r.height < 1 || r.width > kMaxRenderSide || r.height > kMaxRenderSide)
    throw Error::in_field("size", "expected 1x1 to " + std::to_string(kMaxRenderSide) + "x" +
                                      std::to_string(kMaxRenderSide) + " pixels, got " +
                                      std::to_string(r.width) + "x" + std::to_string(r.height));
  if (pixels > kMaxRenderPixels)
    throw Error::in_field("size", std::to_string(r.width) + "x" + std::to_string(r.height) + " is " +
                                      std::to_string(pixels / 1000000) + " megapixels, over the limit of " +
                                      std::to_string(kMaxRenderPixels / 1000000) + " (7680x4320 fits)");
  CameraParams& c = r.camera;
  if (!(c.fov_degrees >= 1.0f && c.fov_degrees <= 170.0f))
    throw Error::in_field("fov", "must be from 1 to 170 degrees");
  if (!(c.margin >= 0.0f && c.margin <= 10.0f)) throw Error::in_field("margin", "must be from 0 to 10");
  if (c.view_dir && c.eye) throw Error::in_field("eye", "give an eye or a view direction, not both");
  if (c.view_dir) check_direction(*c.view_dir, "view_dir");
  if (c.eye) check_finite(*c.eye, "eye");
  if (c.target) check_finite(*c.target, "target");
  check_direction(c.up, "up");
  if (r.light) {
    check_direction(*r.light, "light");
    r.light = glm::normalize(*r.light);
  }
  return r;
}

Camera frame_view(const ViewRequest& request, const FrameBounds& bounds, float turn_degrees, bool turntable) {
  const BoundingSphere& sphere = bounds.sphere;
  CameraParams cp = request.camera;
  if (turn_degrees != 0.0f) {
    const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), glm::radians(turn_degrees), glm::normalize(cp.up));
    cp.view_dir = glm::vec3(turn * glm::vec4(cp.looking(), 0.0f));
    if (cp.eye) cp.eye = sphere.center + glm::vec3(turn * glm::vec4(*cp.eye - sphere.center, 0.0f));
  }
  return frame_camera(cp, bounds, request.width, request.height, turntable);
}

Camera sequence_view(const ViewRequest& request, const FrameBounds& bounds, int index, int turntable,
                     const CameraPath* path, int fps) {
  ViewRequest r = request;
  if (path) r.camera = camera_at(*path, static_cast<double>(index) / fps, request.camera);
  const float turn =
      turntable > 0 ? 360.0f * static_cast<float>(index) / static_cast<float>(turntable) : 0.0f;
  return frame_view(r, bounds, turn, turntable > 0);
}

}  // namespace airbrush
