#include "airbrush/image/color.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "airbrush/core/error.h"

namespace airbrush {

float srgb_to_linear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}
float linear_to_srgb(float c) {
  c = std::max(c, 0.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}
glm::vec3 srgb_to_linear(glm::vec3 c) {
  return {srgb_to_linear(c.x), srgb_to_linear(c.y), srgb_to_linear(c.z)};
}
glm::vec3 linear_to_srgb(glm::vec3 c) {
  return {linear_to_srgb(c.x), linear_to_srgb(c.y), linear_to_srgb(c.z)};
}

const std::uint8_t* linear_to_srgb8_table() {
  // A 65537-entry table over linear light: finer than the steepest part of the curve (12.92 per unit near 0).
  static const std::vector<std::uint8_t> table = [] {
    std::vector<std::uint8_t> t(65537);
    for (std::size_t i = 0; i < t.size(); ++i)
      t[i] =
          static_cast<std::uint8_t>(std::lround(linear_to_srgb(static_cast<float>(i) / 65536.0f) * 255.0f));
    return t;
  }();
  return table.data();
}

std::uint8_t linear_to_srgb8(float c) {
  return linear_to_srgb8(c, linear_to_srgb8_table());
}

glm::vec3 parse_hex_color(const std::string& text, const std::string& where) {
  std::string hex = text;
  if (!hex.empty() && hex[0] == '#') hex = hex.substr(1);
  if (hex.size() != 6 || hex.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)
    throw Error(where, "expected a color as #rrggbb, got '" + text + "'");
  const unsigned long v = std::stoul(hex, nullptr, 16);
  return srgb_to_linear(glm::vec3((v >> 16) & 0xFF, (v >> 8) & 0xFF, v & 0xFF) / 255.0f);
}

std::string to_hex_color(glm::vec3 linear) {
  const glm::vec3 s = linear_to_srgb(glm::clamp(linear, 0.0f, 1.0f));
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", int(std::lround(s.x * 255)), int(std::lround(s.y * 255)),
                int(std::lround(s.z * 255)));
  return buf;
}

glm::vec3 linear_to_oklab(glm::vec3 c) {
  const float l = std::cbrt(0.4122214708f * c.x + 0.5363325363f * c.y + 0.0514459929f * c.z);
  const float m = std::cbrt(0.2119034982f * c.x + 0.6806995451f * c.y + 0.1073969566f * c.z);
  const float s = std::cbrt(0.0883024619f * c.x + 0.2817188376f * c.y + 0.6299787005f * c.z);
  return {0.2104542553f * l + 0.7936177850f * m - 0.0040720468f * s,
          1.9779984951f * l - 2.4285922050f * m + 0.4505937099f * s,
          0.0259040371f * l + 0.7827717662f * m - 0.8086757660f * s};
}

glm::vec3 oklab_to_linear(glm::vec3 lab) {
  const float l = lab.x + 0.3963377774f * lab.y + 0.2158037573f * lab.z;
  const float m = lab.x - 0.1055613458f * lab.y - 0.0638541728f * lab.z;
  const float s = lab.x - 0.0894841775f * lab.y - 1.2914855480f * lab.z;
  const float l3 = l * l * l, m3 = m * m * m, s3 = s * s * s;
  return {4.0767416621f * l3 - 3.3077115913f * m3 + 0.2309699292f * s3,
          -1.2684380046f * l3 + 2.6097574011f * m3 - 0.3413193965f * s3,
          -0.0041960863f * l3 - 0.7034186147f * m3 + 1.7076147010f * s3};
}

glm::vec3 oklab_to_oklch(glm::vec3 lab) {
  float h = std::atan2(lab.z, lab.y) * 180.0f / std::numbers::pi_v<float>;
  if (h < 0) h += 360.0f;
  return {lab.x, std::hypot(lab.y, lab.z), h};
}

glm::vec3 oklch_to_oklab(glm::vec3 lch) {
  const float h = lch.z * std::numbers::pi_v<float> / 180.0f;
  return {lch.x, lch.y * std::cos(h), lch.y * std::sin(h)};
}

glm::vec3 oklch_to_linear_in_gamut(glm::vec3 lch) {
  lch.x = std::clamp(lch.x, 0.0f, 1.0f);
  auto in_gamut = [](glm::vec3 c) {
    return glm::all(glm::greaterThanEqual(c, glm::vec3(-1e-4f))) &&
           glm::all(glm::lessThanEqual(c, glm::vec3(1.0f + 1e-4f)));
  };
  glm::vec3 rgb = oklab_to_linear(oklch_to_oklab(lch));
  if (in_gamut(rgb)) return glm::clamp(rgb, 0.0f, 1.0f);
  float lo = 0.0f, hi = lch.y;
  for (int i = 0; i < 24; ++i) {
    const float mid = 0.5f * (lo + hi);
    (in_gamut(oklab_to_linear(oklch_to_oklab({lch.x, mid, lch.z}))) ? lo : hi) = mid;
  }
  return glm::clamp(oklab_to_linear(oklch_to_oklab({lch.x, lo, lch.z})), 0.0f, 1.0f);
}

}  // namespace airbrush
