#include "airbrush/shading/parameterization.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "airbrush/core/error.h"

namespace airbrush {

namespace {
constexpr float kHalfPi = std::numbers::pi_v<float> / 2;
constexpr float kSqrt2 = std::numbers::sqrt2_v<float>;
}  // namespace

glm::vec2 normal_to_disk(Parameterization p, const glm::vec3& n) {
  if (p == Parameterization::orthographic && n.z >= 0.0f) return {n.x, n.y};  // the hot path, no trigonometry
  const float s = std::sqrt((n.x) * (n.x) + (n.y) * (n.y));                   // sin(theta)
  if (s <= 0.0f) return {0.0f, 0.0f};
  const float theta = std::atan2(s, std::max(n.z, 0.0f));
  float r = s;
  switch (p) {
    case Parameterization::orthographic:
      r = n.z >= 0 ? s : 1.0f;
      break;
    case Parameterization::equal_angle:
      r = theta / kHalfPi;
      break;
    case Parameterization::equal_area:
      r = kSqrt2 * std::sin(0.5f * theta);
      break;
  }
  return glm::vec2(n.x, n.y) * (std::min(r, 1.0f) / s);
}

glm::vec3 disk_to_normal(Parameterization p, glm::vec2 d) {
  float r = glm::length(d);
  if (r > 1.0f) d /= r, r = 1.0f;
  if (p == Parameterization::orthographic) return {d.x, d.y, std::sqrt(std::max(0.0f, 1.0f - r * r))};
  if (r <= 0.0f) return {0.0f, 0.0f, 1.0f};
  float theta = 0.0f;
  switch (p) {
    case Parameterization::orthographic:
      theta = std::asin(r);
      break;
    case Parameterization::equal_angle:
      theta = r * kHalfPi;
      break;
    case Parameterization::equal_area:
      theta = 2.0f * std::asin(std::min(r / kSqrt2, 1.0f));
      break;
  }
  const float s = std::sin(theta);
  return {d.x / r * s, d.y / r * s, std::cos(theta)};
}

glm::vec2 to_uv(Parameterization p, const glm::vec3& normal) {
  const glm::vec2 d = normal_to_disk(p, normal);
  return {0.5f * (d.x + 1.0f), 0.5f * (1.0f - d.y)};
}

std::optional<glm::vec3> to_normal(Parameterization p, const glm::vec2& uv) {
  const glm::vec2 d(2.0f * uv.x - 1.0f, 1.0f - 2.0f * uv.y);
  if (glm::dot(d, d) > 1.0f) return std::nullopt;
  return disk_to_normal(p, d);
}

float solid_angle_density(Parameterization p, float r) {
  r = std::clamp(r, 0.0f, 0.999f);
  switch (p) {
    case Parameterization::orthographic:
      return 1.0f / std::sqrt(1.0f - r * r);  // dΩ = dA / cos(theta)
    case Parameterization::equal_angle:  // dΩ = sin(theta) dtheta dphi with theta = r pi/2, over r dr dphi
      return r > 1e-6f ? std::sin(r * kHalfPi) * kHalfPi / r : kHalfPi * kHalfPi;
    case Parameterization::equal_area:
      return 2.0f;  // 2*pi steradians over the unit disk's area pi
  }
  return 1.0f;
}

}  // namespace airbrush
