// What tracking strokes from frame to frame and measuring their coherence share: a frame's strokes moved
// into the next frame's view with the mesh's exact motion, and a grid over strokes' segments on screen that
// finds the one nearest a point. Internal to the lines module (stroke_tracking.cpp, stroke_coherence.cpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "airbrush/lines/camera.h"
#include "airbrush/lines/stroke.h"

namespace airbrush::detail {

/// Stroke `s`'s points in the view `to`: each point's place on the mesh in the view `from` (its surface
/// point on `positions`, the mesh's vertices in `to`'s frame, where both are given; else the point itself,
/// unprojected through `from`, which holds for a mesh that does not move) projected through `to`. A point
/// that lands behind the eye, or cannot be unprojected, is NaN.
std::vector<glm::vec2> moved_points(const Stroke& s, const Camera& from, const Camera& to,
                                    const std::vector<glm::vec3>* positions);
/// The same with each moved point's eye-space depth in `to` as z.
std::vector<glm::vec3> moved_points_with_depth(const Stroke& s, const Camera& from, const Camera& to,
                                               const std::vector<glm::vec3>* positions);

/// The arc length on screen at each point of `s` from its first (0 there).
std::vector<float> arc_lengths(const Stroke& s);

/// One segment of a stroke on screen, with its brush parameter at both ends.
struct ScreenSegment {
  glm::vec2 a, b;
  float ua = 0.0f, ub = 0.0f;
  std::uint32_t stroke = 0;  ///< the index of its stroke
};

/// Segments binned into square cells for nearest-segment queries within a small radius.
class SegmentGrid {
 public:
  /// Bins `segments` into cells of `cell` pixels (segments with a NaN end are left out).
  SegmentGrid(std::vector<ScreenSegment> segments, float cell);

  struct Hit {
    std::uint32_t segment = 0;
    float t = 0.0f;         ///< where along it, 0 at a, 1 at b
    float distance = 0.0f;  ///< from the query point, pixels
  };
  /// The segment nearest `p` within `radius` among those `accept(segment)` takes, if any.
  template <class Accept>
  std::optional<Hit> nearest(glm::vec2 p, float radius, Accept&& accept) const;

  const ScreenSegment& segment(std::uint32_t i) const { return segments_[i]; }

 private:
  std::vector<ScreenSegment> segments_;
  glm::vec2 origin_{0.0f};
  float cell_ = 1.0f;
  int columns_ = 0, rows_ = 0;
  std::vector<std::uint32_t> cell_start_, entries_;  ///< cell c holds entries_[cell_start_[c] ..[c + 1])

  bool cell_of(glm::vec2 p, int& x, int& y) const;
};

/// The segments of `strokes` (closing ones included) at `points` (per stroke, as moved_points gives them)
/// with their u (Stroke::u; 0 where a stroke has none), visible strokes only unless `hidden_too`.
std::vector<ScreenSegment> stroke_segments(const std::vector<Stroke>& strokes,
                                           const std::vector<std::vector<glm::vec2>>& points,
                                           bool hidden_too = false);

/// The squared distance from p to segment (a, b), and where along it the nearest point lies.
inline float distance_squared(glm::vec2 p, glm::vec2 a, glm::vec2 b, float& t) {
  const glm::vec2 d = b - a;
  const float len2 = d.x * d.x + d.y * d.y;
  t = len2 > 0.0f ? glm::clamp(((p.x - a.x) * d.x + (p.y - a.y) * d.y) / len2, 0.0f, 1.0f) : 0.0f;
  const glm::vec2 q = a + t * d - p;
  return q.x * q.x + q.y * q.y;
}

template <class Accept>
std::optional<SegmentGrid::Hit> SegmentGrid::nearest(glm::vec2 p, float radius, Accept&& accept) const {
  if (columns_ == 0) return std::nullopt;
  const int x0 = static_cast<int>(std::floor((p.x - radius - origin_.x) / cell_));
  const int x1 = static_cast<int>(std::floor((p.x + radius - origin_.x) / cell_));
  const int y0 = static_cast<int>(std::floor((p.y - radius - origin_.y) / cell_));
  const int y1 = static_cast<int>(std::floor((p.y + radius - origin_.y) / cell_));
  std::optional<Hit> best;
  float best_d2 = radius * radius;
  for (int y = std::max(y0, 0); y <= std::min(y1, rows_ - 1); ++y)
    for (int x = std::max(x0, 0); x <= std::min(x1, columns_ - 1); ++x) {
      const std::size_t c = std::size_t(y) * std::size_t(columns_) + std::size_t(x);
      for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
        const std::uint32_t i = entries_[k];
        const ScreenSegment& s = segments_[i];
        float t;
        const float d2 = distance_squared(p, s.a, s.b, t);
        if (d2 <= best_d2 && accept(s)) best_d2 = d2, best = Hit{i, t, std::sqrt(d2)};
      }
    }
  return best;
}

}  // namespace airbrush::detail
