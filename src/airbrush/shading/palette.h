// Palette source: a multi-color Gooch cool-to-warm model, and the Monk Skin Tone presets.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "airbrush/shading/sphere_map.h"

namespace airbrush {

struct ColorStop {
  glm::vec3 color;  ///< linear RGB
  float t = 0.0f;   ///< position on t = (1 + l.n) / 2: 0 faces away from the light, 1 faces it

  bool operator==(const ColorStop&) const = default;
};

struct Highlight {
  glm::vec3 color{1.0f};  ///< linear RGB
  float shininess = 40.0f;
  float strength = 0.6f;  ///< 0..1: how far the peak moves towards the highlight color

  bool operator==(const Highlight&) const = default;
};

struct PaletteParams {
  /// At least two stops with increasing t in [0, 1]; colors between stops interpolate in linear light and the
  /// ends extend flat.
  std::vector<ColorStop> stops;
  std::optional<Highlight> highlight;

  bool operator==(const PaletteParams&) const = default;
};

/// The palette's color for eye-space normal `n` under the key light `light` (towards it, eye space, unit):
/// the stops at t = (1 + l.n) / 2, then a Blinn highlight for a viewer on +z blended in by
/// pow(max(n.h, 0), shininess) * strength.
glm::vec3 palette_color(const PaletteParams& palette, const glm::vec3& light, const glm::vec3& n);

/// A map of the palette lit by `light` (towards the key light, eye space; normalised here): one layer, or
/// two (MapLayers::diffuse_specular: the stops with the highlight's share taken out, and the highlight; the
/// sum is the one-layer map). Throws Error naming `where` for fewer than two stops, stops out of order or a
/// zero light.
SphereMap from_palette(const PaletteParams& palette, const glm::vec3& light, int size, Parameterization p,
                       const std::string& where = "palette", MapLayers layers = MapLayers::one);

/// The ten Monk Skin Tone swatches, monk-1 (lightest) to monk-10, as sRGB hex.
const std::vector<std::string>& monk_swatches();

/// The palette a base skin tone yields, by a rule in OKLCH (see palette.cpp): a cool shadow stop, the base
/// as the mid stop, a warm lit stop and a highlight.
PaletteParams skin_palette(const glm::vec3& base_linear);

/// The palette of preset `name` ("monk-1" .. "monk-10"); throws Error naming `where` otherwise.
PaletteParams preset_palette(const std::string& name, const std::string& where);

}  // namespace airbrush
