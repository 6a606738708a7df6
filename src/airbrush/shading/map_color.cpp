#include "airbrush/shading/map_color.h"

#include <algorithm>

#include "airbrush/core/error.h"
#include "airbrush/core/parallel.h"
#include "airbrush/image/color.h"
#include "airbrush/shading/post.h"

namespace airbrush {
namespace {

// The map drawn with color c at texel i (two-layer and RGBK maps; a one-layer map is recolored instead).
glm::vec3 layered_color(const SphereMap& map, std::size_t i, const glm::vec3& c) {
  const glm::vec3 first(map.image.pixels[i]);
  if (map.layers() == MapLayers::diffuse_specular)
    return first * c + glm::vec3(map.extra_layers[0].pixels[i]);
  glm::vec3 out = first * (1.0f - c.r - c.g - c.b);
  for (int k = 0; k < 3; ++k) out += c[k] * glm::vec3(map.extra_layers[k].pixels[i]);
  return out;
}

// Each disk texel's lightness in the map drawn white, from 0 (its darkest) to 1 (its lightest).
std::vector<float> relative_lightness(const SphereMap& white) {
  const DiskLayout& d = disk_layout(white.size(), white.parameterization);
  std::vector<float> l(d.inside.size());
  parallel_for(std::size_t{0}, l.size(), [&](std::size_t i) {
    l[i] = linear_to_oklab(glm::max(glm::vec3(white.image.pixels[d.inside[i]]), glm::vec3(0.0f))).x;
  });
  const auto [lo, hi] = std::minmax_element(l.begin(), l.end());
  const float low = l.empty() ? 0.0f : *lo, span = l.empty() ? 0.0f : *hi - *lo;
  for (float& v : l) v = span > 1e-6f ? (v - low) / span : 0.5f;
  return l;
}

// A one-layer map recolored texel by texel to the gradient's color at its lightness: lightness scaled so its
// mean is the gradient's mean lightness over the map, hue and chroma offsets from the map's mean kept.
void recolor_by_gradient(SphereMap& map, const std::vector<ColorStop>& stops) {
  const DiskLayout& d = disk_layout(map.size(), map.parameterization);
  const std::vector<float> t = relative_lightness(map);
  const glm::vec3 mean = linear_to_oklab(mean_color(map));
  double goal_l = 0.0, weight = 0.0;
  std::vector<glm::vec3> goal(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    goal[i] = linear_to_oklab(gradient_color(stops, t[i]));
    goal_l += d.solid_angle[i] * goal[i].x;
    weight += d.solid_angle[i];
  }
  // One lightness rule for the whole map (the gradient's mean lightness), each texel's own hue and chroma.
  const float mean_goal_l = weight > 0.0 ? float(goal_l / weight) : mean.x;
  parallel_for(std::size_t{0}, t.size(), [&](std::size_t i) {
    glm::vec4& px = map.image.pixels[d.inside[i]];
    const glm::vec3 lab =
        recolored_oklab(linear_to_oklab(glm::max(glm::vec3(px), glm::vec3(0.0f))), mean,
                        glm::vec3(mean_goal_l, goal[i].y * mean_goal_l / std::max(goal[i].x, 1e-4f),
                                  goal[i].z * mean_goal_l / std::max(goal[i].x, 1e-4f)));
    px = glm::vec4(oklch_to_linear_in_gamut(oklab_to_oklch(lab)), px.w);
  });
  finish_disk(map);
}

}  // namespace

SurfaceColor parse_surface_color(const std::string& text, const std::string& where) {
  SurfaceColor c;
  if (text == "vertex") {
    c.source = SurfaceColor::Source::vertex;
  } else if (text == "texture") {
    c.source = SurfaceColor::Source::texture;
  } else if (text.rfind("monk-", 0) == 0 || text.rfind('#', 0) == 0) {
    c.source = SurfaceColor::Source::constant;
    c.color = recolor_target(text, where);
  } else {
    throw Error(where, "expected \"#rrggbb\", \"monk-1\" .. \"monk-10\", \"vertex\" or \"texture\", got '" +
                           text + "'");
  }
  return c;
}

std::string surface_color_text(const SurfaceColor& color) {
  switch (color.source) {
    case SurfaceColor::Source::constant:
      return to_hex_color(color.color);
    case SurfaceColor::Source::vertex:
      return "vertex";
    case SurfaceColor::Source::texture:
      return "texture";
    default:
      return "";
  }
}

glm::vec3 gradient_color(const std::vector<ColorStop>& stops, float t) {
  if (stops.empty()) return glm::vec3(1.0f);
  if (t <= stops.front().t) return stops.front().color;
  for (std::size_t k = 1; k < stops.size(); ++k)
    if (t <= stops[k].t) {
      const float span = stops[k].t - stops[k - 1].t;
      return glm::mix(stops[k - 1].color, stops[k].color, span > 0.0f ? (t - stops[k - 1].t) / span : 1.0f);
    }
  return stops.back().color;
}

SphereMap colored_map(const SphereMap& map, const SurfaceColor& color) {
  using Source = SurfaceColor::Source;
  const bool constant = color.source == Source::constant;
  const bool gradient = color.source == Source::gradient && !color.stops.empty();
  if (map.layers() == MapLayers::one) {
    SphereMap out = map;
    if (constant) recolor(out, color.color);
    if (gradient) recolor_by_gradient(out, color.stops);
    return out;
  }
  SphereMap out{map.image, map.parameterization};
  const DiskLayout& d = disk_layout(map.size(), map.parameterization);
  const glm::vec3 c = constant ? color.color : glm::vec3(1.0f);
  std::vector<float> t;
  if (gradient) {
    SphereMap white{map.image, map.parameterization};
    parallel_for(std::size_t{0}, d.inside.size(), [&](std::size_t i) {
      white.image.pixels[d.inside[i]] = glm::vec4(layered_color(map, d.inside[i], glm::vec3(1.0f)), 1.0f);
    });
    t = relative_lightness(white);
  }
  parallel_for(std::size_t{0}, d.inside.size(), [&](std::size_t i) {
    const std::uint32_t at = d.inside[i];
    const glm::vec3 here = gradient ? gradient_color(color.stops, t[i]) : c;
    out.image.pixels[at] = glm::vec4(layered_color(map, at, here), out.image.pixels[at].w);
  });
  finish_disk(out);
  return out;
}

}  // namespace airbrush
