#include "airbrush/image/push_pull.h"
#include "airbrush/core/parallel.h"

#include <algorithm>

#include "airbrush/core/float4.h"

namespace airbrush {
namespace {

// (color * a, a) with the weight a clamped to at most 1 (exactly 1 where it was more).
float4 clamp_weight(float4 s) {
  return s[3] > 1.0f ? s / s[3] : s;
}

}  // namespace

// The coarse sample position of fine index i when a level is upsampled by two, clamped at the edges.
PushPull::Tap PushPull::coarse_tap(int i, int coarse_n) {
  const float c = std::clamp((i + 0.5f) * 0.5f - 0.5f, 0.0f, float(coarse_n - 1));
  const int i0 = static_cast<int>(c);
  return {i0, std::min(i0 + 1, coarse_n - 1), c - i0};
}

void SampleGrid::reset(int w, int h) {
  width = w, height = h;
  sum.resize(std::size_t(w) * h);
  parallel_for_ranges(std::size_t{0}, sum.size(), 1 << 16, [&](std::size_t begin, std::size_t end) {
    std::fill(sum.begin() + begin, sum.begin() + end, glm::vec4(0.0f));
  });
}

void PushPull::fill(const SampleGrid& grid, glm::vec4* out) {
  // Push: level k + 1 averages 2x2 blocks of level k by weight. Level 0 is the grid itself, its weights
  // clamped as they are read; levels_[k] is level k + 1.
  std::size_t count = 0;
  for (int w = grid.width, h = grid.height; w > 1 || h > 1; ++count) {
    w = (w + 1) / 2, h = (h + 1) / 2;
    if (levels_.size() <= count) levels_.emplace_back();
    Level& c = levels_[count];
    c.w = w, c.h = h;
    c.p.resize(std::size_t(w) * h);
  }
  for (std::size_t k = 0; k < count; ++k) {
    Level& c = levels_[k];
    const glm::vec4* fine = k == 0 ? grid.sum.data() : levels_[k - 1].p.data();
    const int fw = k == 0 ? grid.width : levels_[k - 1].w, fh = k == 0 ? grid.height : levels_[k - 1].h;
    const bool clamp_fine = k == 0;
    parallel_for_ranges(int{0}, c.h, 8, [&](int rows_begin, int rows_end) {
      const auto at = [&](const glm::vec4* row, int i) {
        return clamp_fine ? clamp_weight(load4(row[i])) : load4(row[i]);
      };
      for (int y = rows_begin; y != rows_end; ++y) {
        const glm::vec4* r0 = fine + std::size_t(2 * y) * fw;
        const glm::vec4* r1 = 2 * y + 1 < fh ? r0 + fw : r0;
        const float row_weight = r1 != r0 ? 1.0f : 0.0f;
        glm::vec4* dst = c.p.data() + std::size_t(y) * c.w;
        for (int x = 0; x < c.w; ++x) {
          const int x0 = 2 * x, x1 = std::min(2 * x + 1, fw - 1);
          const float column_weight = x1 != x0 ? 1.0f : 0.0f;
          const float4 s = at(r0, x0) + column_weight * at(r0, x1) +
                           row_weight * (at(r1, x0) + column_weight * at(r1, x1));
          store4(dst[x], clamp_weight(s));
        }
      }
    });
  }
  if (count == 0) {  // a 1x1 grid
    const glm::vec4 p = grid.sum[0];
    out[0] = p.w > 0 ? glm::vec4(glm::vec3(p) / p.w, 1.0f) : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    return;
  }
  for (glm::vec4& p : levels_[count - 1].p) p = p.w > 0 ? p / p.w : glm::vec4(0.0f);
  // Pull: fill each finer level from a bilinear interpolation of the coarser, already filled one (colors
  // with weight 1): a * color + (1 - a) * coarse. The finest level writes straight into `out`.
  for (std::size_t k = count; k-- > 0;) {
    const Level& c = levels_[k];
    const bool finest = k == 0;
    const int fw = finest ? grid.width : levels_[k - 1].w, fh = finest ? grid.height : levels_[k - 1].h;
    glm::vec4* fine = finest ? out : levels_[k - 1].p.data();
    taps_.resize(fw);
    for (int x = 0; x < fw; ++x) taps_[x] = coarse_tap(x, c.w);
    parallel_for_ranges(int{0}, fh, 8, [&](int rows_begin, int rows_end) {
      std::vector<glm::vec4> blended(c.w);  // the two coarse rows around a fine row, blended vertically
      for (int y = rows_begin; y != rows_end; ++y) {
        const Tap ty = coarse_tap(y, c.h);
        const glm::vec4* c0 = c.p.data() + std::size_t(ty.i0) * c.w;
        const glm::vec4* c1 = c.p.data() + std::size_t(ty.i1) * c.w;
        bool have_blend = false;
        const glm::vec4* src = finest ? grid.sum.data() + std::size_t(y) * fw : fine + std::size_t(y) * fw;
        glm::vec4* dst = fine + std::size_t(y) * fw;
        for (int x = 0; x < fw; ++x) {
          float4 p = finest ? clamp_weight(load4(src[x])) : load4(src[x]);
          if (p[3] < 1.0f) {  // weight 1 is the clamped maximum: a full texel keeps its own color
            if (!have_blend) {
              for (int i = 0; i < c.w; ++i) {
                const float4 a = load4(c0[i]);
                store4(blended[i], a + ty.t * (load4(c1[i]) - a));
              }
              have_blend = true;
            }
            const Tap& tx = taps_[x];
            const float4 a = load4(blended[tx.i0]);
            p += (1.0f - p[3]) * (a + tx.t * (load4(blended[tx.i1]) - a));
          }
          p[3] = 1.0f;
          store4(dst[x], p);
        }
      }
    });
  }
}

std::vector<glm::vec3> push_pull(const SampleGrid& grid) {
  std::vector<glm::vec4> filled(grid.sum.size());
  push_pull(grid, filled.data());
  std::vector<glm::vec3> out(filled.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = glm::vec3(filled[i]);
  return out;
}

void push_pull(const SampleGrid& grid, glm::vec4* out) {
  PushPull().fill(grid, out);
}

}  // namespace airbrush
