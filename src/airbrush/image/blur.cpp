#include "airbrush/image/blur.h"
#include "airbrush/core/parallel.h"

#include <algorithm>
#include <cmath>
#include <cstring>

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

namespace {

// Two RGBA pixels in one register. The loops below are compiled twice, for x86-64's baseline (SSE2: each
// float8 two registers) and for AVX2 (one), and the machine's is chosen when the program starts: the same
// multiplies and adds in the same order either way (no fused multiply-add), so the same result to the bit
// on every machine.
using float8 = float __attribute__((vector_size(32)));

// load8 and store8 are always inlined, so the warning that a 32-byte vector is passed differently with and
// without AVX does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

[[gnu::always_inline]] inline float8 load8(const glm::vec4* p) {
  float8 r;
  std::memcpy(&r, p, sizeof r);
  return r;
}
[[gnu::always_inline]] inline void store8(glm::vec4* p, float8 r) {
  std::memcpy(p, &r, sizeof r);
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define AIRBRUSH_BLUR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define AIRBRUSH_BLUR_CLONES
#endif

// Pixels are blurred eight at a time: rows are padded to a multiple of this (the padding's values are
// finite and ignored).
constexpr int kBlock = 8;

int padded(int w) {
  return (w + kBlock - 1) / kBlock * kBlock;
}

// out[x] = the kernel's weighted sum of sources[i][x] over its 2 radius + 1 taps i, for x in [0, padded(w))
// (each source that long). The kernel is symmetric: each pair of taps the same distance from the centre is
// added before it is weighted. Across a row the sources are the row shifted by each tap (its end pixels
// repeated past either end); down, the rows under each tap.
AIRBRUSH_BLUR_CLONES
void weighted_sum(const glm::vec4* const* sources, int w, const float* kernel, int radius, glm::vec4* out) {
  for (int x = 0; x < w; x += kBlock) {
    float8 a[kBlock / 2];
    for (int j = 0; j < kBlock / 2; ++j) a[j] = kernel[radius] * load8(sources[radius] + x + 2 * j);
    for (int d = 1; d <= radius; ++d) {
      const float k = kernel[radius - d];
      const glm::vec4 *before = sources[radius - d] + x, *after = sources[radius + d] + x;
      for (int j = 0; j < kBlock / 2; ++j) a[j] += k * (load8(before + 2 * j) + load8(after + 2 * j));
    }
    for (int j = 0; j < kBlock / 2; ++j) store8(out + x + 2 * j, a[j]);
  }
}

// One task's rows: the horizontal blur of each row they need, kept in a ring of 2 radius + 1 rows (a few
// hundred kilobytes, so the vertical pass reads them from the cache rather than from memory), and a row's
// output.
struct BandScratch {
  std::vector<glm::vec4> line, ring, row;
  std::vector<const glm::vec4*> shifted;  // the line under each horizontal tap
  std::vector<const glm::vec4*> sources;  // the ring's rows under each vertical tap
};

}  // namespace

void gaussian_blur_premultiplied_rows(const Image& image, float sigma, const glm::ivec4& rectangle,
                                      const BlurredRowFn& row_out) {
  const int x0 = std::max(rectangle.x, 0), y0 = std::max(rectangle.y, 0);
  const int x1 = std::min(rectangle.z, image.width), y1 = std::min(rectangle.w, image.height);
  if (image.empty() || x1 <= x0 || y1 <= y0) return;
  const int stride = image.width, w = x1 - x0, h = y1 - y0;
  const glm::vec4* source = image.pixels.data() + std::size_t(y0) * stride + x0;
  if (sigma <= 0.0f) {
    parallel_for(0, h, [&](int y) { row_out(y0 + y, source + std::size_t(y) * stride); });
    return;
  }
  const std::vector<float> kernel = gaussian_kernel(sigma);
  const int radius = static_cast<int>(kernel.size() / 2), taps = 2 * radius + 1;
  // Bands of rows, each blurred on its own: a band recomputes the horizontal blur of the `radius` rows
  // beyond either end, so a band is several times that.
  const std::size_t band = std::size_t(std::max(64, 8 * taps));
  parallel_for_ranges(int{0}, h, band, [&](int begin, int end) {
    ThreadScratch<BandScratch, struct GaussianBlurTag> scratch;
    BandScratch& sc = scratch.get();
    const int wp = padded(w);
    sc.line.resize(std::size_t(wp) + 2 * radius + kBlock);
    sc.ring.resize(std::size_t(taps) * wp);
    sc.row.resize(std::size_t(wp));
    sc.sources.resize(std::size_t(taps));
    sc.shifted.resize(std::size_t(taps));
    for (int i = 0; i < taps; ++i) sc.shifted[i] = sc.line.data() + i;
    const auto ring_row = [&](int y) { return sc.ring.data() + std::size_t(y % taps) * wp; };
    int next = begin;  // the next row to write
    for (int y = std::max(begin - radius, 0); y < std::min(end + radius, h); ++y) {
      const glm::vec4* row = source + std::size_t(y) * stride;
      glm::vec4* line = sc.line.data();
      std::fill_n(line, radius, row[0]);
      std::copy_n(row, w, line + radius);
      std::fill(line + radius + w, line + sc.line.size(), row[w - 1]);
      weighted_sum(sc.shifted.data(), w, kernel.data(), radius, ring_row(y));
      // Every row whose rows below (clamped to the last) are now blurred across.
      for (; next < end && std::min(next + radius, h - 1) <= y; ++next) {
        for (int i = 0; i < taps; ++i) sc.sources[i] = ring_row(std::clamp(next + i - radius, 0, h - 1));
        weighted_sum(sc.sources.data(), w, kernel.data(), radius, sc.row.data());
        row_out(y0 + next, sc.row.data());
      }
    }
  });
}

void gaussian_blur_premultiplied(Image& image, float sigma, const glm::ivec4& rectangle) {
  const int x0 = std::max(rectangle.x, 0), y0 = std::max(rectangle.y, 0);
  const int x1 = std::min(rectangle.z, image.width), y1 = std::min(rectangle.w, image.height);
  if (sigma <= 0.0f || image.empty() || x1 <= x0 || y1 <= y0) return;
  const int stride = image.width, w = x1 - x0;
  // The rows blurred into a copy (kept between calls; grown, never shrunk), then copied back: a band's
  // rows are read by its neighbours.
  ThreadScratch<std::vector<glm::vec4>, struct GaussianBlurCopyTag> scratch;
  std::vector<glm::vec4>& copy = scratch.get();
  copy.resize(std::max(copy.size(), std::size_t(w) * (y1 - y0)));
  gaussian_blur_premultiplied_rows(image, sigma, {x0, y0, x1, y1}, [&](int y, const glm::vec4* row) {
    std::copy_n(row, w, copy.data() + std::size_t(y - y0) * w);
  });
  parallel_for(y0, y1, [&](int y) {
    std::copy_n(copy.data() + std::size_t(y - y0) * w, w, image.pixels.data() + std::size_t(y) * stride + x0);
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
