// New capture triangles are placed by their brightness under the key light.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "airbrush/image/color.h"
#include "airbrush/shading/region_placement.h"

namespace airbrush {
namespace {

glm::vec3 centre_of(const std::array<glm::vec3, 3>& t) {
  return glm::normalize(t[0] + t[1] + t[2]);
}
float angle(const glm::vec3& a, const glm::vec3& b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f));
}

TEST(RegionPlacement, LighterTrianglesSitNearerTheLight) {
  for (const glm::vec3 light :
       {glm::vec3(-0.45f, 0.55f, 0.7f), glm::vec3(0, 0, 1), glm::vec3(0.9f, 0.1f, 0.2f)}) {
    float previous = 10.0f;
    for (const float y : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f}) {
      const auto t = place_by_lightness(y, light, 0);
      for (const glm::vec3& p : t) {
        EXPECT_GT(p.z, 0.0f) << "on the visible hemisphere";
        EXPECT_NEAR(glm::length(p), 1.0f, 1e-4f);
      }
      const float a = angle(centre_of(t), light);
      EXPECT_LT(a, previous + 1e-4f) << "lighter is nearer the light, y = " << y;
      previous = a;
    }
    EXPECT_LT(angle(centre_of(place_by_lightness(1.0f, light, 0)), light), 0.15f) << "the lightest: on it";
    EXPECT_GT(angle(centre_of(place_by_lightness(0.0f, light, 0)), light), 1.3f)
        << "the darkest: far from it";
  }
  // Later triangles of the same lightness go to other sides, not on top of the first.
  const glm::vec3 light(-0.45f, 0.55f, 0.7f);
  const glm::vec3 first = centre_of(place_by_lightness(0.5f, light, 0)),
                  second = centre_of(place_by_lightness(0.5f, light, 1));
  EXPECT_GT(angle(first, second), 0.2f);
  EXPECT_NEAR(angle(second, light), angle(first, light), 0.1f) << "at about the same angle from the light";
}

TEST(RegionPlacement, ThePaintingsBrightSideGoesTowardsTheLight) {
  // A painting dark on the left, light on the right.
  Image art(200, 100);
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 200; ++x) art.at(x, y) = glm::vec4(glm::vec3(srgb_to_linear(x / 199.0f)), 1.0f);
  const LightnessRange range = lightness_range(art);
  EXPECT_LT(range.dark, 0.15f);
  EXPECT_GT(range.light, 0.85f);
  const std::array<glm::vec2, 3> dark{glm::vec2(5, 10), glm::vec2(30, 10), glm::vec2(15, 40)},
      light{glm::vec2(170, 10), glm::vec2(195, 10), glm::vec2(185, 40)};
  const float l_dark = triangle_lightness(art, dark), l_light = triangle_lightness(art, light);
  EXPECT_LT(l_dark, l_light);
  const glm::vec3 key(-0.45f, 0.55f, 0.7f);
  auto placed = [&](float l, std::size_t i) {
    return centre_of(place_by_lightness((l - range.dark) / (range.light - range.dark), key, i));
  };
  EXPECT_LT(angle(placed(l_light, 0), key) + 0.5f, angle(placed(l_dark, 1), key));
  // A degenerate or off-image triangle still gives a lightness, and a bad value a place.
  EXPECT_TRUE(std::isfinite(
      triangle_lightness(art, {glm::vec2(-50, -50), glm::vec2(-50, -50), glm::vec2(900, 900)})));
  for (const glm::vec3& p : place_by_lightness(std::nanf(""), key, 3)) EXPECT_GT(p.z, 0.0f);
}

}  // namespace
}  // namespace airbrush
