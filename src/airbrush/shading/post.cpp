#include "airbrush/shading/post.h"
#include "airbrush/core/error.h"
#include "airbrush/core/parallel.h"
#include "airbrush/shading/palette.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "airbrush/image/color.h"
#include "airbrush/shading/blur_on_sphere.h"

namespace airbrush {
namespace {

float smoothstep(float e0, float e1, float x) {
  if (e1 <= e0) return x < e0 ? 0.0f : 1.0f;
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// Applies fn(layer, normal, color) -> color to every disk texel of every layer, then refreshes the outside
// padding.
template <class Fn>
void map_layer_texels(SphereMap& map, Fn&& fn) {
  const DiskLayout& d = disk_layout(map.size(), map.parameterization);
  for (std::size_t layer = 0; layer < map.layer_count(); ++layer) {
    Image& image = map.layer(layer);
    parallel_for(std::size_t{0}, d.inside.size(), [&](std::size_t i) {
      glm::vec4& c = image.pixels[d.inside[i]];
      c = glm::vec4(fn(layer, d.normal[i], glm::vec3(c)), c.w);
    });
  }
  finish_disk(map);
}

// The same for the first layer alone.
template <class Fn>
void map_texels(SphereMap& map, Fn&& fn) {
  SphereMap first{std::move(map.image), map.parameterization};
  map_layer_texels(first, std::forward<Fn>(fn));
  map.image = std::move(first.image);
}

}  // namespace

RimParams rim_preset(const std::string& name, const std::string& where) {
  RimParams rim;
  if (name == "strong")
    rim.strength = 0.8f, rim.width_degrees = 30.0f;
  else if (name != "soft")
    throw Error(where, "expected none, soft or strong, got '" + name + "'");
  return rim;
}

glm::vec3 recolor_target(const std::string& text, const std::string& where) {
  return text.rfind("monk-", 0) == 0 ? preset_palette(text, where).stops[1].color
                                     : parse_hex_color(text, where);
}

void add_rim(SphereMap& map, const RimParams& rim, const glm::vec3& light) {
  const glm::vec2 lxy(light.x, light.y);
  const float lxy_len = glm::length(lxy);
  const float inner = rim.width_degrees * (1.0f - std::clamp(rim.softness, 0.0f, 1.0f));
  // A two-layer map's rim is in its diffuse layer (tinted with it) and its specular fades under the rim; an
  // RGBK map's four layers all move to the rim color, so that any color's mix does.
  const bool specular_fades = map.layers() == MapLayers::diffuse_specular;
  map_layer_texels(map, [&](std::size_t layer, const glm::vec3& n, const glm::vec3& c) {
    const float from_silhouette = std::asin(std::clamp(n.z, 0.0f, 1.0f)) * 180.0f / std::numbers::pi_v<float>;
    const float band = 1.0f - smoothstep(inner, rim.width_degrees, from_silhouette);
    const float nxy = std::sqrt((n.x) * (n.x) + (n.y) * (n.y));
    const float side =
        (lxy_len > 1e-6f && nxy > 1e-6f) ? glm::dot(glm::vec2(n.x, n.y) / nxy, lxy / lxy_len) : 0.0f;
    const glm::vec3 tint = glm::mix(rim.cool, rim.warm, smoothstep(-0.4f, 0.4f, side));
    const float k = std::clamp(rim.strength, 0.0f, 1.0f) * band;
    return layer > 0 && specular_fades ? c * (1.0f - k) : glm::mix(c, tint, k);
  });
}

void rotate_about_view(SphereMap& map, float degrees) {
  const SphereMap source = map;
  const float a = -degrees * std::numbers::pi_v<float> / 180.0f;
  const float ca = std::cos(a), sa = std::sin(a);
  map_layer_texels(map, [&](std::size_t layer, const glm::vec3& n, const glm::vec3&) {
    const glm::vec3 turned(ca * n.x - sa * n.y, sa * n.x + ca * n.y, n.z);
    return glm::vec3(source.layer(layer).sample_uv(to_uv(source.parameterization, turned)));
  });
}

glm::vec3 mean_color(const SphereMap& map) {
  const DiskLayout& d = disk_layout(map.size(), map.parameterization);
  glm::dvec3 sum(0.0);
  double wsum = 0.0;
  for (std::size_t i = 0; i < d.inside.size(); ++i) {
    const glm::vec4 c = map.image.pixels[d.inside[i]];
    const double w = d.solid_angle[i] * c.w;
    sum += w * glm::dvec3(glm::vec3(c));
    wsum += w;
  }
  return wsum > 0 ? glm::vec3(sum / wsum) : glm::vec3(0.0f);
}

glm::vec3 recolored_oklab(glm::vec3 lab, const glm::vec3& mean, const glm::vec3& goal) {
  // Lightness: darker, scaled toward black; lighter, its distance from white scaled (so highlights do not
  // clip). Either way affine, so the map's lightness structure stays.
  const bool darker = goal.x <= mean.x;
  const float scale = darker ? (mean.x > 1e-4f ? goal.x / mean.x : 1.0f)
                             : (mean.x < 1.0f - 1e-4f ? (1.0f - goal.x) / (1.0f - mean.x) : 1.0f);
  const float l = std::clamp(darker ? lab.x * scale : 1.0f - (1.0f - lab.x) * scale, 0.0f, 1.0f);
  // Chroma goes with lightness: the target's at the texel's new lightness, plus the texel's own offset scaled
  // as its lightness is (a darker tint darkens a map without pushing its shadows out of gamut).
  const float goal_share = goal.x > 1e-4f ? l / goal.x : 1.0f;
  const float offset_scale = darker ? scale : 1.0f;
  return {l, (lab.y - mean.y) * offset_scale + goal.y * goal_share,
          (lab.z - mean.z) * offset_scale + goal.z * goal_share};
}

void recolor(SphereMap& map, const glm::vec3& target) {
  const glm::vec3 mean = linear_to_oklab(mean_color(map));
  const glm::vec3 goal = linear_to_oklab(target);
  map_texels(map, [&](std::size_t, const glm::vec3&, const glm::vec3& c) {
    return oklch_to_linear_in_gamut(
        oklab_to_oklch(recolored_oklab(linear_to_oklab(glm::max(c, glm::vec3(0.0f))), mean, goal)));
  });
}

void apply_post(SphereMap& map, const PostParams& post, const glm::vec3& light) {
  if (post.recolor && map.layers() == MapLayers::rgbk)
    throw Error("recolor", "an RGBK map takes a color, not a recolor (set \"color\")");
  if (post.recolor) recolor(map, *post.recolor);
  if (post.rotate_degrees != 0.0f) rotate_about_view(map, post.rotate_degrees);
  if (post.rim) add_rim(map, *post.rim, light);
  if (post.blur_degrees > 0.0f)
    for (std::size_t layer = 0; layer < map.layer_count(); ++layer) {
      SphereMap one{std::move(map.layer(layer)), map.parameterization};
      blur_on_sphere(one, post.blur_degrees);
      map.layer(layer) = std::move(one.image);
    }
}

}  // namespace airbrush
