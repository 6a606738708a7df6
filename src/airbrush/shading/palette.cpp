#include "airbrush/shading/palette.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "airbrush/core/error.h"
#include "airbrush/image/color.h"

namespace airbrush {

namespace {

// The stops' color at normal n, and the highlight's blend weight there (0 without one).
glm::vec3 stops_color(const PaletteParams& palette, const glm::vec3& l, const glm::vec3& n) {
  const float t = 0.5f * (1.0f + glm::dot(l, n));
  const auto& stops = palette.stops;
  glm::vec3 c = stops.front().color;
  if (t >= stops.back().t) {
    c = stops.back().color;
  } else if (t > stops.front().t) {
    for (std::size_t i = 1; i < stops.size(); ++i)
      if (t <= stops[i].t) {
        const float span = stops[i].t - stops[i - 1].t;
        const float s = span > 0 ? (t - stops[i - 1].t) / span : 1.0f;
        c = glm::mix(stops[i - 1].color, stops[i].color, s);
        break;
      }
  }
  return c;
}

float highlight_weight(const PaletteParams& palette, const glm::vec3& l, const glm::vec3& n) {
  if (!palette.highlight) return 0.0f;
  const glm::vec3 h = glm::normalize(l + glm::vec3(0, 0, 1));
  const float spec = std::pow(std::max(glm::dot(n, h), 0.0f), palette.highlight->shininess);
  return std::clamp(spec * palette.highlight->strength, 0.0f, 1.0f);
}

}  // namespace

glm::vec3 palette_color(const PaletteParams& palette, const glm::vec3& l, const glm::vec3& n) {
  const glm::vec3 c = stops_color(palette, l, n);
  return palette.highlight ? glm::mix(c, palette.highlight->color, highlight_weight(palette, l, n)) : c;
}

SphereMap from_palette(const PaletteParams& palette, const glm::vec3& light, int size, Parameterization p,
                       const std::string& where, MapLayers layers) {
  if (palette.stops.size() < 2) throw Error(where, "a palette needs at least two color stops");
  for (std::size_t i = 0; i < palette.stops.size(); ++i) {
    const float t = palette.stops[i].t;
    if (!(t >= 0.0f && t <= 1.0f)) throw Error(where, "stop positions must lie in [0, 1]");
    if (i > 0 && t < palette.stops[i - 1].t) throw Error(where, "stop positions must increase");
  }
  if (!(glm::length(light) > 0.0f)) throw Error(where, "the light direction must not be zero");
  const glm::vec3 l = glm::normalize(light);
  if (layers == MapLayers::one)
    return make_sphere_map(size, p, [&](const glm::vec3& n) { return palette_color(palette, l, n); });
  if (layers != MapLayers::diffuse_specular)
    throw Error(where, "a palette makes a one- or two-layer map", Error::Kind::internal);
  // mix(stops, highlight, w) = stops * (1 - w) + highlight * w: the two terms are the two layers.
  SphereMap map = make_sphere_map(size, p, [&](const glm::vec3& n) {
    return stops_color(palette, l, n) * (1.0f - highlight_weight(palette, l, n));
  });
  const glm::vec3 hl = palette.highlight ? palette.highlight->color : glm::vec3(0.0f);
  map.extra_layers.push_back(make_sphere_map(size, p, [&](const glm::vec3& n) {
                               return hl * highlight_weight(palette, l, n);
                             }).image);
  return map;
}

const std::vector<std::string>& monk_swatches() {
  static const std::vector<std::string> swatches = {"#f6ede4", "#f3e7db", "#f7ead0", "#eadaba", "#d7bd96",
                                                    "#a07e56", "#825c43", "#604134", "#3a312a", "#292420"};
  return swatches;
}

// The skin rule, in OKLCH (L lightness 0..1, C chroma, h hue in degrees), from a base tone (L0, C0, h0):
//   cool  = (0.58 L0, 0.80 C0 + 0.02, h0 - 38)   shadow side: darker, less saturated, hue turned to
//   rose/violet mid   = the base tone itself warm  = (L0 + 0.35 (1 - L0) * 0.25, 1.15 C0 + 0.015, h0 + 8) lit
//   side: a little lighter, warmer, richer light = (L0 + 0.55 (1 - L0), 0.35 C0, h0 + 15)  the highlight:
//   towards a warm white
// Stops sit at t = 0.15 (cool: the darkest t a front light reaches), 0.55 (mid) and 0.95 (warm); the
// highlight has shininess 30 and strength 0.45. Each color is brought into the sRGB gamut by lowering its
// chroma. The cool hue turns away from orange because painters shade skin with complementary, cooler color
// rather than with black (Gooch et al. 1998).
PaletteParams skin_palette(const glm::vec3& base_linear) {
  const glm::vec3 lch = oklab_to_oklch(linear_to_oklab(base_linear));
  const float L = lch.x, C = lch.y, h = lch.z;
  PaletteParams p;
  const glm::vec3 cool = oklch_to_linear_in_gamut({0.58f * L, 0.80f * C + 0.02f, h - 38.0f});
  const glm::vec3 warm =
      oklch_to_linear_in_gamut({L + 0.35f * (1.0f - L) * 0.25f, 1.15f * C + 0.015f, h + 8.0f});
  const glm::vec3 light = oklch_to_linear_in_gamut({L + 0.55f * (1.0f - L), 0.35f * C, h + 15.0f});
  p.stops = {{cool, 0.15f}, {base_linear, 0.55f}, {warm, 0.95f}};
  p.highlight = Highlight{light, 30.0f, 0.45f};
  return p;
}

PaletteParams preset_palette(const std::string& name, const std::string& where) {
  if (name.rfind("monk-", 0) == 0) {
    const std::string digits = name.substr(5);
    if (!digits.empty() && digits.size() <= 2 &&
        digits.find_first_not_of("0123456789") == std::string::npos) {
      const int i = std::stoi(digits);
      if (i >= 1 && i <= 10) return skin_palette(parse_hex_color(monk_swatches()[i - 1], where));
    }
  }
  throw Error(where, "unknown preset '" + name + "' (use monk-1 .. monk-10)");
}

}  // namespace airbrush
