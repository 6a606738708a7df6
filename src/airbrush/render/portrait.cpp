#include "airbrush/render/portrait.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace airbrush {

Look requested_look(Look look, const PortraitRequest& request) {
  if (!request.matcap.empty()) {
    look.source = ShadingSource::image;
    look.image_path = request.matcap;
    look.image_circle.reset();
  }
  if (request.background) look.background = *request.background;
  return look;
}

FrameSettings portrait_frame(const PortraitRequest& request, const BoundingSphere& sphere, const Look& look) {
  FrameSettings frame;
  frame.light_eye = request.light.value_or(glm::normalize(look.light));
  frame.lines = request.lines;
  frame.blur = request.blur;
  frame.bare = request.bare;
  frame.method = request.method;
  CameraParams cp = request.camera;
  if (request.turntable_degrees != 0.0f) {
    const glm::mat4 rot =
        glm::rotate(glm::mat4(1.0f), glm::radians(request.turntable_degrees), glm::normalize(cp.up));
    cp.view_dir = glm::vec3(rot * glm::vec4(request.camera.view_dir, 0.0f));
    if (cp.eye)
      cp.eye = sphere.center + glm::vec3(rot * glm::vec4(*request.camera.eye - sphere.center, 0.0f));
  }
  frame.camera = frame_camera(cp, sphere, request.width, request.height);
  return frame;
}

}  // namespace airbrush
