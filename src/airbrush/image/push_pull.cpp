#include "airbrush/image/push_pull.h"

#include <tbb/parallel_for.h>

#include <algorithm>

namespace airbrush {
namespace {

// One pyramid level: (color * a, a) with the weight a clamped to [0, 1], so colors need no division until
// the end.
struct Level {
  int w, h;
  std::vector<glm::vec4> p;
};

glm::vec4 clamp_weight(glm::vec4 s) {
  return s.w > 1.0f ? s / s.w : s;
}

}  // namespace

std::vector<glm::vec3> push_pull(const SampleGrid& grid) {
  std::vector<Level> levels;
  levels.push_back({grid.width, grid.height, std::vector<glm::vec4>(grid.sum.size())});
  tbb::parallel_for(std::size_t{0}, grid.sum.size(),
                    [&](std::size_t i) { levels[0].p[i] = clamp_weight(grid.sum[i]); });
  // Push: halve until one pixel remains.
  while (levels.back().w > 1 || levels.back().h > 1) {
    const Level& f = levels.back();
    Level c{(f.w + 1) / 2, (f.h + 1) / 2, {}};
    c.p.resize(std::size_t(c.w) * c.h);
    tbb::parallel_for(0, c.h, [&](int y) {
      for (int x = 0; x < c.w; ++x) {
        glm::vec4 s(0.0f);
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx) {
            const int fx = 2 * x + dx, fy = 2 * y + dy;
            if (fx < f.w && fy < f.h) s += f.p[std::size_t(fy) * f.w + fx];
          }
        c.p[std::size_t(y) * c.w + x] = clamp_weight(s);
      }
    });
    levels.push_back(std::move(c));
  }
  // Pull: fill each finer level from a bilinear interpolation of the coarser (already filled) one. A filled
  // level holds normalised colors with weight 1.
  Level& top = levels.back();
  for (glm::vec4& p : top.p) p = p.w > 0 ? p / p.w : glm::vec4(0.0f);
  for (int l = static_cast<int>(levels.size()) - 2; l >= 0; --l) {
    Level& f = levels[l];
    const Level& c = levels[l + 1];
    tbb::parallel_for(0, f.h, [&](int y) {
      const float cy = std::clamp((y + 0.5f) * 0.5f - 0.5f, 0.0f, float(c.h - 1));
      const int y0 = static_cast<int>(cy), y1 = std::min(y0 + 1, c.h - 1);
      const float ty = cy - y0;
      for (int x = 0; x < f.w; ++x) {
        glm::vec4& p = f.p[std::size_t(y) * f.w + x];
        if (p.w >= 1.0f) {
          p /= p.w;
          continue;
        }
        const float cx = std::clamp((x + 0.5f) * 0.5f - 0.5f, 0.0f, float(c.w - 1));
        const int x0 = static_cast<int>(cx), x1 = std::min(x0 + 1, c.w - 1);
        const float tx = cx - x0;
        const auto at = [&](int xx, int yy) { return c.p[std::size_t(yy) * c.w + xx]; };
        const glm::vec4 coarse = (at(x0, y0) * (1 - tx) + at(x1, y0) * tx) * (1 - ty) +
                                 (at(x0, y1) * (1 - tx) + at(x1, y1) * tx) * ty;
        // p holds (a * color, a): blend a * color + (1 - a) * coarse.
        p = glm::vec4(glm::vec3(p) + (1.0f - p.w) * glm::vec3(coarse), 1.0f);
      }
    });
  }
  std::vector<glm::vec3> out(levels[0].p.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = glm::vec3(levels[0].p[i]);
  return out;
}

}  // namespace airbrush
