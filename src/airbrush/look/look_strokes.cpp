#include "airbrush/look/look_strokes.h"

#include <algorithm>

namespace airbrush {

std::pair<const LineStyle&, const LineStyle&> stroke_line_styles(const DrawStyle& draw, StrokeKind k) {
  auto one = [](const LineStyle& s) { return std::pair<const LineStyle&, const LineStyle&>(s, s); };
  switch (k) {
    case StrokeKind::contour:
    case StrokeKind::silhouette:
      return {draw.line(LineKind::contour_cool), draw.line(LineKind::contour_warm)};
    case StrokeKind::boundary:
      return one(draw.line(LineKind::boundary));
    case StrokeKind::nonmanifold:
      return one(draw.line(LineKind::nonmanifold));
    case StrokeKind::ridge:
      return one(draw.line(LineKind::ridge));
    case StrokeKind::valley:
      return one(draw.line(LineKind::valley));
    case StrokeKind::suggestive:
      return one(draw.strokes.suggestive);
    case StrokeKind::curvature_ridge:
      return one(draw.strokes.curvature_ridge);
    case StrokeKind::curvature_valley:
      return one(draw.strokes.curvature_valley);
    case StrokeKind::intersection:
      return one(draw.strokes.intersection);
    case StrokeKind::part_boundary:
      return one(draw.strokes.part_boundary);
  }
  return one(draw.line(LineKind::boundary));
}

bool line_style_drawn(const LineStyle& s) {
  return s.enabled && s.opacity > 0.0f && s.width > 0.0f;
}

bool look_draws_kind(const DrawStyle& draw, StrokeKind k) {
  const auto [cool, warm] = stroke_line_styles(draw, k);
  if (!line_style_drawn(cool) && !line_style_drawn(warm)) return false;
  if (k == StrokeKind::contour) return draw.strokes.smooth_contours;
  if (k == StrokeKind::silhouette) return !draw.strokes.smooth_contours;
  return true;
}

StrokeSettings stroke_settings(const DrawStyle& draw) {
  const StrokeLook& sl = draw.strokes;
  StrokeSettings settings;
  for (std::size_t k = 0; k < kStrokeKindCount; ++k)
    settings.kinds[k] = look_draws_kind(draw, static_cast<StrokeKind>(k));
  settings.crease_degrees = draw.crease_degrees;
  settings.crease_low_degrees = std::min(sl.crease_low_degrees, draw.crease_degrees);
  settings.min_length_pixels = sl.min_length_pixels;
  settings.min_loop_pixels = sl.min_loop_pixels;
  settings.suggestive_threshold = sl.suggestive_threshold;
  settings.curvature_threshold = sl.curvature_threshold;
  settings.curvature_low_threshold = std::min(sl.curvature_low_threshold, sl.curvature_threshold);
  settings.warm_blend = sl.warm_blend;
  settings.keep_hidden = sl.hidden_opacity > 0.0f;
  settings.self_intersections = sl.self_intersections;
  return settings;
}

StrokeStyle stroke_style(const DrawStyle& draw, StrokeKind k, float depth_reference) {
  const StrokeLook& sl = draw.strokes;
  const auto [cool, warm] = stroke_line_styles(draw, k);
  StrokeStyle style;
  style.cool_width = cool.width, style.warm_width = warm.width;
  style.cool_opacity = line_style_drawn(cool) ? cool.opacity : 0.0f;
  style.warm_opacity = line_style_drawn(warm) ? warm.opacity : 0.0f;
  style.cool_softness = cool.softness, style.warm_softness = warm.softness;
  style.taper_pixels = sl.taper_pixels;
  style.width_by_depth = sl.width_by_depth;
  style.width_by_curvature = sl.width_by_curvature;
  style.one_sided = sl.one_sided_contours && (k == StrokeKind::contour || k == StrokeKind::silhouette);
  style.depth_reference = depth_reference;
  return style;
}

}  // namespace airbrush
