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
  parallel_for_ranges(std::size_t{0}, positions.size(), 8192, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) {
      const glm::vec4 c = mesh_to_clip * glm::vec4(positions[i], 1.0f);
      if (!(c.w > 1e-6f)) behind.store(true, std::memory_order_relaxed);
      projected_[i] = (glm::vec2(c) / c.w + 1.0f) * half;
    }
  });
  if (behind) return mark_all();  // a vertex behind the eye: its triangles' rectangles are unbounded
  parallel_for_ranges(std::size_t{0}, triangles.size(), 4096, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t t = lo; t < hi; ++t) {
      const glm::vec2 a = projected_[triangles[t].x], b = projected_[triangles[t].y],
                      c = projected_[triangles[t].z];
      mark(glm::min(a, glm::min(b, c)), glm::max(a, glm::max(b, c)));
    }
  });
}

std::vector<float> ScreenTiles::longest_edges(const std::vector<glm::vec3>& positions,
                                              const std::vector<glm::uvec3>& triangles) {
  std::vector<float> reach(positions.size(), 0.0f);
  for (const glm::uvec3& t : triangles)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      const float d = glm::distance(positions[a], positions[b]);
      reach[a] = std::max(reach[a], d), reach[b] = std::max(reach[b], d);
    }
  return reach;
}

void ScreenTiles::mark_vertex_balls(const std::vector<glm::vec3>& positions, const std::vector<float>& reach,
                                    const Camera& cam) {
  const glm::mat4 to_clip = cam.projection * cam.view;
  const glm::mat3 v(cam.view);
  const float view_scale = std::max({glm::length(v[0]), glm::length(v[1]), glm::length(v[2])});
  const glm::vec2 scale(std::abs(cam.projection[0][0]), std::abs(cam.projection[1][1]));
  const glm::vec2 half(0.5f * float(width_), 0.5f * float(height_));
  const float pixels = std::max(scale.x * half.x, scale.y * half.y);  // a unit at clip w = 1, in pixels
  // In perspective a ball seen at angle theta off the axis spreads over tan(theta +- its angular radius) on
  // the image plane, up to (1 + tan^2) times its angular radius: tan at most the frame's corner's, plus the
  // ball's own angle.
  const float corner = glm::length(1.0f / glm::max(scale, glm::vec2(1e-6f)));
  std::atomic<bool> everything{false};
  parallel_for_ranges(std::size_t{0}, positions.size(), 8192, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) {
      const glm::vec4 c = to_clip * glm::vec4(positions[i], 1.0f);
      const float r = reach[i] * view_scale;
      float radius = pixels * r;
      if (!cam.orthographic) {
        if (!(c.w > r + 1e-6f)) {
          everything.store(true, std::memory_order_relaxed);
          return;
        }
        const float angle = r / (c.w - r), tan_reach = corner + angle;
        radius *= (1.0f + tan_reach * tan_reach) / (c.w - r);
      }
      const glm::vec2 p = (glm::vec2(c) / c.w + 1.0f) * half;
      mark(p - radius, p + radius);
    }
  });
  if (everything) mark_all();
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
