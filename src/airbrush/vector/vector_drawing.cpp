#include "airbrush/vector/vector_drawing.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <memory>

#include <glm/geometric.hpp>

#include "airbrush/core/error.h"
#include "airbrush/image/color.h"
#include "airbrush/lines/stroke_strips.h"
#include "airbrush/look/look_strokes.h"
#include "airbrush/look/stroke_texture.h"
#include "airbrush/vector/pen_paths.h"

namespace airbrush {
namespace {

// Outlines: the soft profile as three nested outlines, where the raster profile reaches these fractions of
// its peak, each filled so that a point inside k of them has k/3 of the peak opacity (the mean of the
// raster's over that ring, near enough).
constexpr std::array<float, 3> kBandRatios = {1.0f / 6.0f, 0.5f, 5.0f / 6.0f};
constexpr int kWarmSteps = 4;      // the color along a stroke in 5 steps from cool to warm
constexpr int kOpacitySteps = 16;  // the opacity (taper, fade) in steps of 1/16
// Below this a path changes what is under it by under 2% of the line's contrast (a level or two of 255):
// it would be an invisible path in the file (the SVG writes opacities to two decimals).
constexpr float kLeastVisibleOpacity = 0.02f;

bool two_styles(StrokeKind k) {
  return k == StrokeKind::contour || k == StrokeKind::silhouette;
}

// The x of smoothstep(0, 1, x) = y, for y in [0, 1].
float inverse_smoothstep(float y) {
  y = std::clamp(y, 0.0f, 1.0f);
  return 0.5f - std::sin(std::asin(1.0f - 2.0f * y) / 3.0f);
}

// Where across a strip the profile of `v` (see StripVertex) falls to `ratio` of its peak: (left, right).
glm::vec2 band_edges(const StripVertex& v, float ratio) {
  const float t = inverse_smoothstep(1.0f - ratio);
  if (v.one_sided > 0.5f) {
    const float width = 2.0f * v.half_width, inner = width * (1.0f - v.softness);
    return {ratio - 1.0f, std::max(0.05f, inner - 0.5f + t * (width + 1.0f - inner))};
  }
  const float inner = v.half_width * (1.0f - v.softness);
  const float d = std::max(0.05f, inner - 0.5f + t * (v.half_width + 1.0f - inner));
  return {-d, d};
}

// The point at signed distance `across` on the cross-section from strip vertex a to b.
glm::vec2 across_point(const StripVertex& a, const StripVertex& b, float across) {
  const float t = (across - a.across) / (b.across - a.across);
  return a.position + (b.position - a.position) * t;
}

// The opacity that, blending `color` over the picture's color at `at` in sRGB (as SVG and PDF viewers do),
// gives the luminance that blending it at `opacity` in linear light (as the renderer does) gives. Unchanged
// where there is no picture, where it is mostly transparent, or where the two colors are alike.
float matched_opacity(const Image* picture, glm::vec2 at, const glm::vec3& color, float opacity) {
  if (!picture || picture->empty() || !(opacity > 0.0f && opacity < 1.0f)) return opacity;
  glm::vec3 sum(0.0f);
  float alpha = 0.0f;
  const int cx = static_cast<int>(std::floor(at.x)), cy = static_cast<int>(std::floor(at.y));
  for (int y = cy - 1; y <= cy + 1; ++y)
    for (int x = cx - 1; x <= cx + 1; ++x) {
      const glm::vec4 c =
          picture->pixels[std::size_t(std::clamp(y, 0, picture->height - 1)) * picture->width +
                          std::size_t(std::clamp(x, 0, picture->width - 1))];
      sum += glm::vec3(c) * c.w, alpha += c.w;
    }
  if (alpha < 4.5f) return opacity;
  const auto luminance = [](const glm::vec3& c) { return glm::dot(c, glm::vec3(0.2126f, 0.7152f, 0.0722f)); };
  const float below = luminance(sum / alpha), line = luminance(color);
  const float blended = opacity * line + (1.0f - opacity) * below;
  const float s_below = linear_to_srgb(below), s_line = linear_to_srgb(line);
  if (std::abs(s_line - s_below) < 0.02f) return opacity;
  return std::clamp((linear_to_srgb(blended) - s_below) / (s_line - s_below), 0.0f, 1.0f);
}

// The drawing's layers: which one each (kind, warm side) goes to.
struct LayerIndex {
  static constexpr int kNone = -1;
  std::array<std::array<int, 2>, kStrokeKindCount> of{};  // [kind][warm side]
  int hidden = kNone;
};

LayerIndex make_layers(const DrawStyle& draw, bool hidden, std::vector<VectorLayer>& layers) {
  LayerIndex index;
  for (auto& sides : index.of) sides = {LayerIndex::kNone, LayerIndex::kNone};
  auto add = [&](std::string label, std::string name) {
    layers.push_back({std::to_string(layers.size() + 1) + " " + label, std::move(name), false, {}});
    return static_cast<int>(layers.size()) - 1;
  };
  for (StrokeKind k : kStrokeDrawOrder) {
    if (!look_draws_kind(draw, k)) continue;
    const std::string kind(stroke_kind_name(k));
    auto& sides = index.of[static_cast<std::size_t>(k)];
    if (two_styles(k)) {  // contours and silhouettes: a layer per style, named as the look names it
      const auto [cool, warm] = stroke_line_styles(draw, k);
      const std::string cool_name(line_kind_name(LineKind::contour_cool)),
          warm_name(line_kind_name(LineKind::contour_warm));
      if (line_style_drawn(cool)) sides[0] = add(cool_name, cool_name);
      if (line_style_drawn(warm)) sides[1] = add(warm_name, warm_name);
      if (sides[0] == LayerIndex::kNone) sides[0] = sides[1];
      if (sides[1] == LayerIndex::kNone) sides[1] = sides[0];
    } else {
      sides[0] = sides[1] = add(kind, kind);
    }
  }
  if (hidden) {
    index.hidden = add("hidden", "hidden");
    layers.back().dashed = true;
  }
  return index;
}

// A stroke's outlines: its strip cut into pieces of one color and opacity step, each piece three nested
// outlines, into the layers of its warm side.
void add_outlines(const Stroke& stroke, const StrokeStyle& style, const DrawStyle& draw,
                  const LayerIndex& index, const Image* picture, std::vector<StripVertex>& strip,
                  std::vector<VectorLayer>& layers) {
  strip.clear();
  const std::size_t n = append_stroke_strip(stroke, style, strip) / 2;
  if (n < 2) return;
  const auto [cool, warm] = stroke_line_styles(draw, stroke.kind);
  auto step_of = [&](std::size_t quad) {  // (warm step, opacity step) of the quad from pair quad to quad+1
    const StripVertex &a = strip[2 * quad], &b = strip[2 * quad + 2];
    return std::pair<int, int>(static_cast<int>(std::lround(0.5f * (a.warm + b.warm) * kWarmSteps)),
                               static_cast<int>(std::lround(0.5f * (a.opacity + b.opacity) * kOpacitySteps)));
  };
  std::size_t begin = 0;
  while (begin + 1 < n) {
    const auto step = step_of(begin);
    std::size_t end = begin + 1;  // the piece: pairs begin..end
    while (end + 1 < n && step_of(end) == step) ++end;
    const auto [warm_step, opacity_step] = step;
    if (opacity_step > 0) {
      const float w = static_cast<float>(warm_step) / kWarmSteps;
      const float opacity = static_cast<float>(opacity_step) / kOpacitySteps;
      const int layer = index.of[static_cast<std::size_t>(stroke.kind)][warm_step * 2 >= kWarmSteps ? 1 : 0];
      const glm::vec3 color = glm::mix(cool.color, warm.color, w);
      const std::size_t mid = (begin + end) / 2;
      const glm::vec2 at = 0.5f * (strip[2 * mid].position + strip[2 * mid + 1].position);
      float below = 0.0f;  // the opacity where the outer bands overlap
      for (std::size_t band = 0; band < kBandRatios.size(); ++band) {
        const float target =
            matched_opacity(picture, at, color, opacity * static_cast<float>(band + 1) / kBandRatios.size());
        VectorPath path;
        path.closed = true;
        path.color = color;
        path.opacity = std::clamp(1.0f - (1.0f - target) / (1.0f - below), 0.0f, 1.0f);
        // A band that would add too little to see is left out; the next band inside adds it instead.
        if (path.opacity < kLeastVisibleOpacity) continue;
        below = target;
        path.points.reserve(2 * (end - begin + 1));
        for (std::size_t i = begin; i <= end; ++i) {
          const StripVertex &a = strip[2 * i], &b = strip[2 * i + 1];
          path.points.push_back(across_point(a, b, band_edges(a, kBandRatios[band]).x));
        }
        for (std::size_t i = end + 1; i-- > begin;) {
          const StripVertex &a = strip[2 * i], &b = strip[2 * i + 1];
          path.points.push_back(across_point(a, b, band_edges(a, kBandRatios[band]).y));
        }
        layers[static_cast<std::size_t>(layer)].paths.push_back(std::move(path));
      }
    }
    begin = end;
  }
}

// A stroke's centerline, cut where it crosses from cool to warm when its kind has a layer for each.
void add_centerlines(const Stroke& stroke, const DrawStyle& draw, const LayerIndex& index,
                     const Image* picture, std::vector<VectorLayer>& layers) {
  const auto styles = stroke_line_styles(draw, stroke.kind);  // (cool, warm); named, as lambdas take them
  const auto& sides = index.of[static_cast<std::size_t>(stroke.kind)];
  auto emit = [&](std::vector<glm::vec2> points, bool closed, int side) {
    if (points.size() < 2) return;
    const LineStyle& s = side ? styles.second : styles.first;
    VectorPath path;
    path.points = std::move(points);
    path.closed = closed;
    path.color = s.color;
    path.opacity = matched_opacity(picture, path.points[path.points.size() / 2], s.color, s.opacity);
    path.width = s.width;
    layers[static_cast<std::size_t>(sides[side])].paths.push_back(std::move(path));
  };
  const std::vector<glm::vec4>& p = stroke.points;
  const std::size_t n = p.size();
  auto side_of = [&](std::size_t i) {
    return two_styles(stroke.kind) && sides[0] != sides[1] && p[i].w >= 0.5f;
  };
  std::size_t start = 0;  // a closed stroke starts where its side changes, if it does
  bool changes = false;
  for (std::size_t i = 0; i < n; ++i)
    if (side_of(i) != side_of((i + n - 1) % n)) {
      changes = stroke.closed || i > 0;
      if (stroke.closed) start = i;
      if (changes) break;
    }
  if (!changes) {
    std::vector<glm::vec2> points;
    for (const glm::vec4& q : p) points.emplace_back(q);
    return emit(std::move(points), stroke.closed, side_of(0) ? 1 : 0);
  }
  const std::size_t count = stroke.closed ? n + 1 : n;  // a closed stroke comes back to its start
  std::vector<glm::vec2> piece{glm::vec2(p[start])};
  bool side = side_of(start);
  for (std::size_t k = 1; k < count; ++k) {
    const std::size_t i = (start + k) % n, prev = (start + k - 1) % n;
    if (side_of(i) != side) {  // cut where the warm weight crosses 1/2
      const float t = std::clamp((0.5f - p[prev].w) / (p[i].w - p[prev].w), 0.0f, 1.0f);
      const glm::vec2 cut = glm::mix(glm::vec2(p[prev]), glm::vec2(p[i]), t);
      piece.push_back(cut);
      emit(std::move(piece), false, side ? 1 : 0);
      piece = {cut};
      side = !side;
    }
    piece.emplace_back(p[i]);
  }
  emit(std::move(piece), false, side ? 1 : 0);
}

}  // namespace

namespace {

// One part's layers and styles, and its strokes drawn into them.
struct PartLayers {
  const DrawStyle* draw;
  LayerIndex index;
  std::array<StrokeStyle, kStrokeKindCount> styles;
  /// The look's stroke texture, whose gaps along the stroke (dashes, dots) become gaps in its outline.
  std::shared_ptr<const StrokeTexture> texture;
};

void add_stroke(const Stroke& s, const PartLayers& part, const VectorOptions& options, const Image* picture,
                std::vector<StripVertex>& strip, std::vector<VectorLayer>& layers) {
  const DrawStyle& draw = *part.draw;
  const LayerIndex& index = part.index;
  if (s.points.size() < 2) return;
  if (!s.visible) {
    if (index.hidden == LayerIndex::kNone) return;
    const LineStyle& cool = stroke_line_styles(draw, s.kind).first;
    VectorPath path;
    for (const glm::vec4& q : s.points) path.points.emplace_back(q);
    path.closed = s.closed;
    path.color = cool.color;
    path.opacity = 0.7f;
    path.width = std::max(0.75f, 0.5f * cool.width);
    layers[static_cast<std::size_t>(index.hidden)].paths.push_back(std::move(path));
    return;
  }
  if (index.of[static_cast<std::size_t>(s.kind)][0] == LayerIndex::kNone) return;
  const auto draw_piece = [&](const Stroke& piece) {
    if (options.strokes == VectorStrokes::outline)
      add_outlines(piece, part.styles[static_cast<std::size_t>(s.kind)], draw, index, picture, strip, layers);
    else
      add_centerlines(piece, draw, index, picture, layers);
  };
  if (!part.texture) return draw_piece(s);
  std::vector<Stroke> pieces;
  split_by_texture(s, *part.texture, draw.strokes.texture_period_pixels, pieces);
  for (const Stroke& piece : pieces) draw_piece(piece);
}

}  // namespace

VectorDrawing make_vector_drawing(const std::vector<Stroke>& strokes, const DrawStyle& draw,
                                  float depth_reference, int width, int height, const VectorOptions& options,
                                  const Image* picture) {
  return make_vector_drawing(strokes, {draw}, {}, {}, depth_reference, width, height, options, picture);
}

VectorDrawing make_vector_drawing(const std::vector<Stroke>& strokes, const std::vector<DrawStyle>& styles,
                                  const std::vector<std::uint32_t>& style_of_part,
                                  const std::vector<std::string>& part_names, float depth_reference,
                                  int width, int height, const VectorOptions& options, const Image* picture) {
  VectorDrawing drawing;
  drawing.width = width, drawing.height = height;
  if (picture && options.shading == VectorShading::embed) drawing.shading = *picture;
  // One set of layers per part (one for a figure of one part), numbered on through them.
  const std::size_t parts = std::max<std::size_t>(part_names.size(), 1);
  std::vector<PartLayers> layers(parts);
  for (std::size_t p = 0; p < parts; ++p) {
    const DrawStyle& draw =
        styles[p < style_of_part.size() && style_of_part[p] < styles.size() ? style_of_part[p] : 0];
    layers[p].draw = &draw;
    const std::size_t first = drawing.layers.size();
    layers[p].index = make_layers(draw, options.hidden, drawing.layers);
    if (part_names.size() > 1)
      for (std::size_t l = first; l < drawing.layers.size(); ++l) drawing.layers[l].part = part_names[p];
    for (std::size_t k = 0; k < kStrokeKindCount; ++k)
      layers[p].styles[k] = stroke_style(draw, static_cast<StrokeKind>(k), depth_reference);
    const std::string& texture = draw.strokes.texture;
    if (texture.empty()) continue;
    for (std::size_t q = 0; q < p && !layers[p].texture; ++q)  // parts of one look share it
      if (layers[q].draw->strokes.texture == texture) layers[p].texture = layers[q].texture;
    if (!layers[p].texture)
      layers[p].texture = std::make_shared<const StrokeTexture>(load_stroke_texture(texture));
  }
  std::vector<StripVertex> strip;
  for (const Stroke& s : strokes)
    add_stroke(s, layers[s.part < parts ? s.part : 0], options, picture, strip, drawing.layers);
  for (VectorLayer& layer : drawing.layers) {
    if (options.strokes != VectorStrokes::centerline && !layer.dashed) continue;
    merge_paths(layer.paths, options.merge_pixels);
    clean_polylines(layer.paths);
    order_paths(layer.paths);
  }
  return drawing;
}

namespace {

// "embed", "none", "fills", "tones" or "tones:N" into options.
void parse_vector_shading(const std::string& text, VectorOptions& options) {
  const std::string shading = text.empty() ? "embed" : text;
  const std::string name = shading.substr(0, shading.find(':'));
  const std::optional<VectorShading> kind = kVectorShadingNames.find(name);
  if (!kind || (kind != VectorShading::tones && name.size() != shading.size()))
    throw Error::in_field("vector_shading",
                          "must be embed, none, fills or tones[:N], not '" + printable_line(shading) + "'");
  options.shading = *kind;
  if (name.size() == shading.size()) return;
  const std::string levels = shading.substr(name.size() + 1);
  int n = 0;
  const auto [end, error] = std::from_chars(levels.data(), levels.data() + levels.size(), n);
  if (error != std::errc() || end != levels.data() + levels.size() || n < 2 || n > 64)
    throw Error::in_field("vector_shading",
                          "tones:N takes 2 to 64 tones, not '" + printable_line(levels) + "'");
  options.tone_levels = n;
}

}  // namespace

VectorOptions check_vector_request(const VectorRequest& request) {
  VectorOptions options;
  parse_vector_shading(request.shading, options);
  options.strokes = parse_field("vector_strokes", [&](const std::string& key) {
    return parse_vector_strokes(request.strokes.empty() ? "outline" : request.strokes, key);
  });
  options.hidden = request.hidden;
  if (request.merge_pixels) {
    if (!(*request.merge_pixels >= 0.0f && *request.merge_pixels <= 100.0f))
      throw Error::in_field("vector_merge", "must be from 0 to 100 pixels");
    if (options.strokes != VectorStrokes::centerline)
      throw Error::in_field("vector_merge",
                            "joins centerlines; outline strokes are not merged (ask for centerline strokes)");
    options.merge_pixels = *request.merge_pixels;
  }
  if (request.soften_pixels) {
    if (!(*request.soften_pixels >= 0.0f && *request.soften_pixels <= 20.0f))
      throw Error::in_field("vector_soften", "must be from 0 to 20 pixels");
    if (options.shading != VectorShading::tones)
      throw Error::in_field("vector_soften", "blurs the tone bands (ask for --vector-shading tones)");
    options.soften_pixels = *request.soften_pixels;
  }
  return options;
}

PenTravel pen_travel(const VectorDrawing& drawing) {
  PenTravel t;
  for (const VectorLayer& layer : drawing.layers) {
    PenTravel::Layer& l = t.layers.emplace_back();
    l.label = layer.label;
    l.pen_up_px = pen_up_travel(layer.paths);
    for (const VectorPath& p : layer.paths) l.pen_down_px += path_length(p), l.points += p.points.size();
    l.paths = layer.paths.size();
    t.pen_up_px += l.pen_up_px, t.pen_down_px += l.pen_down_px, t.paths += l.paths, t.points += l.points;
  }
  if (drawing.regions) {
    t.region_paths = drawing.regions->paths.size();
    for (const VectorPath& p : drawing.regions->paths) t.region_points += p.points.size();
  }
  return t;
}

}  // namespace airbrush
