// blur_on_sphere: a Gaussian blur of a map in angle on the sphere.
#pragma once

#include "airbrush/shading/sphere_map.h"

namespace airbrush {

/// Blurs the map with a Gaussian of standard deviation `sigma_degrees` in angle on the sphere (no-op for
/// sigma <= 0). Only the visible hemisphere contributes, and every result is normalised by the weight it
/// gathered, so the outside of the disk never bleeds into the rim and a constant map stays exactly constant.
/// Texels are weighted by the solid angle they cover, so every parameterization gives the same result.
///
/// How: texels are splatted (color times solid angle, and the weight) into a 3-D grid around the unit
/// sphere, the grid is blurred separably along x, y and z, and each texel reads its value back at its normal.
/// For angles of up to a few tens of degrees a Gaussian in chord distance is a Gaussian in angle. The grid
/// spacing is half the sigma plus 0.01 (in units of the sphere's radius), and at least 0.02; the kernel is
/// narrowed to make up for the two trilinear steps, which on their own blur by 0.66 degrees: smaller sigmas
/// blur as much as that. Only the voxels near the sphere are cleared, blurred and read. Deterministic: the
/// same on any number of threads. Each thread keeps its grid, and the splat's plan for the last size,
/// parameterization and sigma, for the next blur.
void blur_on_sphere(SphereMap& map, float sigma_degrees);

/// The smallest blur blur_on_sphere gives, in degrees: a smaller sigma blurs as much as this.
inline constexpr float kMinimumSphereBlurDegrees = 0.66f;

}  // namespace airbrush
