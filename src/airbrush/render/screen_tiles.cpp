#include "airbrush/render/internal/screen_tiles.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include <glm/common.hpp>

#include "airbrush/core/parallel.h"

namespace airbrush {

void ScreenTiles::reset(int width, int height) {
  width_ = std::max(width, 1), height_ = std::max(height, 1);
  columns_ = (width_ + kTile - 1) / kTile, rows_ = (height_ + kTile - 1) / kTile;
  marked_.assign(std::size_t(columns_) * std::size_t(rows_), 0);
}

void ScreenTiles::mark_tiles(int tx0, int ty0, int tx1, int ty1) {
  tx0 = std::max(tx0, 0), ty0 = std::max(ty0, 0);
  tx1 = std::min(tx1, columns_ - 1), ty1 = std::min(ty1, rows_ - 1);
  for (int ty = ty0; ty <= ty1; ++ty)
    for (int tx = tx0; tx <= tx1; ++tx)
      // Triangles are marked in parallel: every writer stores the same 1, made well defined by atomic_ref.
      std::atomic_ref<std::uint8_t>(marked_[std::size_t(ty) * columns_ + tx])
          .store(1, std::memory_order_relaxed);
}

void ScreenTiles::mark(glm::vec2 lo, glm::vec2 hi) {
  const glm::vec2 a = glm::min(lo, hi) - 1.0f, b = glm::max(lo, hi) + 1.0f;
  if (!(b.x >= 0.0f && b.y >= 0.0f && a.x < float(width_) && a.y < float(height_))) return;  // or NaN
  const glm::vec2 limit{float(width_), float(height_)};
  const glm::vec2 ca = glm::clamp(a, glm::vec2(0.0f), limit), cb = glm::clamp(b, glm::vec2(0.0f), limit);
  mark_tiles(int(ca.x) / kTile, int(ca.y) / kTile, int(cb.x) / kTile, int(cb.y) / kTile);
}

void ScreenTiles::mark_all() {
  std::fill(marked_.begin(), marked_.end(), std::uint8_t{1});
}

void ScreenTiles::mark_triangles(const std::vector<glm::vec3>& positions,
                                 const std::vector<glm::uvec3>& triangles, const glm::mat4& mesh_to_clip) {
  projected_.resize(positions.size());
  const glm::vec2 half(0.5f * float(width_), 0.5f * float(height_));
  std::atomic<bool> behind{false};
  parallel_for_ranges(std::size_t{0}, positions.size(), 4096, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) {
      const glm::vec4 c = mesh_to_clip * glm::vec4(positions[i], 1.0f);
      if (!(c.w > 1e-6f)) behind.store(true, std::memory_order_relaxed);
      const glm::vec2 p = (glm::vec2(c) / c.w + 1.0f) * half;
      projected_[i] = glm::vec3(p, c.w);
    }
  });
  if (behind) return mark_all();  // a vertex behind the eye: its triangles' rectangles are unbounded
  parallel_for_ranges(std::size_t{0}, triangles.size(), 4096, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t t = lo; t < hi; ++t) {
      const glm::vec2 a(projected_[triangles[t].x]), b(projected_[triangles[t].y]),
          c(projected_[triangles[t].z]);
      mark(glm::min(a, glm::min(b, c)), glm::max(a, glm::max(b, c)));
    }
  });
}

double ScreenTiles::marked_fraction() const {
  return marked_.empty()
             ? 0.0
             : double(std::count(marked_.begin(), marked_.end(), std::uint8_t{1})) / double(marked_.size());
}

std::vector<glm::ivec4> ScreenTiles::rectangles() const {
  std::vector<glm::ivec4> out;
  for (int ty = 0; ty < rows_; ++ty)
    for (int tx = 0; tx < columns_;) {
      if (!marked_[std::size_t(ty) * columns_ + tx]) {
        ++tx;
        continue;
      }
      const int start = tx;
      while (tx < columns_ && marked_[std::size_t(ty) * columns_ + tx]) ++tx;
      out.push_back(
          {start * kTile, ty * kTile, std::min(tx * kTile, width_), std::min((ty + 1) * kTile, height_)});
    }
  return out;
}

}  // namespace airbrush
