// portrait: what a picture is asked for with, as `airbrush render` (and the Python module) take it, turned
// into what the renderer draws: the look with a matcap or background swapped in, and the frame settings.
// One rule, so that the CLI, batch jobs and scripts give the same picture for the same request.
#pragma once

#include <optional>
#include <string>

#include <glm/vec3.hpp>

#include "airbrush/look/look.h"
#include "airbrush/render/camera.h"
#include "airbrush/render/renderer.h"

namespace airbrush {

struct PortraitRequest {
  int width = 1024, height = 1280;
  CameraParams camera;
  std::optional<glm::vec3> light;  ///< towards the key light, eye space, unit; default: the look's
  std::string matcap;  ///< an orthographic matcap image to shade with instead of the look's source
  /// A background color, or nullopt inside for transparent; default: the look's.
  std::optional<std::optional<glm::vec3>> background;
  bool lines = true, blur = true, bare = false;
  LineMethod method = LineMethod::strokes;
  float turntable_degrees = 0.0f;  ///< the view turned about camera.up around the mesh's centre
};

/// `look` as `request` draws it: with request.matcap, that image (orthographic, its disk found) as the
/// shading source; with request.background, that background.
Look requested_look(Look look, const PortraitRequest& request);

/// The frame settings of `request` for a mesh whose bounding sphere is `sphere`: the camera framed to it
/// (turned by turntable_degrees), the request's light or else `look`'s key light, lines, blur and method.
FrameSettings portrait_frame(const PortraitRequest& request, const BoundingSphere& sphere, const Look& look);

}  // namespace airbrush
