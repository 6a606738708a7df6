#include "airbrush/shading/region_placement.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "airbrush/image/color.h"

namespace airbrush {
namespace {

float lightness_at(const Image& art, glm::vec2 p) {
  const int x = std::clamp(int(p.x), 0, art.width - 1), y = std::clamp(int(p.y), 0, art.height - 1);
  return linear_to_oklab(glm::vec3(art.at(x, y))).x;
}

// `v` turned by `angle` about the unit axis `k` (Rodrigues).
glm::vec3 turned(const glm::vec3& v, const glm::vec3& k, float angle) {
  const float c = std::cos(angle), s = std::sin(angle);
  return v * c + glm::cross(k, v) * s + k * glm::dot(k, v) * (1.0f - c);
}

}  // namespace

LightnessRange lightness_range(const Image& art) {
  if (art.empty()) return {};
  // About 64k pixels, evenly strided: enough for percentiles of a painting.
  const std::size_t n = art.pixels.size(), step = std::max<std::size_t>(1, n / 65536);
  std::vector<float> l;
  l.reserve(n / step + 1);
  for (std::size_t i = 0; i < n; i += step)
    if (art.pixels[i].w > 0.5f) l.push_back(linear_to_oklab(glm::vec3(art.pixels[i])).x);
  if (l.empty()) return {};
  auto percentile = [&](double q) {
    auto it = l.begin() + std::ptrdiff_t(q * double(l.size() - 1));
    std::nth_element(l.begin(), it, l.end());
    return *it;
  };
  const float dark = percentile(0.02), light = percentile(0.98);
  return light > dark ? LightnessRange{dark, light} : LightnessRange{dark, dark + 1e-3f};
}

float triangle_lightness(const Image& art, const std::array<glm::vec2, 3>& t) {
  if (art.empty()) return 0.0f;
  constexpr int kSteps = 12;  // 91 points of a barycentric grid, corners included
  double sum = 0.0;
  int count = 0;
  for (int i = 0; i <= kSteps; ++i)
    for (int j = 0; i + j <= kSteps; ++j) {
      const float a = float(i) / kSteps, b = float(j) / kSteps;
      sum += lightness_at(art, t[0] + a * (t[1] - t[0]) + b * (t[2] - t[0]));
      ++count;
    }
  return float(sum / count);
}

std::array<glm::vec3, 3> place_by_lightness(float relative, const glm::vec3& light, std::size_t index) {
  glm::vec3 l = glm::length(light) > 0.0f ? glm::normalize(light) : glm::vec3(0, 0, 1);
  if (l.z < 0.05f) l = glm::normalize(glm::vec3(l.x, l.y, 0.05f));  // a light behind: its point on the rim
  const float y = std::clamp(std::isfinite(relative) ? relative : 0.5f, 0.0f, 1.0f);
  // A diffuse sphere lit from l: brightness (1 + cos angle) / 2 over the whole sphere, so angle = acos(2y-1);
  // the visible hemisphere ends at the rim, so the angle is kept to the farthest visible point's.
  const glm::vec2 lxy(l.x, l.y);
  const glm::vec3 away =
      glm::length(lxy) > 1e-4f ? glm::vec3(-glm::normalize(lxy), 0.0f) : glm::vec3(0, -1, 0);
  const float farthest = std::acos(std::clamp(glm::dot(l, away), -1.0f, 1.0f));
  const float angle = std::min(std::acos(2.0f * y - 1.0f), farthest) * 0.92f;  // keep corners off the rim
  // The plane of l and `away`; then the index turns the point about l by up to about 50 degrees either way.
  const glm::vec3 axis = glm::normalize(glm::cross(l, away));
  glm::vec3 centre = turned(l, axis, angle);
  if (index > 0) {
    const float spread = 0.9f * std::sin(2.39996f * float(index));  // golden angle: no two alike
    const glm::vec3 side = turned(centre, l, spread);
    if (side.z > 0.2f) centre = side;
  }
  if (centre.z < 0.2f) centre = glm::normalize(glm::vec3(centre.x, centre.y, 0.2f));
  // A small spherical triangle about the centre, corners about 12 degrees from it.
  const glm::vec3 u =
      glm::normalize(glm::cross(centre, std::abs(centre.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0)));
  const glm::vec3 v = glm::cross(centre, u);
  std::array<glm::vec3, 3> target;
  for (int k = 0; k < 3; ++k) {
    const float b = 2.0944f * float(k) + 1.5708f;
    glm::vec3 p = glm::normalize(centre + 0.21f * (std::cos(b) * u + std::sin(b) * v));
    if (p.z < 0.03f) p = glm::normalize(glm::vec3(p.x, p.y, 0.03f));
    target[k] = p;
  }
  return target;
}

}  // namespace airbrush
