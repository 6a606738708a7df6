#include "airbrush/look/look.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <glm/geometric.hpp>

#include "airbrush/core/atomic_file.h"
#include "airbrush/core/error.h"
#include "airbrush/core/json_object.h"
#include "airbrush/core/json_text.h"
#include "airbrush/core/limits.h"
#include "airbrush/image/color.h"
#include "airbrush/look/internal/look_sections.h"

namespace airbrush {
namespace {

namespace fs = std::filesystem;

nlohmann::json vec3_json(const glm::vec3& v) {
  return {v.x, v.y, v.z};
}

glm::vec3 read_light(JsonObject& root, glm::vec3 fallback) {
  const nlohmann::json* v = root.optional_raw("light");
  if (!v) return fallback;
  if (!v->is_array() || v->size() != 3) throw Error(root.where(), "light: expected [x, y, z]");
  glm::vec3 out;
  for (int k = 0; k < 3; ++k) {
    if (!(*v)[k].is_number() || !fits_float((*v)[k].get<double>()))
      throw Error(root.where(), "light: expected finite numbers");
    out[k] = (*v)[k].get<float>();
  }
  if (glm::length(out) == 0.0f) throw Error(root.where(), "light: must not be zero");
  return out;
}

// The look's part rules (version 3): each one's match, visibility and overrides, the overrides read over
// the look itself at once, so a bad key or value is an error now, naming its path (parts[2].shading...).
std::vector<PartRule> read_part_rules(const nlohmann::json& rules, const Look& look, const std::string& where,
                                      const std::string& base_dir) {
  if (!rules.is_array()) throw Error(where, "parts: expected an array of part rules");
  std::vector<PartRule> out;
  for (std::size_t i = 0; i < rules.size(); ++i) {
    const std::string path = "parts[" + std::to_string(i) + "]";
    JsonObject r(rules[i], where, path);
    PartRule rule;
    rule.match = r.required_string("match");
    if (rule.match.empty()) throw Error(where, path + ".match: must not be empty");
    rule.visible = r.optional_bool("visible", true);
    if (const nlohmann::json* sh = r.optional_raw("shading"))
      rule.shading = detail::with_resolved_paths(*sh, base_dir);
    if (const nlohmann::json* li = r.optional_raw("lines"))
      rule.lines = detail::with_resolved_line_paths(*li, base_dir);
    r.finish();
    const Look ruled = apply_rule(look, rule, where, path);
    if (ruled.light != look.light)
      throw Error(where,
                  path + ".shading.palette.light: a look has one light; set it at the top (\"light\")");
    // The contour styles' old names (read above) are kept under their one name, as the look writes it.
    for (const auto& [old_key, kind] : {std::pair{"silhouette_warm", LineKind::contour_warm},
                                        std::pair{"silhouette_cool", LineKind::contour_cool}})
      if (rule.lines.is_object() && rule.lines.contains(old_key)) {
        rule.lines[std::string(line_kind_name(kind))] = rule.lines[old_key];
        rule.lines.erase(old_key);
      }
    out.push_back(std::move(rule));
  }
  return out;
}

}  // namespace

const std::string& look_name(const Look& look) {
  static const std::string fallback = "look";
  return look.read_from.where.empty() ? fallback : look.read_from.where;
}

Look apply_rule(const Look& look, const PartRule& rule, const std::string& where, const std::string& path) {
  Look ruled = look;
  ruled.parts.clear();
  if (!rule.shading.is_null()) {
    JsonObject s(rule.shading, where, path + ".shading");
    detail::read_shading(s, ruled, "");
  }
  if (!rule.lines.is_null()) {
    JsonObject l(rule.lines, where, path + ".lines");
    detail::read_lines(l, ruled, Look::kVersion);
  }
  return ruled;
}

Look default_look() {
  Look look;
  look.source = ShadingSource::palette;
  // A warm air-brushed skin: mauve in the shadow, a peach mid tone, a light warm lit side, a soft highlight.
  look.palette.stops = {{parse_hex_color("#8c6672", "default"), 0.12f},
                        {parse_hex_color("#d9a387", "default"), 0.55f},
                        {parse_hex_color("#f6d5bd", "default"), 0.93f}};
  look.palette.highlight = Highlight{parse_hex_color("#fff3e8", "default"), 28.0f, 0.4f};
  RimParams rim;
  rim.width_degrees = 26.0f;
  rim.softness = 0.9f;
  rim.strength = 0.4f;
  rim.warm = parse_hex_color("#93533a", "default");
  rim.cool = parse_hex_color("#4f3f66", "default");
  look.post.rim = rim;
  look.crease_degrees = 50.0f;
  const glm::vec3 warm = parse_hex_color("#6e3520", "default"), cool = parse_hex_color("#3a2c55", "default");
  // Strokes are drawn once each (no overlapping segments darken them), so they carry a little more opacity
  // than edge-by-edge lines needed.
  look.line(LineKind::contour_warm) = {true, warm, 3.4f, 0.92f, 0.6f};
  look.line(LineKind::contour_cool) = {true, cool, 3.4f, 0.95f, 0.6f};
  look.line(LineKind::boundary) = {true, parse_hex_color("#4a2c2c", "default"), 2.6f, 0.85f, 0.6f};
  look.line(LineKind::nonmanifold) = {true, parse_hex_color("#4a2c2c", "default"), 2.0f, 0.7f, 0.6f};
  look.line(LineKind::ridge) = {true, warm, 2.4f, 0.72f, 0.75f};
  look.line(LineKind::valley) = {true, cool, 2.4f, 0.78f, 0.75f};
  // Off by default: suggestive contours, and curvature ridges and valleys for smooth scans (the studio and
  // looks turn them on).
  look.strokes.suggestive = {false, cool, 2.0f, 0.55f, 0.8f};
  look.strokes.curvature_ridge = {false, warm, 2.2f, 0.5f, 0.8f};
  look.strokes.curvature_valley = {false, cool, 2.2f, 0.55f, 0.8f};
  look.strokes.intersection = {false, parse_hex_color("#4a2c3c", "default"), 2.2f, 0.85f, 0.6f};
  look.strokes.part_boundary = {false, parse_hex_color("#4a2c3c", "default"), 1.8f, 0.75f, 0.7f};
  look.blur_pixels = 0.8f;
  look.background = parse_hex_color("#f4eee6", "default");
  return look;
}

Look parse_look(const nlohmann::json& j, const std::string& where, const std::string& base_dir) {
  Look look = default_look();
  look.read_from = {where};
  JsonObject root(j, where, "");
  const int version = root.optional_int("version", Look::kVersion);
  if (version < 1 || version > Look::kVersion)
    throw Error(where, "version: unsupported version " + std::to_string(version) +
                           " (this airbrush reads 1 to " + std::to_string(Look::kVersion) + ")");
  if (version == 1) {
    look.strokes.smooth_contours = false;
    look.strokes.crease_low_degrees = look.crease_degrees;
    look.strokes.min_length_pixels = look.strokes.taper_pixels = look.strokes.min_loop_pixels = 0.0f;
    look.strokes.suggestive.enabled = look.strokes.curvature_ridge.enabled = false;
    look.strokes.curvature_valley.enabled = false;
  }
  if (auto s = root.optional_object("shading")) detail::read_shading(*s, look, base_dir);
  look.light = read_light(root, look.light);
  if (auto l = root.optional_object("lines")) detail::read_lines(*l, look, version, base_dir);
  look.blur_pixels = detail::read_range(root, "blur_pixels", look.blur_pixels, 0.0f, 64.0f);
  if (const nlohmann::json* bg = root.optional_raw("background")) {
    if (bg->is_string() && bg->get<std::string>() == "transparent")
      look.background.reset();
    else if (bg->is_string())
      look.background = parse_hex_color(bg->get<std::string>(), where + ": background");
    else
      throw Error(where, "background: expected \"#rrggbb\" or \"transparent\"");
  }
  detail::read_depth_cue(root, look);
  if (const nlohmann::json* rules = root.optional_raw("parts")) {
    if (version < 3)
      throw Error(where, "parts: part rules came with look version 3 (this look says version " +
                             std::to_string(version) + ")");
    look.parts = read_part_rules(*rules, look, where, base_dir);
  }
  root.finish();
  return look;
}

Look load_look(const std::string& path) {
  const nlohmann::json j = read_json_file(path, "a look");
  return parse_look(j, path, fs::path(path).parent_path().string());
}

nlohmann::json to_json(const Look& look) {
  nlohmann::json parts = nlohmann::json::array();
  for (const PartRule& rule : look.parts) {
    nlohmann::json r = {{"match", rule.match}, {"visible", rule.visible}};
    if (!rule.shading.is_null()) r["shading"] = rule.shading;
    if (!rule.lines.is_null()) r["lines"] = rule.lines;
    parts.push_back(std::move(r));
  }
  nlohmann::json j = {{"version", Look::kVersion},
                      {"light", vec3_json(look.light)},
                      {"shading", detail::shading_json(look)},
                      {"lines", detail::lines_json(look)},
                      {"blur_pixels", look.blur_pixels},
                      {"background", look.background ? nlohmann::json(to_hex_color(*look.background))
                                                     : nlohmann::json("transparent")},
                      {"depth_cue", detail::depth_cue_json(look.depth_cue)},
                      {"parts", parts}};
  write_floats_as_written(j);
  return j;
}

std::string look_text(const Look& look) {
  // The order a person reads a look in: what it is, its light and backdrop, the shading, then the lines
  // (their shared settings, then one style per kind, in draw order).
  static constexpr std::string_view order[] = {
      "version", "match", "visible", "light", "background", "blur_pixels", "depth_cue", "shading", "source",
      "size", "parameterization", "palette", "stops", "highlight", "image", "path", "circle", "specular",
      "rgbk", "regions", "spec", "rim", "blur_degrees", "rotate_degrees", "recolor", "lines", "contours",
      "contour_profile", "crease_degrees", "crease_low_degrees", "min_length_pixels", "min_loop_pixels",
      "taper_pixels", "warm_blend", "width_by_depth", "width_by_curvature", "hidden_opacity",
      "hidden_dash_pixels", "texture", "texture_period_pixels", "persist_frames", "suggestive_threshold",
      "curvature_threshold", "curvature_low_threshold", "valley", "ridge", "contour_cool", "contour_warm",
      "boundary", "nonmanifold", "suggestive", "curvature_valley", "curvature_ridge", "intersection",
      "part_boundary", "self_intersections",
      // Inside the small objects: a style (enabled, color, width, opacity, softness), a stop (color, t), the
      // highlight (color, shininess, strength) and the rim (width_degrees, softness, strength, warm, cool).
      "enabled", "color", "t", "width", "opacity", "width_degrees", "softness", "shininess", "strength",
      "warm", "cool", "by", "near", "far", "focus", "parts"};
  return dump_in_order(to_json(look), order, 2) + "\n";
}

void save_look(const Look& look, const std::string& path) {
  write_file_atomically(path, look_text(look));
}

}  // namespace airbrush
