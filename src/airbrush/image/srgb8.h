// srgb8: an image's pixels as 8-bit sRGB RGBA, the one packing of linear float pixels into bytes: the PNG
// writer, the studio's previews and Python's uint8 renders all encode through it, so they agree byte for
// byte.
#pragma once

#include <cstdint>

#include "airbrush/image/image.h"

namespace airbrush {

/// Writes image.pixels.size() * 4 bytes to `out`: each pixel's linear RGB as 8-bit sRGB (linear_to_srgb8)
/// and its straight alpha scaled to 0..255 and rounded. In parallel for large images.
void pack_srgb8(const Image& image, std::uint8_t* out);

}  // namespace airbrush
