// stroke_strips: a stroke as one continuous triangle strip in screen space, with the width, opacity and
// warm weight it has at each point (tapered towards open ends), ready to draw with a soft profile. One strip
// per stroke, so segments never overlap end to end and leave no darker knots.
#pragma once

#include <vector>

#include <glm/vec2.hpp>

#include "airbrush/lines/stroke.h"

namespace airbrush {

/// The line style at the cool (warm weight 0) and warm (1) ends; a point blends them by its warm weight.
struct StrokeStyle {
  float cool_width = 2.0f, warm_width = 2.0f;      ///< pixels
  float cool_opacity = 0.8f, warm_opacity = 0.8f;  ///< 0..1 at the centre
  float cool_softness = 0.6f, warm_softness = 0.6f;
  /// Width and opacity ramp up from each end of an open stroke over this many pixels: the opacity from 0,
  /// the width from a quarter (not at ends where the stroke goes behind something). 0: no taper.
  float taper_pixels = 0.0f;
  /// Width by depth: each point's width times (depth_reference / its depth) ^ width_by_depth (clamped to
  /// 1/4 .. 4), so nearer strokes are wider. 0: off.
  float width_by_depth = 0.0f;
  /// One-sided (the paper's Fig. 1b): the stroke's darkest edge on the line itself, fading over its width
  /// towards the side the surface lies on (Stroke::inside); strokes whose side is unknown stay centred.
  bool one_sided = false;
  float depth_reference = 1.0f;  ///< eye-space depth, mesh units (the renderer: the framed centre's)
  /// Width by curvature: thinner where the stroke turns tightly on screen, by 1 / (1 + width_by_curvature *
  /// 10 px * curvature) (at least a quarter). 0: off.
  float width_by_curvature = 0.0f;
  /// Dashes: on for 60% of each period of this many pixels along the stroke (0: a solid stroke; negative:
  /// solid, and passed by the look's stroke texture, as hidden lines are).
  float dash_pixels = 0.0f;
};

/// One strip vertex. A centred fragment's coverage is opacity * (1 - smoothstep(h (1 - softness) - 0.5,
/// h + 0.5, |across|)) for the interpolated half width h; a one-sided one's falls from the line (across 0)
/// over 2h towards positive across, with a pixel of antialiasing on the other side.
struct StripVertex {
  glm::vec2 position;  ///< pixels, y down
  float across;        ///< signed distance from the centre line, pixels
  float half_width;
  float softness;
  float opacity;
  float warm;
  float one_sided = 0.0f;  ///< 1 for the one-sided profile
  float arc = 0.0f;  ///< along the stroke: its parameter u where it has one, else pixels from its first point
  float dash = 0.0f;  ///< the dash period in pixels (StrokeStyle::dash_pixels), 0 for solid
};

/// Appends the strip of `stroke` (a pair of vertices per point, two at a turn sharper than 120 degrees, and
/// for an open stroke one more pair a pixel beyond each end; a closed stroke repeats its first pair at the
/// end) to `out`; returns the number of vertices appended (0 for a stroke of fewer than two distinct points).
/// Points within 0.3 px of the previous one are skipped. Joins are mitred, the mitre limited to three half
/// widths, and bevelled at sharper turns.
std::size_t append_stroke_strip(const Stroke& stroke, const StrokeStyle& style,
                                std::vector<StripVertex>& out);

}  // namespace airbrush
