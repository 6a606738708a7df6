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
  std::vector<glm::vec4> filled(grid.sum.size());
  push_pull(grid, filled.data());
  std::vector<glm::vec3> out(filled.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = glm::vec3(filled[i]);
  return out;
}

void push_pull(const SampleGrid& grid, glm::vec4* out) {
  // Level 0 is the grid itself (weights clamped as they are read); levels 1.. are the pyramid.
  const auto fine_at = [&](int l, const std::vector<Level>& levels, std::size_t i) {
    return l == 0 ? clamp_weight(grid.sum[i]) : levels[l - 1].p[i];
  };
  std::vector<Level> levels;
  int w = grid.width, h = grid.height;
  while (w > 1 || h > 1) {
    const int l = static_cast<int>(levels.size());
    Level c{(w + 1) / 2, (h + 1) / 2, {}};
    c.p.resize(std::size_t(c.w) * c.h);
    tbb::parallel_for(0, c.h, [&](int y) {
      for (int x = 0; x < c.w; ++x) {
        glm::vec4 s(0.0f);
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx) {
            const int fx = 2 * x + dx, fy = 2 * y + dy;
            if (fx < w && fy < h) s += fine_at(l, levels, std::size_t(fy) * w + fx);
          }
        c.p[std::size_t(y) * c.w + x] = clamp_weight(s);
      }
    });
    levels.push_back(std::move(c));
    w = levels.back().w, h = levels.back().h;
  }
  // Pull: fill each finer level from a bilinear interpolation of the coarser (already filled) one. A filled
  // level holds normalised colors with weight 1. The finest level writes straight into `out`.
  if (levels.empty()) {
    for (std::size_t i = 0; i < grid.sum.size(); ++i) {
      const glm::vec4 p = grid.sum[i];
      out[i] = p.w > 0 ? glm::vec4(glm::vec3(p) / p.w, 1.0f) : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    }
    return;
  }
  for (glm::vec4& p : levels.back().p) p = p.w > 0 ? p / p.w : glm::vec4(0.0f);
  for (int l = static_cast<int>(levels.size()) - 1; l >= 0; --l) {
    const Level& c = levels[l];
    const int fw = l == 0 ? grid.width : levels[l - 1].w, fh = l == 0 ? grid.height : levels[l - 1].h;
    glm::vec4* fine = l == 0 ? out : levels[l - 1].p.data();
    tbb::parallel_for(0, fh, [&](int y) {
      const float cy = std::clamp((y + 0.5f) * 0.5f - 0.5f, 0.0f, float(c.h - 1));
      const int y0 = static_cast<int>(cy), y1 = std::min(y0 + 1, c.h - 1);
      const float ty = cy - y0;
      for (int x = 0; x < fw; ++x) {
        const std::size_t i = std::size_t(y) * fw + x;
        const glm::vec4 p = l == 0 ? clamp_weight(grid.sum[i]) : fine[i];
        if (p.w >= 1.0f) {
          fine[i] = glm::vec4(glm::vec3(p) / p.w, 1.0f);
          continue;
        }
        const float cx = std::clamp((x + 0.5f) * 0.5f - 0.5f, 0.0f, float(c.w - 1));
        const int x0 = static_cast<int>(cx), x1 = std::min(x0 + 1, c.w - 1);
        const float tx = cx - x0;
        const auto at = [&](int xx, int yy) { return c.p[std::size_t(yy) * c.w + xx]; };
        const glm::vec4 coarse = (at(x0, y0) * (1 - tx) + at(x1, y0) * tx) * (1 - ty) +
                                 (at(x0, y1) * (1 - tx) + at(x1, y1) * tx) * ty;
        // p holds (a * color, a): blend a * color + (1 - a) * coarse.
        fine[i] = glm::vec4(glm::vec3(p) + (1.0f - p.w) * glm::vec3(coarse), 1.0f);
      }
    });
  }
}

}  // namespace airbrush
