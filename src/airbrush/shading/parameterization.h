// Parameterization: how a lit-sphere map's square image covers the visible hemisphere of normals.
//
// Every parameterization maps the hemisphere z >= 0 (z towards the viewer) onto the unit disk inscribed in
// the image, with the view axis at the centre and the silhouette on the rim. Pixel (u, v) in [0,1]^2, v
// running down the rows, is the disk point d = (2u - 1, 1 - 2v), r = |d|:
//   orthographic  r = sin(theta)                the standard matcap (Blender, ZBrush, three.js)
//   equal-angle   r = theta / 90 degrees        uniform in angle: more texels near the silhouette
//   equal-area    r = sqrt(2) sin(theta / 2)    Lambert azimuthal: every texel covers the same solid angle
// where theta is the angle between the normal and the view axis.
#pragma once

#include <optional>
#include <string>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "airbrush/core/enum_names.h"

namespace airbrush {

enum class Parameterization { orthographic, equal_angle, equal_area };

inline constexpr EnumNames<Parameterization, 3> kParameterizationNames{
    "parameterization", {"orthographic", "equal-angle", "equal-area"}};
/// "orthographic", "equal-angle", "equal-area".
inline std::string parameterization_name(Parameterization p) {
  return std::string(kParameterizationNames.name(p));
}
/// Parses a name as above; throws Error naming `where` for anything else.
inline Parameterization parse_parameterization(const std::string& name, const std::string& where) {
  return kParameterizationNames.parse(name, where);
}

/// The map coordinates of a unit normal with n.z >= 0 (normals below the horizon go to the rim).
glm::vec2 to_uv(Parameterization p, const glm::vec3& normal);
/// The unit normal at map coordinates `uv`, or nullopt outside the disk.
std::optional<glm::vec3> to_normal(Parameterization p, const glm::vec2& uv);
/// The normal at disk point d (|d| <= 1 assumed; clamped to the rim beyond).
glm::vec3 disk_to_normal(Parameterization p, glm::vec2 d);
/// The disk point of a normal.
glm::vec2 normal_to_disk(Parameterization p, const glm::vec3& normal);

/// Solid angle per unit disk area at radius r (the Jacobian), for weighting texels by the area they cover.
float solid_angle_density(Parameterization p, float r);

}  // namespace airbrush
