#include "airbrush/image/blur.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace airbrush {

std::vector<float> gaussian_kernel(float sigma) {
  const int radius = std::max(1, static_cast<int>(std::ceil(3.0f * sigma)));
  std::vector<float> kernel(2 * radius + 1);
  float sum = 0.0f;
  for (int i = -radius; i <= radius; ++i)
    sum += kernel[i + radius] = std::exp(-0.5f * i * i / (sigma * sigma));
  for (float& k : kernel) k /= sum;
  return kernel;
}

void gaussian_blur(Image& image, float sigma) {
  if (sigma <= 0.0f || image.empty()) return;
  const std::vector<float> kernel = gaussian_kernel(sigma);
  const int radius = static_cast<int>(kernel.size() / 2);

  const int w = image.width, h = image.height;
  for (auto& p : image.pixels) p = glm::vec4(glm::vec3(p) * p.w, p.w);
  std::vector<glm::vec4> tmp(image.pixels.size());
  // Horizontal, then vertical; the vertical pass adds whole rows, so it walks memory in order.
  tbb::parallel_for(0, h, [&](int y) {
    const glm::vec4* row = &image.pixels[std::size_t(y) * w];
    glm::vec4* out = &tmp[std::size_t(y) * w];
    for (int x = 0; x < w; ++x) {
      glm::vec4 acc(0.0f);
      if (x >= radius && x + radius < w) {
        for (int i = -radius; i <= radius; ++i) acc += kernel[i + radius] * row[x + i];
      } else {
        for (int i = -radius; i <= radius; ++i) acc += kernel[i + radius] * row[std::clamp(x + i, 0, w - 1)];
      }
      out[x] = acc;
    }
  });
  tbb::parallel_for(0, h, [&](int y) {
    glm::vec4* out = &image.pixels[std::size_t(y) * w];
    std::fill(out, out + w, glm::vec4(0.0f));
    for (int i = -radius; i <= radius; ++i) {
      const glm::vec4* src = &tmp[std::size_t(std::clamp(y + i, 0, h - 1)) * w];
      const float k = kernel[i + radius];
      for (int x = 0; x < w; ++x) out[x] += k * src[x];
    }
  });
  for (auto& p : image.pixels) p = p.w > 0.0f ? glm::vec4(glm::vec3(p) / p.w, p.w) : glm::vec4(0.0f);
}

}  // namespace airbrush
