// StrokeTexture: the pattern a look's strokes are drawn with, as a strip whose x runs along the stroke (one
// period of the pattern, mapped by the stroke's parameter u) and whose y runs across it: coverage 0 (a gap)
// to 1 (the stroke as it is). Built in: dashes, dots, dry brush and airbrush grain, made here; or an image
// strip (white, opaque: the stroke; black or transparent: a gap).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "airbrush/lines/stroke.h"

namespace airbrush {

struct StrokeTexture {
  int width = 0, height = 0;
  std::vector<float> coverage;  ///< width x height, row-major, top row first (y 0: the stroke's left side)

  float at(int x, int y) const { return coverage[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
  /// The stretches along one period where the pattern shows (its columns' mean coverage at least a half), as
  /// fractions [from, to) of the period, in order: what a vector drawing keeps of a stroke.
  std::vector<std::pair<float, float>> runs() const;
};

/// The built-in patterns' names: "dashes", "dots", "dry_brush", "grain".
const std::vector<std::string>& builtin_stroke_textures();

/// Whether `name` is a built-in pattern.
bool is_builtin_stroke_texture(const std::string& name);

/// The texture `spec` names: a built-in pattern, or an image file (PNG, JPEG) read as its luminance times
/// its alpha. Throws Error naming the file for one that cannot be read.
StrokeTexture load_stroke_texture(const std::string& spec);

/// The pieces of `stroke` where `texture`, repeated every `period` pixels of its parameter (Stroke::u, or
/// its arc length without one), shows (StrokeTexture::runs): open strokes whose ends are cut (no taper
/// there), appended to `out`. A texture that shows everywhere gives the stroke itself.
void split_by_texture(const Stroke& stroke, const StrokeTexture& texture, float period,
                      std::vector<Stroke>& out);

}  // namespace airbrush
