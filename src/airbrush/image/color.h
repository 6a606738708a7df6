// Color conversions: sRGB transfer, hex colors, and OKLab/OKLCH (Björn Ottosson, 2020).
#pragma once

#include <cstdint>
#include <string>

#include <glm/common.hpp>
#include <glm/vec3.hpp>
#include <glm/vector_relational.hpp>

namespace airbrush {

/// sRGB-encoded [0,1] to linear light, per channel, and back.
float srgb_to_linear(float c);
float linear_to_srgb(float c);
glm::vec3 srgb_to_linear(glm::vec3 c);
glm::vec3 linear_to_srgb(glm::vec3 c);

/// Linear [0,1] (clamped) to an 8-bit sRGB code, through a table: the same result as rounding linear_to_srgb,
/// but fast enough for every pixel of a render.
std::uint8_t linear_to_srgb8(float c);
/// The table linear_to_srgb8 reads (65537 codes over [0, 1]), and the lookup itself, inline, for loops over
/// every pixel that fetch the table once.
const std::uint8_t* linear_to_srgb8_table();
inline std::uint8_t linear_to_srgb8(float c, const std::uint8_t* table) {
  c = c > 0.0f ? (c < 1.0f ? c : 1.0f) : 0.0f;  // NaN: 0; without branches, so a loop vectorizes
  return table[static_cast<int>(c * 65536.0f + 0.5f)];
}

/// "#rrggbb" or "rrggbb" (sRGB) to linear RGB; throws Error naming `where` otherwise.
glm::vec3 parse_hex_color(const std::string& text, const std::string& where);
/// Linear RGB to "#rrggbb" (sRGB, rounded).
std::string to_hex_color(glm::vec3 linear);

/// Linear RGB to OKLab (L, a, b) and back.
glm::vec3 linear_to_oklab(glm::vec3 rgb);
glm::vec3 oklab_to_linear(glm::vec3 lab);
/// OKLab to OKLCH (L, C, hue in degrees) and back.
glm::vec3 oklab_to_oklch(glm::vec3 lab);
glm::vec3 oklch_to_oklab(glm::vec3 lch);
/// Brings an OKLCH color into the sRGB gamut by lowering its chroma, keeping lightness and hue.
glm::vec3 oklch_to_linear_in_gamut(glm::vec3 lch);

}  // namespace airbrush
