// Image: a linear-light float RGBA raster, the one image type of the library.
#pragma once

#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "airbrush/core/check.h"

namespace airbrush {

struct Image {
  int width = 0;
  int height = 0;
  /// width*height pixels, row-major, top row first; linear RGB, straight (not premultiplied) alpha.
  std::vector<glm::vec4> pixels;

  Image() = default;
  Image(int w, int h, glm::vec4 fill = glm::vec4(0.0f))
      : width(w), height(h), pixels(std::size_t(w) * h, fill) {}

  bool empty() const { return pixels.empty(); }
  glm::vec4& at(int x, int y) {
    AIRBRUSH_DCHECK(x >= 0 && y >= 0 && x < width && y < height);
    return pixels[std::size_t(y) * width + x];
  }
  const glm::vec4& at(int x, int y) const {
    AIRBRUSH_DCHECK(x >= 0 && y >= 0 && x < width && y < height);
    return pixels[std::size_t(y) * width + x];
  }
  /// Bilinear sample at pixel coordinates (pixel centres at +0.5), clamped to the edge.
  glm::vec4 sample(glm::vec2 xy) const;
  /// Bilinear sample at normalised coordinates: (0,0) the top-left corner, (1,1) the bottom-right one.
  glm::vec4 sample_uv(glm::vec2 uv) const { return sample({uv.x * width, uv.y * height}); }
};

}  // namespace airbrush
