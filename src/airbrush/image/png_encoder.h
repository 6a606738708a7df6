// PNG encoding of rendered frames: 8-bit sRGB, RGB or RGBA, each row Up-filtered (the difference from the row
// above), deflated by ZlibRunsEncoder. A frame's background and the still parts of a row are the same as the
// row above, float for float: those pixels are known to filter to zeros without packing them.
#pragma once

#include <string>

#include "airbrush/image/image.h"

namespace airbrush {

/// The bytes of a PNG file of `image` (8-bit sRGB, with an sRGB chunk: pack_srgb8's bytes exactly; RGB where
/// every pixel packs to an alpha of 255, RGBA otherwise), as write_image writes it. Throws Error(where,
/// ...) for an empty image.
std::string encode_png_srgb(const Image& image, const std::string& where);

}  // namespace airbrush
