// look_strokes: what a look's DrawStyle says about its strokes, in the terms the stroke code takes. Which
// kinds to find and with which thresholds (StrokeSettings), the order they are drawn in, and the style each
// kind is drawn with (StrokeStyle). The raster renderer and the vector exporters both read it, so a drawing
// and a picture of the same look agree.
#pragma once

#include <array>
#include <utility>

#include "airbrush/lines/stroke_strips.h"
#include "airbrush/lines/view_strokes.h"
#include "airbrush/look/draw_style.h"

namespace airbrush {

/// The order in which stroke kinds are drawn: valleys first (cool), then ridges (warm), suggestive
/// contours, contours and silhouettes, where parts cross and meet, boundaries and non-manifold edges.
inline constexpr std::array<StrokeKind, kStrokeKindCount> kStrokeDrawOrder = {
    StrokeKind::valley,          StrokeKind::curvature_valley, StrokeKind::ridge,
    StrokeKind::curvature_ridge, StrokeKind::suggestive,       StrokeKind::contour,
    StrokeKind::silhouette,      StrokeKind::intersection,     StrokeKind::part_boundary,
    StrokeKind::boundary,        StrokeKind::nonmanifold};

/// Whether `order` lists every kind exactly once.
constexpr bool lists_each_kind_once(const std::array<StrokeKind, kStrokeKindCount>& order) {
  std::array<int, kStrokeKindCount> seen{};
  for (StrokeKind k : order) {
    const auto i = static_cast<std::size_t>(k);
    if (i >= kStrokeKindCount || seen[i]++ > 0) return false;
  }
  return true;
}
static_assert(lists_each_kind_once(kStrokeDrawOrder), "kStrokeDrawOrder must draw every stroke kind once");

/// The line styles a stroke of kind `k` blends between by its warm weight: (cool, warm). The same style
/// twice for the kinds that have one.
std::pair<const LineStyle&, const LineStyle&> stroke_line_styles(const DrawStyle& draw, StrokeKind k);

/// Whether `style` draws anything: enabled, with a positive opacity and width.
bool line_style_drawn(const LineStyle& style);

/// Whether the look draws strokes of kind `k`: one of its styles is drawn, and for the contour kinds the
/// look's choice of smooth contours or polygonal silhouettes names it.
bool look_draws_kind(const DrawStyle& draw, StrokeKind k);

/// The stroke settings of `draw`: the kinds it draws, its crease and curvature thresholds with their
/// hysteresis (each low threshold capped at its high one), the minimum length and the warm blend. Hidden
/// parts are kept when the look draws them.
StrokeSettings stroke_settings(const DrawStyle& draw);

/// The style of kind `k` under `draw`: the widths, opacities (0 for a style not drawn) and softness of its
/// cool and warm styles, the taper, width by depth (relative to `depth_reference`, an eye-space depth) and
/// by curvature, and the one-sided profile for contour kinds when the look asks for it.
StrokeStyle stroke_style(const DrawStyle& draw, StrokeKind k, float depth_reference);

}  // namespace airbrush
