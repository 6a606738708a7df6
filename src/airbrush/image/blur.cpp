#include "airbrush/image/blur.h"
#include "airbrush/core/parallel.h"

#include <algorithm>
#include <cmath>

#include "airbrush/core/float4.h"
#include "airbrush/core/thread_scratch.h"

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

void gaussian_blur_premultiplied(Image& image, float sigma) {
  gaussian_blur_premultiplied(image, sigma, {0, 0, image.width, image.height});
}

void gaussian_blur_premultiplied(Image& image, float sigma, const glm::ivec4& rectangle) {
  const int x0 = std::max(rectangle.x, 0), y0 = std::max(rectangle.y, 0);
  const int x1 = std::min(rectangle.z, image.width), y1 = std::min(rectangle.w, image.height);
  if (sigma <= 0.0f || image.empty() || x1 <= x0 || y1 <= y0) return;
  const std::vector<float> kernel = gaussian_kernel(sigma);
  const int radius = static_cast<int>(kernel.size() / 2), taps = 2 * radius + 1;
  const int stride = image.width, w = x1 - x0, h = y1 - y0;
  // Kept between calls (a renderer blurs every frame at one size); grown, never shrunk.
  ThreadScratch<std::vector<glm::vec4>, struct GaussianBlurTag> scratch;
  std::vector<glm::vec4>& tmp_storage = scratch.get();
  tmp_storage.resize(std::max(tmp_storage.size(), std::size_t(w) * h));
  glm::vec4* tmp = tmp_storage.data();
  // Horizontal, then vertical; the vertical pass adds whole rows, so it walks memory in order.
  parallel_for_ranges(int{0}, h, 4, [&](int rows_begin, int rows_end) {
    // The row with `radius` copies of its end pixels on either side; four outputs at a time, so four
    // independent sums share each input.
    std::vector<float4> line(std::size_t(w) + 2 * radius + 4);
    for (int y = rows_begin; y != rows_end; ++y) {
      const glm::vec4* row = &image.pixels[std::size_t(y0 + y) * stride + x0];
      for (int i = 0; i < radius; ++i) line[i] = load4(row[0]);
      for (int x = 0; x < w; ++x) line[radius + x] = load4(row[x]);
      for (int i = 0; i < radius + 4; ++i) line[radius + w + i] = load4(row[w - 1]);
      glm::vec4* out = tmp + std::size_t(y) * w;
      for (int x = 0; x < w; x += 4) {
        const float4* in = &line[x];
        float4 a0{}, a1{}, a2{}, a3{};
        for (int m = 0; m < taps; ++m) {
          const float k = kernel[m];
          a0 += k * in[m], a1 += k * in[m + 1], a2 += k * in[m + 2], a3 += k * in[m + 3];
        }
        const float4 sums[4] = {a0, a1, a2, a3};
        for (int j = 0; j < 4 && x + j < w; ++j) store4(out[x + j], sums[j]);
      }
    }
  });
  parallel_for_ranges(int{0}, h, 4, [&](int rows_begin, int rows_end) {
    std::vector<const glm::vec4*> src(taps);  // the rows under each tap, clamped at the edges
    for (int y = rows_begin; y != rows_end; ++y) {
      glm::vec4* out = &image.pixels[std::size_t(y0 + y) * stride + x0];
      for (int i = 0; i < taps; ++i) src[i] = tmp + std::size_t(std::clamp(y + i - radius, 0, h - 1)) * w;
      for (int x = 0; x < w; ++x) {
        float4 acc{};
        for (int i = 0; i < taps; ++i) acc += kernel[i] * load4(src[i][x]);
        store4(out[x], acc);
      }
    }
  });
}

int gaussian_radius(float sigma) {
  return sigma <= 0.0f ? 0 : std::max(1, static_cast<int>(std::ceil(3.0f * sigma)));
}

void gaussian_blur(Image& image, float sigma) {
  if (sigma <= 0.0f || image.empty()) return;
  const std::size_t n = image.pixels.size();
  glm::vec4* px = image.pixels.data();
  parallel_for_ranges(std::size_t{0}, n, 1 << 14, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i != end; ++i) px[i] = glm::vec4(glm::vec3(px[i]) * px[i].w, px[i].w);
  });
  gaussian_blur_premultiplied(image, sigma);
  parallel_for_ranges(std::size_t{0}, n, 1 << 14, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i != end; ++i)
      px[i] = px[i].w > 0.0f ? glm::vec4(glm::vec3(px[i]) / px[i].w, px[i].w) : glm::vec4(0.0f);
  });
}

}  // namespace airbrush
