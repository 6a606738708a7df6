// ViewRequest: everything that frames a picture (its size, the camera and the key light), with one set of
// defaults and one checker, whichever door it comes in by. The CLI's options (`render`, `lines`), a jobs
// file's keys, Python's keywords and the studio's view each become one, so the same request frames the same
// view everywhere. Errors name the field by its key, as Python and jobs files spell it ("view_dir",
// Error::in_field); the CLI spells it as its option ("--view-dir").
#pragma once

#include <optional>

#include <glm/vec3.hpp>

#include "airbrush/lines/camera.h"
#include "airbrush/lines/camera_path.h"

namespace airbrush {

struct ViewRequest {
  int width = 1024, height = 1280;  ///< pixels ("size")
  /// The camera: perspective (fov 30 degrees) looking down -z at the mesh's centre, framed with a margin of
  /// 0.15, unless asked otherwise ("ortho", "fov", "view_dir", "eye", "target", "up", "margin").
  CameraParams camera;
  /// Towards the key light, in eye space ("light"); nullopt: the look's.
  std::optional<glm::vec3> light;

  bool operator==(const ViewRequest&) const = default;
};

/// `request` checked against the rules every door shares, with its light made unit:
///  - size: 1..kMaxRenderSide pixels a side and at most kMaxRenderPixels in all;
///  - fov: 1..170 degrees; margin: 0..10 (fractions of the framed radius);
///  - view_dir, eye, target, up, light: finite numbers that fit a float; view_dir, up and light not zero;
///  - eye and view_dir not both (an eye looks at the target).
/// Throws Error::in_field naming the field's key.
ViewRequest checked(ViewRequest request);

/// The camera of `request` framed to `bounds` (frame_camera), its view turned by `turn_degrees` about its up
/// direction around the bounds' centre (a turntable's frame; with `turntable` every turn frames alike).
/// Throws Error::in_field for an eye at the target.
Camera frame_view(const ViewRequest& request, const FrameBounds& bounds, float turn_degrees = 0.0f,
                  bool turntable = false);

/// Frame `index` of a sequence's view of `bounds`: with `turntable` N > 0, `request` turned by 360 index / N
/// degrees (every turn framed alike); with a camera `path`, its camera at index / fps seconds; else
/// `request` as it is (a mesh sequence's frames, framed as its first).
Camera sequence_view(const ViewRequest& request, const FrameBounds& bounds, int index, int turntable,
                     const CameraPath* path, int fps);

}  // namespace airbrush
