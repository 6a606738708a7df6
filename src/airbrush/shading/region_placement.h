// Where a newly captured triangle goes on the hemisphere: where its brightness belongs under the key light,
// so that a first capture already reads as lit and the user refines it rather than starting from a blank
// guess. The paper leaves the placement to the user; this is the starting point.
#pragma once

#include <array>
#include <cstddef>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "airbrush/image/image.h"

namespace airbrush {

/// The painting's range of lightness (OKLab L): its 2nd and 98th percentiles over a sample of its pixels
/// (so a few specks do not set it). Opaque pixels only; {0, 1} for an image with none.
struct LightnessRange {
  float dark = 0.0f, light = 1.0f;
};
LightnessRange lightness_range(const Image& art);

/// The mean OKLab lightness of `art` inside the triangle `source` (pixel coordinates), sampled on a grid of
/// barycentric points; clamped to the image. For a degenerate triangle, the lightness at its first corner.
float triangle_lightness(const Image& art, const std::array<glm::vec2, 3>& source);

/// The target of a new triangle whose lightness, relative to the painting's range, is `relative` (0: the
/// darkest, 1: the lightest): a small spherical triangle whose centre lies on the visible hemisphere at
/// the angle from `light` (eye space, towards the light) that a diffuse sphere gives that brightness, so
/// the lightest sits on the light's point and the darkest at the rim away from it. `index` (the triangle's
/// number) turns triangles of about the same lightness to different sides of the light, at the same angle
/// from it, so they do not cover one another. Every corner has z > 0.
std::array<glm::vec3, 3> place_by_lightness(float relative, const glm::vec3& light, std::size_t index);

}  // namespace airbrush
