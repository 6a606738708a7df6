// gaussian_blur: separable image-space Gaussian blur, alpha-aware.
#pragma once

#include "airbrush/image/image.h"

namespace airbrush {

/// Blurs `image` in place with a Gaussian of standard deviation `sigma` pixels (no-op for sigma <= 0).
/// Colors are weighted by alpha (premultiplied while blurring), so transparent pixels never bleed their
/// color in; edges are clamped. Parallel over rows and columns.
void gaussian_blur(Image& image, float sigma);

}  // namespace airbrush
