// srgb8: an image's pixels as 8-bit sRGB RGBA, the one packing of linear float pixels into bytes: the PNG
// writer, the studio's previews and Python's uint8 renders all encode through it, so they agree byte for
// byte.
#pragma once

#include <cstdint>

#include "airbrush/image/color.h"
#include "airbrush/image/image.h"

namespace airbrush {

/// Writes image.pixels.size() * 4 bytes to `out`: each pixel's linear RGB as 8-bit sRGB (linear_to_srgb8)
/// and its straight alpha scaled to 0..255 and rounded. In parallel for large images.
void pack_srgb8(const Image& image, std::uint8_t* out);

/// One pixel of pack_srgb8: its four bytes to out[0..3], by linear_to_srgb8_table() (`table`).
inline void pack_srgb8_pixel(const glm::vec4& c, const std::uint8_t* table, std::uint8_t* out) {
  for (int k = 0; k < 3; ++k) out[k] = linear_to_srgb8(c[k], table);
  // Rounded half up, as lround rounds these non-negative values (NaN: 0), without its call per pixel.
  const float a = c.w > 0.0f ? (c.w < 1.0f ? c.w : 1.0f) : 0.0f;
  out[3] = static_cast<std::uint8_t>(a * 255.0f + 0.5f);
}

}  // namespace airbrush
