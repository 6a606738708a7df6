// Reading and writing images: PNG (8/16-bit, gray, palette, RGBA), JPEG and EXR in; PNG and EXR out.
#pragma once

#include <string>
#include <string_view>

#include "airbrush/image/image.h"
#include "airbrush/image/png_encoder.h"  // encode_png_srgb, the bytes write_image writes to a .png

namespace airbrush {

/// The largest image read_image accepts, checked from the header before any pixel memory is allocated.
inline constexpr int kMaxImageSide = 16384;
inline constexpr long long kMaxImagePixels = 64LL << 20;

/// Reads PNG, JPEG (and the other formats stb_image knows) or OpenEXR into linear RGBA. 8- and 16-bit files
/// are taken as sRGB; EXR as linear. Gray is spread to RGB and a missing alpha is 1.
/// Throws Error(path, reason) for a missing, empty, truncated or garbage file, or one over the size limits
/// (`max_pixels`, at most kMaxImagePixels: a caller may read only smaller images, as the fuzz target does).
Image read_image(const std::string& path, long long max_pixels = kMaxImagePixels);

/// Decodes a PNG or JPEG (anything stb_image reads) held in memory, as read_image reads a file; errors name
/// `where`.
Image decode_image(std::string_view bytes, const std::string& where, long long max_pixels = kMaxImagePixels);

/// Writes `image` by the extension of `path`: .png (sRGB, 8-bit: RGB where every pixel is opaque, else RGBA;
/// encode_png_srgb) or .exr (linear, half RGBA).
/// The file is replaced atomically.
void write_image(const Image& image, const std::string& path);

}  // namespace airbrush
