#include "airbrush/shading/palette_request.h"

#include <cmath>

#include "airbrush/core/error.h"
#include "airbrush/image/color.h"

namespace airbrush {

PaletteParams palette_of(const PaletteRequest& r) {
  PaletteParams p;
  if (r.preset)
    p = parse_field("preset", [&](const std::string& key) { return preset_palette(*r.preset, key); });
  const bool three = r.cool || r.mid || r.warm;
  if (three && r.stops) throw Error::in_field("stops", "give either cool, mid and warm or stops, not both");
  const auto color = [](const std::string& hex, const std::string& key) {
    return parse_field(key, [&](const std::string& k) { return parse_hex_color(hex, k); });
  };
  if (three) {
    if (!r.cool || !r.mid || !r.warm)
      throw Error::in_field(!r.cool ? "cool" : !r.mid ? "mid" : "warm", "cool, mid and warm go together");
    p.stops = {{color(*r.cool, "cool"), 0.0f}, {color(*r.mid, "mid"), 0.5f}, {color(*r.warm, "warm"), 1.0f}};
  } else if (r.stops) {
    p.stops = *r.stops;
  } else if (!r.preset) {
    throw Error::in_field("preset", "give cool, mid and warm, stops or a preset");
  }
  if (r.highlight && *r.highlight == "none") {
    p.highlight.reset();
  } else if (r.highlight) {
    Highlight h = p.highlight.value_or(Highlight{});
    h.color = color(*r.highlight, "highlight");
    p.highlight = h;
  }
  if (r.shininess) {
    if (!p.highlight) throw Error::in_field("shininess", "needs a highlight");
    if (!std::isfinite(*r.shininess)) throw Error::in_field("shininess", "expected a finite number");
    if (!(*r.shininess >= 1.0f && *r.shininess <= 10000.0f))
      throw Error::in_field("shininess", "must be from 1 to 10000");
    p.highlight->shininess = *r.shininess;
  }
  return p;
}

}  // namespace airbrush
