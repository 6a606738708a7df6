#include "airbrush/lines/stroke_coherence.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "airbrush/lines/internal/screen_segments.h"

namespace airbrush {

CoherenceStep coherence_step(const std::vector<Stroke>& a, const Camera& camera_a,
                             const std::vector<Stroke>& b, const Camera& camera_b,
                             const std::vector<glm::vec3>* positions_b, float radius) {
  CoherenceStep step;
  std::vector<std::vector<glm::vec2>> b_points(b.size());
  for (std::size_t k = 0; k < b.size(); ++k)
    for (const glm::vec4& p : b[k].points) b_points[k].emplace_back(p);
  const detail::SegmentGrid grid(detail::stroke_segments(b, b_points), radius);
  for (const Stroke& s : a) {
    if (!s.visible || s.points.size() < 2) continue;
    const std::vector<glm::vec2> moved = detail::moved_points(s, camera_a, camera_b, positions_b);
    const std::size_t n = s.points.size();
    const bool has_u = s.u.size() == n;
    const std::size_t segments = s.closed && n > 2 ? n : n - 1;
    for (std::size_t i = 0; i < segments; ++i) {
      const std::size_t j = (i + 1) % n;
      const float length = glm::length(glm::vec2(s.points[j]) - glm::vec2(s.points[i]));
      if (!(length > 0.0f)) continue;
      step.visible_length += length;
      const float ua = has_u ? s.u[i] : 0.0f, ub = has_u ? (j == 0 ? s.u[i] + length : s.u[j]) : 0.0f;
      // Samples a pixel apart or closer, each standing for its share of the segment.
      const int count = std::max(1, static_cast<int>(std::ceil(length)));
      const float share = length / float(count);
      for (int k = 0; k < count; ++k) {
        const float t = (float(k) + 0.5f) / float(count);
        const glm::vec2 q = moved[i] + (moved[j] - moved[i]) * t;
        const auto hit = std::isfinite(q.x + q.y) ? grid.nearest(q, radius, [](const auto&) { return true; })
                                                  : std::nullopt;
        if (!hit) {
          step.popped_length += share;
          continue;
        }
        const detail::ScreenSegment& g = grid.segment(hit->segment);
        if (has_u && b[g.stroke].u.size() == b[g.stroke].points.size())
          step.u_changes.push_back(std::abs(g.ua + (g.ub - g.ua) * hit->t - (ua + (ub - ua) * t)));
      }
    }
  }
  return step;
}

void CoherenceMeter::add(const std::vector<Stroke>& strokes, const Camera& camera,
                         const std::vector<glm::vec3>* positions) {
  if (has_previous_) {
    CoherenceStep step = coherence_step(previous_, previous_camera_, strokes, camera, positions);
    ++steps_;
    if (step.visible_length > 0.0) pop_sum_ += step.popped_length / step.visible_length;
    u_changes_.insert(u_changes_.end(), step.u_changes.begin(), step.u_changes.end());
  }
  previous_ = strokes;
  previous_camera_ = camera;
  has_previous_ = true;
}

double CoherenceMeter::drift() const {
  if (u_changes_.empty()) return 0.0;
  std::vector<float> v = u_changes_;
  const auto mid = v.begin() + std::ptrdiff_t(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace airbrush
