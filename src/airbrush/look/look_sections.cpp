#include "airbrush/look/internal/look_sections.h"

#include <algorithm>
#include <filesystem>

#include <glm/geometric.hpp>

#include "airbrush/core/error.h"
#include "airbrush/core/limits.h"
#include "airbrush/image/color.h"
#include "airbrush/look/stroke_texture.h"

namespace airbrush::detail {
namespace {

namespace fs = std::filesystem;

glm::vec3 read_vec3(JsonObject& o, const std::string& key, glm::vec3 fallback) {
  const nlohmann::json* v = o.optional_raw(key);
  if (!v) return fallback;
  if (!v->is_array() || v->size() != 3) throw Error(o.where(), o.path_of(key) + ": expected [x, y, z]");
  glm::vec3 out;
  for (int k = 0; k < 3; ++k) {
    if (!(*v)[k].is_number() || !fits_float((*v)[k].get<double>()))
      throw Error(o.where(), o.path_of(key) + ": expected finite numbers");
    out[k] = (*v)[k].get<float>();
  }
  return out;
}

glm::vec3 read_color(JsonObject& o, const std::string& key, glm::vec3 fallback) {
  if (!o.has(key)) return fallback;
  return parse_hex_color(o.required_string(key), o.where() + ": " + o.path_of(key));
}

// Reads the line style object `key` of `lines`, if present, over `style`.
void read_style(JsonObject& lines, const std::string& key, LineStyle& style) {
  auto o = lines.optional_object(key);
  if (!o) return;
  style.enabled = o->optional_bool("enabled", style.enabled);
  style.color = read_color(*o, "color", style.color);
  style.width = read_range(*o, "width", style.width, 0.0f, 64.0f);
  style.opacity = read_range(*o, "opacity", style.opacity, 0.0f, 1.0f);
  style.softness = read_range(*o, "softness", style.softness, 0.0f, 1.0f);
  o->finish();
}

nlohmann::json style_json(const LineStyle& s) {
  return {{"enabled", s.enabled},
          {"color", to_hex_color(s.color)},
          {"width", s.width},
          {"opacity", s.opacity},
          {"softness", s.softness}};
}

std::string resolve(const std::string& path, const std::string& base_dir) {
  if (path.empty() || base_dir.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(base_dir) / path).lexically_normal().string();
}

void read_stops(const nlohmann::json& stops, JsonObject& p, PaletteParams& palette) {
  if (!stops.is_array()) throw Error(p.where(), p.path_of("stops") + ": expected an array");
  palette.stops.clear();
  for (std::size_t i = 0; i < stops.size(); ++i) {
    JsonObject stop(stops[i], p.where(), p.path_of("stops") + "[" + std::to_string(i) + "]");
    ColorStop cs;
    cs.color = parse_hex_color(stop.required_string("color"), p.where() + ": " + stop.path_of("color"));
    cs.t = stop.required_float("t");
    if (cs.t < 0.0f || cs.t > 1.0f) throw Error(p.where(), stop.path_of("t") + ": must be from 0 to 1");
    if (!palette.stops.empty() && cs.t < palette.stops.back().t)
      throw Error(p.where(), stop.path_of("t") + ": stop positions must increase");
    stop.finish();
    palette.stops.push_back(cs);
  }
  if (palette.stops.size() < 2)
    throw Error(p.where(), p.path_of("stops") + ": needs at least two color stops");
}

// An object that may be null: null clears `value`; an object is read by `read` over `value`'s current
// contents (or the defaults), every key checked.
template <class T, class Read>
void read_nullable(JsonObject& parent, const char* key, std::optional<T>& value, Read&& read) {
  const nlohmann::json* raw = parent.optional_raw(key);
  if (!raw) return;
  if (raw->is_null()) {
    value.reset();
    return;
  }
  JsonObject child(*raw, parent.where(), parent.path_of(key));
  T v = value.value_or(T{});
  read(child, v);
  child.finish();
  value = v;
}

void read_palette(JsonObject& p, Look& look) {
  if (p.has("preset")) {
    const std::string preset = p.required_string("preset");
    look.palette = preset_palette(preset, p.where() + ": " + p.path_of("preset"));
  }
  if (const nlohmann::json* stops = p.optional_raw("stops")) read_stops(*stops, p, look.palette);
  // Where version 1 kept the key light; still read, as the look's one light.
  look.light = read_vec3(p, "light", look.light);
  if (glm::length(look.light) == 0.0f) throw Error(p.where(), p.path_of("light") + ": must not be zero");
  read_nullable(p, "highlight", look.palette.highlight, [](JsonObject& ho, Highlight& hl) {
    hl.color = read_color(ho, "color", hl.color);
    hl.shininess = read_range(ho, "shininess", hl.shininess, 1.0f, 10000.0f);
    hl.strength = read_range(ho, "strength", hl.strength, 0.0f, 1.0f);
  });
  p.finish();
}

void read_post(JsonObject& s, Look& look) {
  read_nullable(s, "rim", look.post.rim, [](JsonObject& r, RimParams& rp) {
    rp.width_degrees = read_range(r, "width_degrees", rp.width_degrees, 0.0f, 90.0f);
    rp.softness = read_range(r, "softness", rp.softness, 0.0f, 1.0f);
    rp.strength = read_range(r, "strength", rp.strength, 0.0f, 1.0f);
    rp.warm = read_color(r, "warm", rp.warm);
    rp.cool = read_color(r, "cool", rp.cool);
  });
  look.post.blur_degrees = read_range(s, "blur_degrees", look.post.blur_degrees, 0.0f, 45.0f);
  look.post.rotate_degrees = s.optional_float("rotate_degrees", look.post.rotate_degrees);
  if (const nlohmann::json* rc = s.optional_raw("recolor")) {
    const std::string where = s.where() + ": " + s.path_of("recolor");
    if (rc->is_null())
      look.post.recolor.reset();
    else if (rc->is_string() && rc->get<std::string>().rfind("monk-", 0) == 0)
      look.post.recolor = preset_palette(rc->get<std::string>(), where).stops[1].color;
    else if (rc->is_string())
      look.post.recolor = parse_hex_color(rc->get<std::string>(), where);
    else
      throw Error(s.where(), s.path_of("recolor") + ": expected \"#rrggbb\", \"monk-N\" or null");
  }
}

// "color": "#rrggbb", "monk-N", "vertex", "texture", {"stops": [...]} (a gradient over the map's
// lightness) or null (none).
void read_surface_color(JsonObject& s, Look& look) {
  const nlohmann::json* c = s.optional_raw("color");
  if (!c) return;
  const std::string where = s.where() + ": " + s.path_of("color");
  if (c->is_null()) {
    look.color = {};
  } else if (c->is_string()) {
    look.color = parse_surface_color(c->get<std::string>(), where);
  } else if (c->is_object()) {
    JsonObject g(*c, s.where(), s.path_of("color"));
    PaletteParams gradient;
    const nlohmann::json* stops = g.optional_raw("stops");
    if (!stops)
      throw Error(s.where(), s.path_of("color") + ".stops: missing (a gradient is its color stops)");
    read_stops(*stops, g, gradient);
    g.finish();
    look.color = {SurfaceColor::Source::gradient, glm::vec3(1.0f), gradient.stops};
  } else {
    throw Error(s.where(), s.path_of("color") +
                               ": expected \"#rrggbb\", \"monk-N\", \"vertex\", \"texture\", a gradient "
                               "{\"stops\": [...]} or null");
  }
}

nlohmann::json surface_color_json(const SurfaceColor& color) {
  if (color.source == SurfaceColor::Source::none) return nullptr;
  if (color.source != SurfaceColor::Source::gradient) return surface_color_text(color);
  nlohmann::json stops = nlohmann::json::array();
  for (const ColorStop& st : color.stops) stops.push_back({{"color", to_hex_color(st.color)}, {"t", st.t}});
  return {{"stops", stops}};
}

}  // namespace

float read_range(JsonObject& o, const std::string& key, float fallback, float lo, float hi) {
  const float v = o.optional_float(key, fallback);
  if (v < lo || v > hi)
    throw Error(o.where(), o.path_of(key) + ": must be from " + std::to_string(lo).substr(0, 6) + " to " +
                               std::to_string(hi).substr(0, 6));
  return v;
}

void read_shading(JsonObject& s, Look& look, const std::string& base_dir) {
  look.source = kShadingSourceNames.parse(
      s.optional_string("source", std::string(kShadingSourceNames.name(look.source))),
      s.where() + ": " + s.path_of("source"));
  look.map_size = s.optional_int("size", look.map_size);
  if (look.map_size < 16 || look.map_size > 4096)
    throw Error(s.where(), s.path_of("size") + ": must be from 16 to 4096");
  look.parameterization = parse_parameterization(
      s.optional_string("parameterization", parameterization_name(look.parameterization)),
      s.where() + ": " + s.path_of("parameterization"));
  if (auto p = s.optional_object("palette")) read_palette(*p, look);
  if (auto im = s.optional_object("image")) {
    look.image_path = resolve(im->required_string("path"), base_dir);
    look.map_file_named_in = {s.where() + ": " + im->path_of("path")};
    // An image comes with its own disk: one the object does not give is found anew, not kept from the
    // image a part rule's overrides replace.
    look.image_circle.reset();
    look.image_specular_path = im->has("specular") ? resolve(im->required_string("specular"), base_dir) : "";
    look.image_rgbk = im->optional_bool("rgbk", false);
    if (look.image_rgbk && !look.image_specular_path.empty())
      throw Error(s.where(),
                  im->path_of("specular") + ": an RGBK map has no specular layer (give one or the other)");
    if (im->has("circle")) {
      const glm::vec3 c = read_vec3(*im, "circle", {});
      if (c.z < 4.0f)
        throw Error(s.where(), im->path_of("circle") + ": the radius must be at least 4 pixels");
      look.image_circle = Circle{c.x, c.y, c.z};
    }
    im->finish();
  }
  if (auto rg = s.optional_object("regions")) {
    look.regions_path = resolve(rg->required_string("spec"), base_dir);
    look.map_file_named_in = {s.where() + ": " + rg->path_of("spec")};
    rg->finish();
  }
  if (look.source == ShadingSource::image && look.image_path.empty())
    throw Error(s.where(), s.path_of("image.path") + ": missing (the source is \"image\")");
  if (look.source == ShadingSource::regions && look.regions_path.empty())
    throw Error(s.where(), s.path_of("regions.spec") + ": missing (the source is \"regions\")");
  read_post(s, look);
  read_surface_color(s, look);
  s.finish();
}

namespace {

void read_stroke_look(JsonObject& l, Look& look, const std::string& base_dir) {
  StrokeLook& st = look.strokes;
  const std::string contours = l.optional_string("contours", st.smooth_contours ? "smooth" : "polygonal");
  if (contours != "smooth" && contours != "polygonal")
    throw Error(l.where(), l.path_of("contours") + ": must be \"smooth\" or \"polygonal\"");
  st.smooth_contours = contours == "smooth";
  st.crease_low_degrees =
      read_range(l, "crease_low_degrees", std::min(st.crease_low_degrees, look.crease_degrees), 0.0f, 180.0f);
  if (st.crease_low_degrees > look.crease_degrees)
    throw Error(l.where(),
                l.path_of("crease_low_degrees") + ": must not exceed " + l.path_of("crease_degrees"));
  st.min_length_pixels = read_range(l, "min_length_pixels", st.min_length_pixels, 0.0f, 1e4f);
  st.min_loop_pixels = read_range(l, "min_loop_pixels", st.min_loop_pixels, 0.0f, 1e4f);
  st.taper_pixels = read_range(l, "taper_pixels", st.taper_pixels, 0.0f, 1e4f);
  st.warm_blend = read_range(l, "warm_blend", st.warm_blend, 0.0f, 1.0f);
  st.width_by_depth = read_range(l, "width_by_depth", st.width_by_depth, 0.0f, 2.0f);
  st.width_by_curvature = read_range(l, "width_by_curvature", st.width_by_curvature, 0.0f, 4.0f);
  const std::string profile =
      l.optional_string("contour_profile", st.one_sided_contours ? "inside" : "centred");
  if (profile != "inside" && profile != "centred")
    throw Error(l.where(), l.path_of("contour_profile") + ": must be \"centred\" or \"inside\"");
  st.one_sided_contours = profile == "inside";
  read_style(l, "suggestive", st.suggestive);
  read_style(l, "curvature_ridge", st.curvature_ridge);
  read_style(l, "curvature_valley", st.curvature_valley);
  read_style(l, "intersection", st.intersection);
  read_style(l, "part_boundary", st.part_boundary);
  st.self_intersections = l.optional_bool("self_intersections", st.self_intersections);
  st.suggestive_threshold = read_range(l, "suggestive_threshold", st.suggestive_threshold, 0.0f, 1e6f);
  st.hidden_opacity = read_range(l, "hidden_opacity", st.hidden_opacity, 0.0f, 1.0f);
  st.hidden_dash_pixels = read_range(l, "hidden_dash_pixels", st.hidden_dash_pixels, 0.0f, 1000.0f);
  if (const nlohmann::json* texture = l.optional_raw("texture")) {
    if (texture->is_null()) {
      st.texture.clear();
    } else {
      const std::string t = l.required_string("texture");
      if (t.empty())
        throw Error(l.where(), l.path_of("texture") +
                                   ": must name a pattern (dashes, dots, dry_brush, grain) "
                                   "or an image file, or be null");
      st.texture = is_builtin_stroke_texture(t) ? t : resolve(t, base_dir);
    }
  }
  st.texture_period_pixels = read_range(l, "texture_period_pixels", st.texture_period_pixels, 1.0f, 1e4f);
  st.persist_frames = l.optional_int("persist_frames", st.persist_frames);
  if (st.persist_frames < 0 || st.persist_frames > 30)
    throw Error(l.where(), l.path_of("persist_frames") + ": must be from 0 to 30 frames");
  st.curvature_threshold = read_range(l, "curvature_threshold", st.curvature_threshold, 0.0f, 1e6f);
  st.curvature_low_threshold = read_range(
      l, "curvature_low_threshold", std::min(st.curvature_low_threshold, st.curvature_threshold), 0.0f, 1e6f);
  if (st.curvature_low_threshold > st.curvature_threshold)
    throw Error(l.where(), l.path_of("curvature_low_threshold") + ": must not exceed " +
                               l.path_of("curvature_threshold"));
}

}  // namespace

void read_lines(JsonObject& l, Look& look, int version, const std::string& base_dir) {
  look.crease_degrees = read_range(l, "crease_degrees", look.crease_degrees, 0.0f, 180.0f);
  if (version == 1)
    look.strokes.crease_low_degrees = look.crease_degrees;
  else
    read_stroke_look(l, look, base_dir);
  // contour_warm and contour_cool were silhouette_warm and silhouette_cool before 0.3: the old keys are read
  // (not both names at once).
  for (const auto& [old_key, kind] : {std::pair{"silhouette_warm", LineKind::contour_warm},
                                      std::pair{"silhouette_cool", LineKind::contour_cool}}) {
    if (!l.has(old_key)) continue;
    const std::string key(line_kind_name(kind));
    if (l.has(key))
      throw Error(l.where(), l.path_of(old_key) + ": the old name of " + key + "; give one of them");
    read_style(l, old_key, look.line(kind));
  }
  for (std::size_t k = 0; k < kLineKindCount; ++k)
    read_style(l, std::string(line_kind_name(static_cast<LineKind>(k))), look.lines[k]);
  l.finish();
}

nlohmann::json shading_json(const Look& look) {
  nlohmann::json stops = nlohmann::json::array();
  for (const ColorStop& s : look.palette.stops)
    stops.push_back({{"color", to_hex_color(s.color)}, {"t", s.t}});
  nlohmann::json palette = {{"stops", stops}};
  palette["highlight"] = look.palette.highlight
                             ? nlohmann::json{{"color", to_hex_color(look.palette.highlight->color)},
                                              {"shininess", look.palette.highlight->shininess},
                                              {"strength", look.palette.highlight->strength}}
                             : nlohmann::json(nullptr);
  nlohmann::json shading = {{"source", kShadingSourceNames.name(look.source)},
                            {"size", look.map_size},
                            {"parameterization", parameterization_name(look.parameterization)},
                            {"palette", palette}};
  if (!look.image_path.empty()) {
    shading["image"] = {{"path", look.image_path}};
    if (!look.image_specular_path.empty()) shading["image"]["specular"] = look.image_specular_path;
    if (look.image_rgbk) shading["image"]["rgbk"] = true;
    if (look.image_circle)
      shading["image"]["circle"] = {look.image_circle->cx, look.image_circle->cy, look.image_circle->r};
  }
  if (!look.regions_path.empty()) shading["regions"] = {{"spec", look.regions_path}};
  shading["rim"] = look.post.rim ? nlohmann::json{{"width_degrees", look.post.rim->width_degrees},
                                                  {"softness", look.post.rim->softness},
                                                  {"strength", look.post.rim->strength},
                                                  {"warm", to_hex_color(look.post.rim->warm)},
                                                  {"cool", to_hex_color(look.post.rim->cool)}}
                                 : nlohmann::json(nullptr);
  shading["blur_degrees"] = look.post.blur_degrees;
  shading["rotate_degrees"] = look.post.rotate_degrees;
  shading["recolor"] =
      look.post.recolor ? nlohmann::json(to_hex_color(*look.post.recolor)) : nlohmann::json(nullptr);
  shading["color"] = surface_color_json(look.color);
  return shading;
}

void read_depth_cue(JsonObject& root, Look& look) {
  const nlohmann::json* raw = root.optional_raw("depth_cue");
  if (!raw) return;
  if (raw->is_null()) {
    look.depth_cue = {};
    return;
  }
  JsonObject d(*raw, root.where(), "depth_cue");
  DepthCue& cue = look.depth_cue;
  const std::string by = d.optional_string("by", cue.by == DepthCue::By::focus ? "focus" : "depth");
  if (by != "depth" && by != "focus")
    throw Error(d.where(), d.path_of("by") + ": must be \"depth\" or \"focus\"");
  cue.by = by == "focus" ? DepthCue::By::focus : DepthCue::By::depth;
  cue.strength = read_range(d, "strength", cue.strength, 0.0f, 1.0f);
  cue.near = read_range(d, "near", cue.near, 0.0f, 1.0f);
  cue.far = read_range(d, "far", cue.far, 0.0f, 1.0f);
  cue.focus = read_range(d, "focus", cue.focus, 0.0f, 1.0f);
  if (cue.far < cue.near)
    throw Error(d.where(), d.path_of("far") + ": must not be less than " + d.path_of("near"));
  d.finish();
}

nlohmann::json depth_cue_json(const DepthCue& cue) {
  return {{"by", cue.by == DepthCue::By::focus ? "focus" : "depth"},
          {"strength", cue.strength},
          {"near", cue.near},
          {"far", cue.far},
          {"focus", cue.focus}};
}

nlohmann::json lines_json(const Look& look) {
  nlohmann::json lines = {{"crease_degrees", look.crease_degrees},
                          {"contours", look.strokes.smooth_contours ? "smooth" : "polygonal"},
                          {"crease_low_degrees", look.strokes.crease_low_degrees},
                          {"min_length_pixels", look.strokes.min_length_pixels},
                          {"min_loop_pixels", look.strokes.min_loop_pixels},
                          {"taper_pixels", look.strokes.taper_pixels},
                          {"warm_blend", look.strokes.warm_blend},
                          {"width_by_depth", look.strokes.width_by_depth},
                          {"width_by_curvature", look.strokes.width_by_curvature},
                          {"contour_profile", look.strokes.one_sided_contours ? "inside" : "centred"}};
  for (std::size_t k = 0; k < kLineKindCount; ++k)
    lines[std::string(line_kind_name(static_cast<LineKind>(k)))] = style_json(look.lines[k]);
  lines["suggestive"] = style_json(look.strokes.suggestive);
  lines["curvature_ridge"] = style_json(look.strokes.curvature_ridge);
  lines["curvature_valley"] = style_json(look.strokes.curvature_valley);
  lines["intersection"] = style_json(look.strokes.intersection);
  lines["part_boundary"] = style_json(look.strokes.part_boundary);
  lines["self_intersections"] = look.strokes.self_intersections;
  lines["suggestive_threshold"] = look.strokes.suggestive_threshold;
  lines["hidden_opacity"] = look.strokes.hidden_opacity;
  lines["hidden_dash_pixels"] = look.strokes.hidden_dash_pixels;
  lines["texture"] = look.strokes.texture.empty() ? nlohmann::json() : nlohmann::json(look.strokes.texture);
  lines["texture_period_pixels"] = look.strokes.texture_period_pixels;
  lines["persist_frames"] = look.strokes.persist_frames;
  lines["curvature_threshold"] = look.strokes.curvature_threshold;
  lines["curvature_low_threshold"] = look.strokes.curvature_low_threshold;
  return lines;
}

nlohmann::json with_resolved_paths(nlohmann::json shading, const std::string& base_dir) {
  if (!shading.is_object()) return shading;
  for (const auto& [object, key] :
       {std::pair{"image", "path"}, std::pair{"image", "specular"}, std::pair{"regions", "spec"}})
    if (shading.contains(object) && shading[object].is_object() && shading[object].contains(key) &&
        shading[object][key].is_string())
      shading[object][key] = resolve(shading[object][key].get<std::string>(), base_dir);
  return shading;
}

nlohmann::json with_resolved_line_paths(nlohmann::json lines, const std::string& base_dir) {
  if (lines.is_object() && lines.contains("texture") && lines["texture"].is_string() &&
      !is_builtin_stroke_texture(lines["texture"].get<std::string>()))
    lines["texture"] = resolve(lines["texture"].get<std::string>(), base_dir);
  return lines;
}

}  // namespace airbrush::detail
