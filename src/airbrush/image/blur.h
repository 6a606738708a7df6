// gaussian_blur: separable image-space Gaussian blur, alpha-aware.
#pragma once

#include <functional>
#include <vector>

#include <glm/vec4.hpp>

#include "airbrush/image/image.h"

namespace airbrush {

/// Normalised weights of a sampled Gaussian of standard deviation `sigma` (in samples), 2r+1 of them with
/// r = ceil(3 sigma) (at least 1); the centre is at index r.
std::vector<float> gaussian_kernel(float sigma);

/// Blurs `image` in place with a Gaussian of standard deviation `sigma` pixels (no-op for sigma <= 0).
/// Colors are weighted by alpha (premultiplied while blurring), so transparent pixels never bleed their
/// color in; edges are clamped. Parallel over rows and columns.
void gaussian_blur(Image& image, float sigma);
/// The same for an image whose color is already premultiplied by alpha (as a framebuffer's is): no
/// conversion before or after.
void gaussian_blur_premultiplied(Image& image, float sigma);
/// The same within `rectangle` alone (x0, y0, x1, y1 in pixels, clamped to the image), its edges clamped:
/// where the image is one color outside the rectangle shrunk by gaussian_radius(sigma), as a frame is
/// outside what was drawn on it, that is the whole image's blur at a fraction of the cost.
void gaussian_blur_premultiplied(Image& image, float sigma, const glm::ivec4& rectangle);
/// Receives blurred row `y` (an image row) of a rectangle: its pixels from the rectangle's left edge, valid
/// for the call alone.
using BlurredRowFn = std::function<void(int y, const glm::vec4* pixels)>;
/// The blur of gaussian_blur_premultiplied(image, sigma, rectangle), the same to the bit, without
/// changing `image`: each of the rectangle's rows (clamped to the image) handed to `row_out` once as it
/// is done, in parallel and in no order, so that the caller writes it wherever it goes (its final form,
/// in one pass over memory rather than three). sigma <= 0 hands the rows over unblurred.
void gaussian_blur_premultiplied_rows(const Image& image, float sigma, const glm::ivec4& rectangle,
                                      const BlurredRowFn& row_out);
/// How far the blur of `sigma` reaches, in pixels (its kernel's half width; 0 for sigma <= 0).
int gaussian_radius(float sigma);

}  // namespace airbrush
