// Post-processing of a map from any source: a baked warm/cool rim, rotation about the view axis, and
// recoloring to another skin tone. (The blur on the sphere is in blur_on_sphere.h.)
#pragma once

#include <string>

#include <optional>

#include <glm/vec3.hpp>

#include "airbrush/shading/sphere_map.h"

namespace airbrush {

struct RimParams {
  float width_degrees = 22.0f;  ///< angular width of the band, measured in from the silhouette
  float softness = 0.8f;  ///< 0: a hard edge at the band's inner side .. 1: a ramp across the whole band
  float strength = 0.5f;  ///< how far the silhouette itself moves towards the rim color, 0..1
  glm::vec3 warm{0.30f, 0.12f, 0.05f};  ///< linear; the rim on the side facing the light
  glm::vec3 cool{0.10f, 0.06f, 0.16f};  ///< linear; the rim on the side away from it

  bool operator==(const RimParams&) const = default;
};

/// The rim presets of the CLI's --rim and the Python envmap functions: "soft" (the defaults above) or
/// "strong" (strength 0.8 over 30 degrees). Throws Error naming `where` for another name.
RimParams rim_preset(const std::string& name, const std::string& where);

/// A recolor target: "#rrggbb", or "monk-1" .. "monk-10" (that Monk swatch's mid tone). Throws Error naming
/// `where`.
glm::vec3 recolor_target(const std::string& text, const std::string& where);

/// Darkens the map towards its rim, blending from the cool color (away from the key light `light`, eye
/// space) to the warm one (towards it), by mix(color, rim, strength * band(angle from the silhouette)).
void add_rim(SphereMap& map, const RimParams& rim, const glm::vec3& light);

/// Turns the shading about the view axis by `degrees` (counter-clockwise as seen), to follow a light that
/// moved around the viewer.
void rotate_about_view(SphereMap& map, float degrees);

/// Moves the map's tone to `target` (linear RGB) and keeps its shading structure. In OKLab, with (Lm, am, bm)
/// the map's mean over the sphere (by solid angle) and (Lt, at, bt) the target: lightness moved affinely so
/// its mean goes to Lt (toward a darker target L' = s L with s = Lt / Lm; toward a lighter one 1 - L' = s (1
/// - L) with s = (1 - Lt) / (1 - Lm), so highlights do not clip), and (a', b') = (at, bt) L' / Lt (the
/// target's chroma at the texel's lightness) plus the texel's own offset (a - am, b - bm), scaled by s when
/// darker; results are brought into gamut by lowering chroma.
void recolor(SphereMap& map, const glm::vec3& target);
/// One texel's OKLab color under recolor's rule (mean and goal in OKLab); also the rule the renderer's
/// shade pass applies per pixel.
glm::vec3 recolored_oklab(glm::vec3 lab, const glm::vec3& mean, const glm::vec3& goal);

/// Every post-process, in the order apply_post runs them.
struct PostParams {
  std::optional<glm::vec3> recolor;  ///< target tone, linear RGB
  float rotate_degrees = 0.0f;
  std::optional<RimParams> rim;
  float blur_degrees = 0.0f;

  bool operator==(const PostParams&) const = default;
};

/// recolor, then rotate, then rim (its warm side towards `light`, the key light in eye space), then blur on
/// the sphere (so the blur softens the rim too).
void apply_post(SphereMap& map, const PostParams& post, const glm::vec3& light);

/// The map's mean color over the visible hemisphere, weighted by solid angle (linear RGB).
glm::vec3 mean_color(const SphereMap& map);

}  // namespace airbrush
