#include "airbrush/look/stroke_texture.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>

#include "airbrush/core/error.h"
#include "airbrush/image/image_io.h"

namespace airbrush {
namespace {

constexpr int kWidth = 256, kHeight = 32;

// A small integer hash to [0, 1): the grain and the brush's bristles, the same on every machine.
float hash01(std::uint32_t x) {
  x ^= x >> 16, x *= 0x7feb352dU, x ^= x >> 15, x *= 0x846ca68bU, x ^= x >> 16;
  return float(x >> 8) / float(1u << 24);
}

float smooth_edge(float distance) {  // 1 inside, 0 outside, over a texel
  return std::clamp(0.5f - distance, 0.0f, 1.0f);
}

StrokeTexture make(float (*f)(float x, float y, int ix, int iy)) {
  StrokeTexture t{kWidth, kHeight, std::vector<float>(std::size_t(kWidth) * kHeight)};
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      t.coverage[std::size_t(y) * kWidth + x] =
          std::clamp(f((float(x) + 0.5f) / kWidth, (float(y) + 0.5f) / kHeight, x, y), 0.0f, 1.0f);
  return t;
}

// On for 60% of the period, as the renderer's dashed hidden lines.
float dashes(float x, float, int, int) {
  return smooth_edge(std::abs(x - 0.3f) * kWidth - 0.3f * kWidth);
}
// A round dot a period, a third of it across, full height.
float dots(float x, float y, int, int) {
  const float dx = (x - 0.5f) * 3.0f, dy = (y - 0.5f) * 1.0f;
  return smooth_edge((std::sqrt(dx * dx + dy * dy) - 0.45f) * kHeight);
}
// Bristle streaks along the stroke, each of its own strength, that thin out and break up towards the end of
// each period as a brush running dry.
float dry_brush(float x, float, int, int iy) {
  const float bristle = 0.55f + 0.45f * hash01(std::uint32_t(iy) * 7919u);
  const float dryness = 0.15f + 0.85f * x;
  const float breaks = hash01(std::uint32_t(iy) * 131u + std::uint32_t(x * 24.0f));
  return breaks < dryness * 0.55f ? 0.0f : bristle;
}
// Airbrush spatter: fine speckle, denser towards the middle of the stroke.
float grain(float, float y, int ix, int iy) {
  const float centre = 1.0f - std::abs(y - 0.5f) * 1.4f;
  return hash01(std::uint32_t(iy) * 65537u + std::uint32_t(ix)) < 0.35f + 0.6f * centre ? 1.0f : 0.25f;
}

}  // namespace

std::vector<std::pair<float, float>> StrokeTexture::runs() const {
  std::vector<std::pair<float, float>> out;
  bool on = false;
  for (int x = 0; x < width; ++x) {
    float mean = 0.0f;
    for (int y = 0; y < height; ++y) mean += at(x, y);
    const bool shows = mean >= 0.5f * float(height);
    if (shows && !on) out.emplace_back(float(x) / float(width), 1.0f);
    if (!shows && on) out.back().second = float(x) / float(width);
    on = shows;
  }
  return out;
}

const std::vector<std::string>& builtin_stroke_textures() {
  static const std::vector<std::string> names = {"dashes", "dots", "dry_brush", "grain"};
  return names;
}

bool is_builtin_stroke_texture(const std::string& name) {
  const auto& names = builtin_stroke_textures();
  return std::find(names.begin(), names.end(), name) != names.end();
}

StrokeTexture load_stroke_texture(const std::string& spec) {
  if (spec == "dashes") return make(dashes);
  if (spec == "dots") return make(dots);
  if (spec == "dry_brush") return make(dry_brush);
  if (spec == "grain") return make(grain);
  const Image image = read_image(spec);
  StrokeTexture t{image.width, image.height, std::vector<float>(image.pixels.size())};
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const glm::vec4& p = image.pixels[i];
    t.coverage[i] = std::clamp((0.2126f * p.r + 0.7152f * p.g + 0.0722f * p.b) * p.a, 0.0f, 1.0f);
  }
  return t;
}

void split_by_texture(const Stroke& stroke, const StrokeTexture& texture, float period,
                      std::vector<Stroke>& out) {
  const std::vector<std::pair<float, float>> runs = texture.runs();
  const std::size_t n = stroke.points.size();
  if (n < 2 || !(period > 0.0f) || (runs.size() == 1 && runs[0] == std::pair{0.0f, 1.0f})) {
    out.push_back(stroke);
    return;
  }
  // The parameter at each point, the closing segment of a loop included as one more point.
  std::vector<glm::vec4> p = stroke.points;
  std::vector<float> u(n);
  float along = 0.0f;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) along += glm::length(glm::vec2(p[i]) - glm::vec2(p[i - 1]));
    u[i] = stroke.u.size() == n ? stroke.u[i] : along;
  }
  if (stroke.closed) {
    p.push_back(p.front());
    u.push_back(u.back() + glm::length(glm::vec2(p.front()) - glm::vec2(p[n - 1])) *
                               (n > 1 && along > 0.0f ? (u[n - 1] - u[0]) / along : 1.0f));
  }
  // Whether parameter value v falls in a run, and where the run it falls in (or the next) ends / starts.
  const auto in_run = [&](float v) {
    const float f = v / period - std::floor(v / period);
    return std::any_of(runs.begin(), runs.end(), [&](const auto& r) { return f >= r.first && f < r.second; });
  };
  Stroke piece;
  // A dash's ends are cut (not tapered), but where it begins or ends with the stroke itself.
  const auto start = [&](const glm::vec4& q, bool cut) {
    piece = Stroke{stroke.kind, false, stroke.visible, cut, true, stroke.inside, {q}, {}, stroke.part};
  };
  const auto finish = [&](const glm::vec4& q) {
    piece.points.push_back(q);
    if (piece.points.size() >= 2 && piece.screen_length() > 1e-3f) out.push_back(std::move(piece));
    piece.points.clear();
  };
  bool on = in_run(u[0]);
  if (on) start(p[0], stroke.closed || stroke.cut_start);
  // Walk each segment, cutting where u crosses a run's end; the crossings found by stepping a texel at a
  // time.
  const float step = period / float(std::max(texture.width, 1));
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const float u0 = u[i], u1 = u[i + 1];
    const int steps = std::max(1, int(std::ceil(std::abs(u1 - u0) / step)));
    for (int k = 1; k <= steps; ++k) {
      const float t = float(k) / float(steps);
      const glm::vec4 q = p[i] + (p[i + 1] - p[i]) * t;
      const bool now = in_run(u0 + (u1 - u0) * t);
      if (now == on) continue;
      if (now)
        start(q, true);
      else
        finish(q);
      on = now;
    }
    if (on && i + 2 < p.size()) piece.points.push_back(p[i + 1]);
  }
  if (on) {
    piece.cut_end = stroke.closed || stroke.cut_end;
    finish(p.back());
  }
}

}  // namespace airbrush
