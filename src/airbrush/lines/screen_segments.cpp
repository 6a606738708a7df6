#include "airbrush/lines/internal/screen_segments.h"

#include <limits>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

namespace airbrush::detail {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// The mesh point that a stroke point (x, y in pixels, eye-space depth) of `camera`'s view shows: the
// eye-space point at that depth whose projection is (x, y), solved from the projection's rows, taken to the
// mesh.
bool unproject(const Camera& camera, const glm::mat4& mesh_from_eye, const glm::vec4& p, glm::vec3& out) {
  const glm::mat4& m = camera.projection;
  const float xn = 2.0f * p.x / float(camera.width) - 1.0f, yn = 1.0f - 2.0f * p.y / float(camera.height);
  const float ez = -p.z;
  const float w_z = m[2][3] * ez + m[3][3];
  // x_ndc * w = x and y_ndc * w = y, linear in the eye-space x and y.
  const float a00 = m[0][0] - xn * m[0][3], a01 = m[1][0] - xn * m[1][3];
  const float a10 = m[0][1] - yn * m[0][3], a11 = m[1][1] - yn * m[1][3];
  const float b0 = xn * w_z - (m[2][0] * ez + m[3][0]), b1 = yn * w_z - (m[2][1] * ez + m[3][1]);
  const float det = a00 * a11 - a01 * a10;
  if (!(std::abs(det) > 0.0f)) return false;
  const glm::vec4 eye((b0 * a11 - a01 * b1) / det, (a00 * b1 - b0 * a10) / det, ez, 1.0f);
  out = glm::vec3(mesh_from_eye * eye);
  return std::isfinite(out.x) && std::isfinite(out.y) && std::isfinite(out.z);
}

// (x, y) in pixels and the eye-space depth of q in `camera`'s view; NaN behind the eye.
glm::vec3 project(const Camera& camera, const glm::vec3& q) {
  const glm::vec4 e = camera.view * glm::vec4(q, 1.0f);
  const glm::vec4 clip = camera.projection * e;
  if (!camera.orthographic && !(clip.w > 1e-6f * camera.radius)) return glm::vec3(kNaN);
  return glm::vec3((clip.x / clip.w * 0.5f + 0.5f) * float(camera.width),
                   (0.5f - clip.y / clip.w * 0.5f) * float(camera.height), -e.z);
}

}  // namespace

std::vector<glm::vec3> moved_points_with_depth(const Stroke& s, const Camera& from, const Camera& to,
                                               const std::vector<glm::vec3>* positions) {
  std::vector<glm::vec3> out(s.points.size(), glm::vec3(kNaN));
  const bool on_surface = positions && s.surface.size() == s.points.size();
  const glm::mat4 mesh_from_eye = glm::inverse(from.view);
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    glm::vec3 q;
    if (on_surface)
      q = s.surface[i].on(*positions);
    else if (!unproject(from, mesh_from_eye, s.points[i], q))
      continue;
    out[i] = project(to, q);
  }
  return out;
}

std::vector<glm::vec2> moved_points(const Stroke& s, const Camera& from, const Camera& to,
                                    const std::vector<glm::vec3>* positions) {
  const std::vector<glm::vec3> moved = moved_points_with_depth(s, from, to, positions);
  return std::vector<glm::vec2>(moved.begin(), moved.end());
}

std::vector<float> arc_lengths(const Stroke& s) {
  std::vector<float> along(s.points.size(), 0.0f);
  for (std::size_t i = 1; i < s.points.size(); ++i)
    along[i] = along[i - 1] + glm::length(glm::vec2(s.points[i]) - glm::vec2(s.points[i - 1]));
  return along;
}

SegmentGrid::SegmentGrid(std::vector<ScreenSegment> segments, float cell) : cell_(cell) {
  for (const ScreenSegment& s : segments)
    if (std::isfinite(s.a.x + s.a.y + s.b.x + s.b.y)) segments_.push_back(s);
  if (segments_.empty()) return;
  glm::vec2 lo(segments_[0].a), hi = lo;
  for (const ScreenSegment& s : segments_)
    lo = glm::min(lo, glm::min(s.a, s.b)), hi = glm::max(hi, glm::max(s.a, s.b));
  // A few million cells at most, however far a moved point strays: beyond that the cells grow.
  constexpr double kMaxCells = 4e6;
  const glm::vec2 extent = hi - lo + glm::vec2(1.0f);
  while (double(extent.x / cell_ + 1.0f) * double(extent.y / cell_ + 1.0f) > kMaxCells) cell_ *= 2.0f;
  origin_ = lo;
  columns_ = static_cast<int>(extent.x / cell_) + 1;
  rows_ = static_cast<int>(extent.y / cell_) + 1;
  cell_start_.assign(std::size_t(columns_) * std::size_t(rows_) + 1, 0);
  // Each segment in every cell its bounding box touches: counted, then placed (compressed rows).
  auto each_cell = [&](const ScreenSegment& s, auto&& f) {
    const glm::vec2 a = (glm::min(s.a, s.b) - origin_) / cell_, b = (glm::max(s.a, s.b) - origin_) / cell_;
    for (int y = int(a.y); y <= std::min(int(b.y), rows_ - 1); ++y)
      for (int x = int(a.x); x <= std::min(int(b.x), columns_ - 1); ++x)
        f(std::size_t(y) * std::size_t(columns_) + std::size_t(x));
  };
  for (const ScreenSegment& s : segments_) each_cell(s, [&](std::size_t c) { ++cell_start_[c + 1]; });
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  entries_.resize(cell_start_.back());
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::uint32_t i = 0; i < segments_.size(); ++i)
    each_cell(segments_[i], [&](std::size_t c) { entries_[fill[c]++] = i; });
}

std::vector<ScreenSegment> stroke_segments(const std::vector<Stroke>& strokes,
                                           const std::vector<std::vector<glm::vec2>>& points,
                                           bool hidden_too) {
  std::vector<ScreenSegment> out;
  for (std::uint32_t k = 0; k < strokes.size(); ++k) {
    const Stroke& s = strokes[k];
    if (!s.visible && !hidden_too) continue;
    const std::vector<glm::vec2>& p = points[k];
    const std::size_t n = p.size();
    const bool has_u = s.u.size() == n;
    const std::size_t segments = s.closed && n > 2 ? n : n - std::min<std::size_t>(n, 1);
    for (std::size_t i = 0; i < segments; ++i) {
      const std::size_t j = (i + 1) % n;
      float ua = has_u ? s.u[i] : 0.0f, ub = has_u ? s.u[j] : 0.0f;
      // The closing segment of a loop runs on from its last u by its length.
      if (has_u && j == 0) ub = ua + glm::length(glm::vec2(s.points[0]) - glm::vec2(s.points[i]));
      out.push_back({p[i], p[j], ua, ub, k});
    }
  }
  return out;
}

}  // namespace airbrush::detail
