// PaletteRequest: a palette asked for by its parts, as `airbrush envmap palette` and Python's
// `envmap.palette` take it (a preset, three colors or stops, a highlight), read into PaletteParams by one
// set of rules for both.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "airbrush/shading/palette.h"

namespace airbrush {

struct PaletteRequest {
  std::optional<std::string> cool, mid, warm;   ///< #rrggbb at t = 0, 0.5 and 1, all three or none
  std::optional<std::vector<ColorStop>> stops;  ///< read by the front end from its own spelling
  std::optional<std::string> preset;            ///< "monk-1" .. "monk-10"
  std::optional<std::string> highlight;         ///< #rrggbb, or "none"
  std::optional<float> shininess;               ///< 1..10000, with a highlight
};

/// The palette `request` asks for: the preset, then the three colors or the stops over it, then the
/// highlight's color and shininess. Throws Error::in_field naming the key ("cool", "stops", "shininess") for
/// colors with stops, an incomplete trio, nothing to make a palette from, or a bad value.
PaletteParams palette_of(const PaletteRequest& request);

}  // namespace airbrush
