#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "airbrush/core/error.h"
#include "airbrush/image/color.h"
#include "airbrush/shading/key_light.h"
#include "airbrush/shading/palette.h"

namespace airbrush {
namespace {

TEST(Palette, StopsAreExactAtTheirPositions) {
  PaletteParams p;
  const glm::vec3 cool = parse_hex_color("#404080", "t"), mid = parse_hex_color("#c08060", "t"),
                  warm = parse_hex_color("#ffe0b0", "t");
  p.stops = {{cool, 0.0f}, {mid, 0.5f}, {warm, 1.0f}};
  const glm::vec3 light(1, 0, 0);
  EXPECT_EQ(palette_color(p, light, {1, 0, 0}), warm);
  EXPECT_EQ(palette_color(p, light, {0, 0, 1}), mid);
  EXPECT_EQ(palette_color(p, light, {-1, 0, 0}), cool);
  // Between stops, linear light.
  const glm::vec3 quarter = palette_color(p, light, glm::normalize(glm::vec3(-1, 0, 1)));
  const float t = 0.5f * (1.0f - std::sqrt(0.5f));
  EXPECT_LT(glm::length(quarter - glm::mix(cool, mid, t / 0.5f)), 1e-5f);
  // And through a map: the texel facing the light.
  const SphereMap m = from_palette(p, light, 256, Parameterization::orthographic);
  EXPECT_LT(glm::length(m.lookup({0, 0, 1}) - mid), 2e-3f);
}

TEST(Palette, HighlightBrightensTowardsTheHalfVector) {
  PaletteParams p;
  p.stops = {{{0.1f, 0.1f, 0.1f}, 0.0f}, {{0.5f, 0.3f, 0.2f}, 1.0f}};
  const glm::vec3 light(0, 0, 1);
  const glm::vec3 plain = palette_color(p, light, {0, 0, 1});
  p.highlight = Highlight{{1, 1, 1}, 20.0f, 0.5f};
  EXPECT_GT(palette_color(p, light, {0, 0, 1}).x, plain.x + 0.2f);
}

TEST(Palette, BadStopsAreErrors) {
  PaletteParams p;
  p.stops = {{{1, 1, 1}, 0.0f}};
  EXPECT_THROW(from_palette(p, kDefaultKeyLight, 32, Parameterization::orthographic), Error);
  p.stops = {{{1, 1, 1}, 0.7f}, {{0, 0, 0}, 0.2f}};
  EXPECT_THROW(from_palette(p, kDefaultKeyLight, 32, Parameterization::orthographic), Error);
  p.stops = {{{1, 1, 1}, 0.2f}, {{0, 0, 0}, 0.7f}};
  EXPECT_THROW(from_palette(p, glm::vec3(0.0f), 32, Parameterization::orthographic), Error);
  EXPECT_THROW(parse_hex_color("#12345", "x"), Error);
  EXPECT_THROW(preset_palette("monk-11", "x"), Error);
}

TEST(Palette, MonkPresetsAreOrderedAndCoolToWarm) {
  float previous = 2.0f;
  for (int i = 1; i <= 10; ++i) {
    const PaletteParams p = preset_palette("monk-" + std::to_string(i), "t");
    ASSERT_EQ(p.stops.size(), 3u);
    const glm::vec3 cool = linear_to_oklab(p.stops[0].color), mid = linear_to_oklab(p.stops[1].color),
                    warm = linear_to_oklab(p.stops[2].color);
    EXPECT_LT(cool.x, mid.x) << i;
    EXPECT_GT(warm.x, mid.x) << i;
    EXPECT_LT(mid.x, previous + 0.01f) << "monk-" << i << " is not lighter than monk-" << i - 1;
    previous = mid.x;
    // The cool stop's hue turns away from the warm one (towards rose/violet).
    EXPECT_LT(oklab_to_oklch(cool).z, oklab_to_oklch(warm).z) << i;
    EXPECT_EQ(to_hex_color(p.stops[1].color), monk_swatches()[i - 1]);
  }
}

TEST(Color, OklabRoundTripAndHex) {
  for (const char* hex : {"#000000", "#ffffff", "#d7bd96", "#3a312a", "#ff0000"}) {
    const glm::vec3 c = parse_hex_color(hex, "t");
    EXPECT_LT(glm::length(oklab_to_linear(linear_to_oklab(c)) - c), 1e-4f);
    EXPECT_EQ(to_hex_color(c), hex);
  }
  EXPECT_NEAR(linear_to_oklab({1, 1, 1}).x, 1.0f, 1e-4f);
}

}  // namespace
}  // namespace airbrush
