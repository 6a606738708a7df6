// Camera: perspective or orthographic, framed to a mesh's bounding sphere. No OpenGL: the CLI's `lines`, the
// vector exporters and the Python module frame views exactly as the renderer does without it.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "airbrush/core/enum_names.h"
#include "airbrush/lines/view.h"

namespace airbrush {

/// How a view is framed: by the projected bounds of what it shows, or by its bounding sphere (the framing of
/// airbrush before 0.2: a bust or a standing figure then fills a third of a portrait frame).
enum class Framing { fit, sphere };
inline constexpr EnumNames<Framing, 2> kFramingNames{"framing", {"fit", "sphere"}};

struct CameraParams {
  bool orthographic = false;
  float fov_degrees = 30.0f;  ///< perspective: the field of view across the shorter image side
  /// Where the viewer looks (default -z, so the +z side faces the viewer: kDefaultViewDir); not with `eye`.
  std::optional<glm::vec3> view_dir;
  std::optional<glm::vec3> eye;     ///< an explicit eye point, looking at `target`
  std::optional<glm::vec3> target;  ///< default: the centre of the mesh's bounding box
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float margin = 0.15f;  ///< room around what is framed, as a fraction of its size
  Framing framing = Framing::fit;

  /// The direction the camera looks along before any turning: view_dir, or the default.
  glm::vec3 looking() const { return view_dir.value_or(kDefaultViewDir); }
  bool operator==(const CameraParams&) const = default;
  static constexpr glm::vec3 kDefaultViewDir{0.0f, 0.0f, -1.0f};
};

/// A bounding sphere: the centre of the bounding box, and the distance to the farthest vertex.
struct BoundingSphere {
  glm::vec3 center{0.0f};
  float radius = 1.0f;
};

/// The bounding sphere of `positions` as framing uses it (all zero for none).
BoundingSphere bounding_sphere(const std::vector<glm::vec3>& positions);

/// What a view is framed to: a mesh's bounding sphere and its points (the sphere alone where `points` is
/// empty, as for Framing::sphere). The points are borrowed: they must outlive the framing.
struct FrameBounds {
  BoundingSphere sphere;
  std::span<const glm::vec3> points;
};

struct Camera {
  glm::mat4 view{1.0f};        ///< mesh to eye space (right-handed, the viewer looks down -z)
  glm::mat4 projection{1.0f};  ///< eye to clip space
  glm::vec3 eye{0.0f};         ///< perspective eye point in mesh coordinates (ortho: a point far behind)
  glm::vec3 forward{0.0f, 0.0f, -1.0f};  ///< the viewing direction in mesh coordinates
  bool orthographic = false;
  int width = 1, height = 1;
  float near_plane = 0.1f, far_plane = 10.0f;  ///< eye-space distances of the clip planes
  float radius = 1.0f;                         ///< the framed bounding sphere's radius, for tolerances

  /// The view for line extraction, in mesh coordinates.
  View line_view() const { return orthographic ? View::ortho(forward) : View::perspective(eye); }
  /// An eye-space direction in mesh coordinates.
  glm::vec3 eye_to_mesh(const glm::vec3& eye_dir) const;
};

/// Frames `sphere` in a width x height image. Perspective: the camera backs off along the view direction
/// until the sphere grown by the margin fills the field of view across the shorter side (with `eye`, it stays
/// where it is). Orthographic: the sphere grown by the margin exactly spans the shorter side, so a margin of
/// 0 makes the sphere touch it. Throws Error::in_field ("view_dir", "eye") for a zero view direction or an
/// eye at the target.
Camera frame_camera(const CameraParams& params, const BoundingSphere& sphere, int width, int height);

/// Frames `bounds` by params.framing. Framing::fit: the camera looks along the view direction (or from the
/// eye) and the points' projected bounds, grown by the margin, just fit the frame: perspective, the camera
/// backs off until every point lies inside the field of view less the margin; orthographic, the frame spans
/// them. Without a target the view is centred on the projected bounds; with `eye` the eye stays where it is
/// and only the field of view is as asked. With `turntable`, the framing holds for every turn about `up`
/// (the points' bounds as the figure turns: a cylinder about the up axis), so the frames of a turntable
/// share it. Framing::sphere, or no points: frame_camera of the sphere.
Camera frame_camera(const CameraParams& params, const FrameBounds& bounds, int width, int height,
                    bool turntable = false);

}  // namespace airbrush
