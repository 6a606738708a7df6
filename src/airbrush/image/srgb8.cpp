#include "airbrush/image/srgb8.h"

#include "airbrush/core/parallel.h"

namespace airbrush {

void pack_srgb8(const Image& image, std::uint8_t* out) {
  const std::uint8_t* table = linear_to_srgb8_table();
  parallel_for_ranges(std::size_t(0), image.pixels.size(), 1 << 16, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) pack_srgb8_pixel(image.pixels[i], table, out + 4 * i);
  });
}

}  // namespace airbrush
