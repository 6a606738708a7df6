// SurfaceColor: the color a look or a part gives its surface, and how a map's layers take it.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "airbrush/shading/palette.h"
#include "airbrush/shading/sphere_map.h"

namespace airbrush {

/// A look's or a part rule's "color". none draws the map as it is (a two-layer map as diffuse + specular, an
/// RGBK map with white). constant and gradient are applied to the map when it is built; vertex and texture
/// come from the mesh and are applied per pixel by the renderer, by the same rules (colored_map).
struct SurfaceColor {
  enum class Source { none, constant, gradient, vertex, texture };
  Source source = Source::none;
  glm::vec3 color{1.0f};         ///< constant: linear RGB
  std::vector<ColorStop> stops;  ///< gradient: colors over the map's lightness, t 0 (darkest) .. 1 (lightest)

  /// Whether the color varies over the surface (it comes from the mesh).
  bool per_pixel() const { return source == Source::vertex || source == Source::texture; }
  bool operator==(const SurfaceColor&) const = default;
};

/// Reads "#rrggbb", "monk-1" .. "monk-10" (the swatch), "vertex" or "texture"; throws Error naming `where`.
SurfaceColor parse_surface_color(const std::string& text, const std::string& where);
/// What parse_surface_color reads back ("" for none; a gradient has no text form).
std::string surface_color_text(const SurfaceColor& color);

/// The gradient's color at t (linear light between stops, flat beyond the ends).
glm::vec3 gradient_color(const std::vector<ColorStop>& stops, float t);

/// The map as one layer with `color` applied (per-pixel sources: with white):
/// - one layer: moved to the color in OKLab, its lightness scaled and its hue and chroma offsets kept
///   (recolor in post.h), so the map's value structure stays; white (none) leaves it as it is;
/// - diffuse and specular: diffuse * color + specular, in linear light (the highlight keeps its color);
/// - RGBK: r*R + g*G + b*B + (1 - r - g - b)*K.
/// A gradient gives each texel the color at its lightness in the map drawn white (0 darkest, 1 lightest).
SphereMap colored_map(const SphereMap& map, const SurfaceColor& color);

}  // namespace airbrush
