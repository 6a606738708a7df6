#include "airbrush/image/srgb8.h"

#include <algorithm>
#include <cmath>

#include "airbrush/core/parallel.h"
#include "airbrush/image/color.h"

namespace airbrush {

void pack_srgb8(const Image& image, std::uint8_t* out) {
  const std::uint8_t* table = linear_to_srgb8_table();
  parallel_for_ranges(std::size_t(0), image.pixels.size(), 1 << 16, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) {
      const glm::vec4& c = image.pixels[i];
      for (int k = 0; k < 3; ++k) out[4 * i + k] = linear_to_srgb8(c[k], table);
      // Rounded half up, as lround rounds these non-negative values (NaN: 0), without its call per pixel.
      const float a = c.w > 0.0f ? std::min(c.w, 1.0f) : 0.0f;
      out[4 * i + 3] = static_cast<std::uint8_t>(a * 255.0f + 0.5f);
    }
  });
}

}  // namespace airbrush
