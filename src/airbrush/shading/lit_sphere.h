// Lit-sphere painting source: a scanned or painted sphere, found in its image and resampled into a map.
#pragma once

#include <optional>
#include <string>

#include "airbrush/image/image.h"
#include "airbrush/shading/sphere_map.h"

namespace airbrush {

/// A circle in pixel coordinates of an image (origin top-left, x right, y down; pixel centres at +0.5).
struct Circle {
  float cx = 0, cy = 0, r = 0;

  bool operator==(const Circle&) const = default;
};

/// Finds the painted sphere: the background is the median color of the image border, flooded in from the
/// border; the largest remaining connected blob (labels and marks elsewhere are ignored) is the sphere, and a
/// least-squares circle through its outline gives the disk. A square image with no such blob, or whose blob's
/// circle reaches outside it, is taken as a full-frame matcap: its inscribed circle. Throws Error naming
/// `where` when nothing plausible is found.
Circle find_disk(const Image& image, const std::string& where);

/// Resamples the sphere inside `circle` (found by find_disk when absent) into a map. The painting is taken
/// as an orthographic view of the sphere. Throws Error for a circle outside the image or of radius < 4.
SphereMap from_lit_sphere(const Image& painting, std::optional<Circle> circle, int size, Parameterization p,
                          const std::string& where);

}  // namespace airbrush
