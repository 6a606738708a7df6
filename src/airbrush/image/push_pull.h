// push_pull: scattered-data hole filling (Gortler, Grzeszczuk, Szeliski, Cohen, "The Lumigraph", 1996).
#pragma once

#include <cmath>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace airbrush {

/// A grid of accumulated samples, row-major: sum[i] = (sum of w * color, sum of w).
struct SampleGrid {
  int width = 0, height = 0;
  std::vector<glm::vec4> sum;
  SampleGrid() = default;
  SampleGrid(int w, int h) : width(w), height(h), sum(std::size_t(w) * h, glm::vec4(0.0f)) {}

  /// Makes the grid w x h with every sum zero, keeping its storage when it is large enough. Parallel.
  void reset(int w, int h);

  /// Adds a sample of `color` with weight `w` at pixel coordinates (x, y) (pixel centres at +0.5),
  /// bilinearly over the four nearest pixels; what falls outside the grid is dropped.
  void splat(float x, float y, const glm::vec3& color, float w = 1.0f) {
    const float fx = x - 0.5f, fy = y - 0.5f;
    const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
    const float tx = fx - x0, ty = fy - y0;
    const glm::vec4 s(color * w, w);
    if (x0 >= 0 && y0 >= 0 && x0 + 1 < width && y0 + 1 < height) {
      glm::vec4* row = &sum[std::size_t(y0) * width + x0];
      row[0] += ((1 - tx) * (1 - ty)) * s;
      row[1] += (tx * (1 - ty)) * s;
      row[width] += ((1 - tx) * ty) * s;
      row[width + 1] += (tx * ty) * s;
      return;
    }
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx) {
        const int px = x0 + dx, py = y0 + dy;
        if (px < 0 || py < 0 || px >= width || py >= height) continue;
        sum[std::size_t(py) * width + px] += ((dx ? tx : 1 - tx) * (dy ? ty : 1 - ty)) * s;
      }
  }
};

/// Push-pull with its pyramid kept between calls, so that repeated fills of one size (the studio rebuilding
/// a map while the user drags) allocate nothing.
class PushPull {
 public:
  /// Fills every pixel: a pyramid is built by averaging 2x2 blocks by weight (push, weights clamped to 1),
  /// then each level is filled from the coarser one where its own weight is below 1 (pull). Writes the
  /// normalised colors with alpha 1 into `out` (width*height entries). Deterministic; constant fields come
  /// back exactly. A grid with no sample gives zeros.
  void fill(const SampleGrid& grid, glm::vec4* out);

 private:
  struct Level {
    int w = 0, h = 0;
    std::vector<glm::vec4> p;  ///< (color * a, a), the weight a clamped to [0, 1]
  };
  /// Where a fine column reads the coarse level: the two neighbours and the weight of the second.
  struct Tap {
    int i0, i1;
    float t;
  };
  static Tap coarse_tap(int i, int coarse_n);
  std::vector<Level> levels_;
  std::vector<Tap> taps_;
};

/// One-shot push-pull (see PushPull::fill), returning the colors.
std::vector<glm::vec3> push_pull(const SampleGrid& grid);
/// One-shot push-pull into `out` (width*height entries).
void push_pull(const SampleGrid& grid, glm::vec4* out);

}  // namespace airbrush
