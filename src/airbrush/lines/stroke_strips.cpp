#include "airbrush/lines/stroke_strips.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace airbrush {
namespace {

constexpr float kMitreLimit = 3.0f;
// Turns sharper than this (the cosine between the segments' directions) get a bevel, two pairs of vertices
// at the point, rather than a mitre: a mitre there would reach far past the line as a spike.
constexpr float kBevelCosine = -0.5f;
// Points closer than this to the previous one are skipped (the last point is kept): their direction is
// noise at the scale of a pixel, and would turn the strip's normal at random.
constexpr float kMinSpacing = 0.3f;
constexpr float kFringe = 1.0f;
// Width by curvature: a turn of this radius (pixels) halves the width at width_by_curvature 1.
constexpr float kCurvatureRadius = 10.0f;  // pixels of antialiasing fringe outside the half width

float smoothstep01(float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

glm::vec2 perpendicular(const glm::vec2& d) {
  return {-d.y, d.x};
}

// A stroke's distinct points (repeats would have no direction) as (x, y, fade, warm), with a width factor
// each (by depth, then by curvature), and whether it is drawn closed.
struct StripPoints {
  std::vector<glm::vec4> p;
  std::vector<float> width_factor;
  std::vector<float> u;  ///< the stroke's parameter at each point, where it has one (Stroke::u)
  bool closed = false;
};

StripPoints strip_points(const Stroke& stroke, const StrokeStyle& style) {
  StripPoints sp;
  std::vector<glm::vec4>& p = sp.p;
  p.reserve(stroke.points.size());
  for (std::size_t i = 0; i < stroke.points.size(); ++i) {
    const glm::vec4 q = stroke.points[i];
    const float fade = i < stroke.fade.size() ? stroke.fade[i] : 1.0f;
    const bool last = i + 1 == stroke.points.size();
    if (!p.empty() && glm::length(glm::vec2(q) - glm::vec2(p.back())) <= (last ? 1e-3f : kMinSpacing))
      continue;
    p.push_back({q.x, q.y, fade, q.w});
    if (stroke.u.size() == stroke.points.size()) sp.u.push_back(stroke.u[i]);
    // Nearer strokes wider: (reference depth / depth) ^ width_by_depth.
    const bool by_depth = style.width_by_depth > 0.0f && q.z > 0.0f && style.depth_reference > 0.0f;
    sp.width_factor.push_back(
        by_depth ? std::clamp(std::pow(style.depth_reference / q.z, style.width_by_depth), 0.25f, 4.0f)
                 : 1.0f);
  }
  // A closed stroke may come back to its first point's position (a contour through a vertex where g is 0).
  while (stroke.closed && p.size() > 1 && glm::length(glm::vec2(p.front()) - glm::vec2(p.back())) <= 1e-3f)
    p.pop_back(), sp.width_factor.pop_back(), sp.u.resize(std::min(sp.u.size(), p.size()));
  sp.closed = stroke.closed && p.size() >= 3;
  // Width by curvature: thinner where the stroke turns tightly on screen, as a brush does. The turning
  // angle at a point over the mean length of its two segments is the curvature (1 / pixels).
  const std::size_t n = p.size();
  if (style.width_by_curvature > 0.0f && n >= 2)
    for (std::size_t i = 0; i < n; ++i) {
      const bool inner = sp.closed || (i > 0 && i + 1 < n);
      if (!inner) continue;
      const glm::vec2 a(p[i > 0 ? i - 1 : n - 1]), b(p[i]), c(p[i + 1 < n ? i + 1 : 0]);
      const float la = glm::length(b - a), lc = glm::length(c - b);
      const float cosine = glm::dot(b - a, c - b) / (la * lc);
      const float curvature = std::acos(std::clamp(cosine, -1.0f, 1.0f)) / (0.5f * (la + lc));
      sp.width_factor[i] *=
          std::max(0.25f, 1.0f / (1.0f + style.width_by_curvature * kCurvatureRadius * curvature));
    }
  return sp;
}

// Writes a strip's vertex pairs: each point's pair across the line (or, one-sided, from just outside it to
// its full width on the surface's side), with the style's width, opacity and softness at its warmth.
struct StripWriter {
  const StrokeStyle& style;
  const StripPoints& points;
  bool one_sided;
  float inside_sign;  ///< the surface's side: +normal when it lies on the stroke's right (inside = -1)
  float dash;
  std::vector<StripVertex>& out;

  void emit(const glm::vec2& at, const glm::vec2& normal, float mitre, std::size_t i, float taper, float s) {
    const std::vector<glm::vec4>& p = points.p;
    const std::vector<float>& width_factor = points.width_factor;
    const glm::vec4 q = p[i];
    const float w = q.w;
    const float half = 0.5f * (style.cool_width + (style.warm_width - style.cool_width) * w) *
                       (0.25f + 0.75f * taper) * width_factor[i];
    const float opacity = (style.cool_opacity + (style.warm_opacity - style.cool_opacity) * w) * taper * q.z;
    const float softness = style.cool_softness + (style.warm_softness - style.cool_softness) * w;
    if (one_sided) {
      // From a pixel outside the line to its full width inside, on the surface's side (`inside` sign).
      const glm::vec2 in = normal * inside_sign;
      out.push_back({at - in * (kFringe * mitre), -kFringe, half, softness, opacity, w, 1.0f, s, dash});
      out.push_back({at + in * ((2.0f * half + kFringe) * mitre), 2.0f * half + kFringe, half, softness,
                     opacity, w, 1.0f, s, dash});
      return;
    }
    const float reach = half + kFringe;
    for (float side : {-1.0f, 1.0f})
      out.push_back(
          {at + normal * (side * reach * mitre), side * reach, half, softness, opacity, w, 0.0f, s, dash});
  }
};

}  // namespace

std::size_t append_stroke_strip(const Stroke& stroke, const StrokeStyle& style,
                                std::vector<StripVertex>& out) {
  const StripPoints points = strip_points(stroke, style);
  const std::vector<glm::vec4>& p = points.p;
  const bool closed = points.closed;
  if (p.size() < 2) return 0;
  const std::size_t n = p.size();
  std::vector<float> arc(n, 0.0f);
  for (std::size_t i = 1; i < n; ++i)
    arc[i] = arc[i - 1] + glm::length(glm::vec2(p[i]) - glm::vec2(p[i - 1]));
  const float total = arc.back();
  // Along the stroke for dashes and textures: its parameter u where it has one, else its arc length.
  const bool has_u = points.u.size() == n;
  const auto along = [&](std::size_t i) { return has_u ? points.u[i] : arc[i]; };
  auto direction = [&](std::size_t a, std::size_t b) {
    return glm::normalize(glm::vec2(p[b]) - glm::vec2(p[a]));
  };

  const std::size_t first = out.size();
  // The strip's normal is the left of the direction in y-up terms, which on a y-down screen is the right:
  // the surface's side is +normal when it lies on the stroke's right (inside = -1).
  const bool one_sided = style.one_sided && stroke.inside != 0;
  const float dash = style.dash_pixels;
  const float inside_sign = stroke.inside < 0 ? 1.0f : -1.0f;
  StripWriter writer{style, points, one_sided, inside_sign, dash, out};
  const auto emit = [&](const glm::vec2& at, const glm::vec2& normal, float mitre, std::size_t i, float taper,
                        float s) { writer.emit(at, normal, mitre, i, taper, s); };
  auto taper_at = [&](float s) {
    if (closed || !(style.taper_pixels > 0.0f)) return 1.0f;
    // Ends where the stroke goes behind something meet the occluder untapered.
    const float from_start = stroke.cut_start ? total : s, from_end = stroke.cut_end ? total : total - s;
    return smoothstep01(std::min(from_start, from_end) / style.taper_pixels);
  };
  auto join = [&](std::size_t i, glm::vec2& normal, float& mitre) {
    const bool has_prev = i > 0 || closed, has_next = i + 1 < n || closed;
    const glm::vec2 d_in = has_prev ? direction(i > 0 ? i - 1 : n - 1, i) : direction(i, i + 1);
    const glm::vec2 d_out = has_next ? direction(i, i + 1 < n ? i + 1 : 0) : d_in;
    glm::vec2 t = d_in + d_out;
    const float len = glm::length(t);
    t = len > 1e-4f ? t / len : d_in;
    normal = perpendicular(t);
    mitre = std::min(kMitreLimit, 1.0f / std::max(glm::dot(normal, perpendicular(d_in)), 1.0f / kMitreLimit));
  };

  glm::vec2 normal;
  float mitre;
  if (!closed) {  // a fringe beyond the first end
    const glm::vec2 d = direction(0, 1);
    emit(glm::vec2(p[0]) - d * kFringe, perpendicular(d), 1.0f, 0, taper_at(0.0f), along(0) - kFringe);
  }
  auto sharp = [&](std::size_t i) {  // a turn at point i sharp enough for a bevel
    if (!closed && (i == 0 || i + 1 == n)) return false;
    return glm::dot(direction(i > 0 ? i - 1 : n - 1, i), direction(i, i + 1 < n ? i + 1 : 0)) < kBevelCosine;
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (sharp(i)) {  // the incoming segment's end, then the outgoing one's start (a closed stroke's first
                     // point: the outgoing only, its incoming end closes the strip)
      if (i > 0)
        emit(glm::vec2(p[i]), perpendicular(direction(i - 1, i)), 1.0f, i, taper_at(arc[i]), along(i));
      emit(glm::vec2(p[i]), perpendicular(direction(i, i + 1 < n ? i + 1 : 0)), 1.0f, i, taper_at(arc[i]),
           along(i));
      continue;
    }
    join(i, normal, mitre);
    emit(glm::vec2(p[i]), normal, mitre, i, taper_at(arc[i]), along(i));
  }
  if (closed) {
    const float closing = along(n - 1) + glm::length(glm::vec2(p[0]) - glm::vec2(p[n - 1]));
    if (sharp(0)) {
      emit(glm::vec2(p[0]), perpendicular(direction(n - 1, 0)), 1.0f, 0, 1.0f, closing);
    } else {
      join(0, normal, mitre);
      emit(glm::vec2(p[0]), normal, mitre, 0, 1.0f, closing);
    }
  } else {
    const glm::vec2 d = direction(n - 2, n - 1);
    emit(glm::vec2(p[n - 1]) + d * kFringe, perpendicular(d), 1.0f, n - 1, taper_at(total),
         along(n - 1) + kFringe);
  }
  return out.size() - first;
}

}  // namespace airbrush
