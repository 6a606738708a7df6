#include <gtest/gtest.h>

#include <random>

#include <glm/geometric.hpp>

#include "airbrush/shading/key_light.h"
#include "airbrush/shading/palette.h"
#include "airbrush/shading/parameterization.h"
#include "airbrush/shading/sphere_map.h"

namespace airbrush {
namespace {

const Parameterization kAll[] = {Parameterization::orthographic, Parameterization::equal_angle,
                                 Parameterization::equal_area};

TEST(Parameterization, NormalToUvAndBack) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (Parameterization p : kAll)
    for (int i = 0; i < 2000; ++i) {
      glm::vec3 n(u(rng), u(rng), std::abs(u(rng)));
      if (glm::length(n) < 0.1f) continue;
      n = glm::normalize(n);
      const auto back = to_normal(p, to_uv(p, n));
      ASSERT_TRUE(back.has_value());
      EXPECT_LT(glm::length(*back - n), 5e-4f) << parameterization_name(p);
    }
}

TEST(Parameterization, UvToNormalAndBack) {
  for (Parameterization p : kAll)
    for (float v = 0.01f; v < 1.0f; v += 0.037f)
      for (float uu = 0.01f; uu < 1.0f; uu += 0.041f) {
        const auto n = to_normal(p, {uu, v});
        if (!n) continue;
        EXPECT_NEAR(glm::length(*n), 1.0f, 1e-5f);
        EXPECT_GE(n->z, -1e-6f);
        const glm::vec2 back = to_uv(p, *n);
        EXPECT_NEAR(back.x, uu, 1e-4f);
        EXPECT_NEAR(back.y, v, 1e-4f);
      }
}

TEST(Parameterization, OrthographicIsTheStandardMatcap) {
  // Pixel (u, v) sees (2u - 1, 1 - 2v, sqrt(1 - x^2 - y^2)): the top of the image is +y.
  const auto n = to_normal(Parameterization::orthographic, {0.75f, 0.25f});
  ASSERT_TRUE(n);
  EXPECT_NEAR(n->x, 0.5f, 1e-6f);
  EXPECT_NEAR(n->y, 0.5f, 1e-6f);
  EXPECT_NEAR(n->z, std::sqrt(0.5f), 1e-6f);
  EXPECT_FALSE(to_normal(Parameterization::orthographic, {0.01f, 0.01f}));
  EXPECT_NEAR(to_normal(Parameterization::equal_angle, {0.75f, 0.5f})->z, std::cos(3.14159265f / 4), 1e-5f);
}

TEST(Parameterization, ResampleRoundTripsAndSolidAngleIntegrates) {
  PaletteParams pal;
  pal.stops = {{{0.1f, 0.05f, 0.2f}, 0.0f}, {{0.6f, 0.35f, 0.25f}, 0.5f}, {{0.95f, 0.8f, 0.6f}, 1.0f}};
  const SphereMap ortho = from_palette(pal, kDefaultKeyLight, 256, Parameterization::orthographic);
  for (Parameterization p : {Parameterization::equal_angle, Parameterization::equal_area}) {
    const SphereMap back = resample(resample(ortho, p, 256), Parameterization::orthographic, 256);
    double err = 0;
    int n = 0;
    for_each_disk_texel(256, Parameterization::orthographic, [&](int x, int y, const glm::vec3& normal) {
      if (normal.z < 0.2f) return;
      err += glm::length(glm::vec3(back.image.at(x, y)) - glm::vec3(ortho.image.at(x, y)));
      ++n;
    });
    EXPECT_LT(err / n, 2e-3) << parameterization_name(p);
    // The texels' solid angles add up to the hemisphere's 2 pi.
    double omega = 0;
    for_each_disk_texel(512, p, [&](int x, int y, const glm::vec3&) {
      const float r = std::hypot(2 * (x + 0.5f) / 512 - 1, 1 - 2 * (y + 0.5f) / 512);
      omega += solid_angle_density(p, r) * (2.0 / 512) * (2.0 / 512);
    });
    EXPECT_NEAR(omega, 2 * 3.14159265, 0.08) << parameterization_name(p);
  }
}

TEST(SphereMap, OutsideIsTransparentAndPaddedWithTheRimColor) {
  PaletteParams pal;
  pal.stops = {{{1, 0, 0}, 0.0f}, {{0, 0, 1}, 1.0f}};
  const SphereMap m = from_palette(pal, kDefaultKeyLight, 64, Parameterization::orthographic);
  EXPECT_EQ(m.image.at(0, 0).w, 0.0f);
  EXPECT_EQ(m.image.at(32, 32).w, 1.0f);
  // A lookup right at the rim gives the rim's own color, not black.
  const glm::vec3 rim = m.lookup(glm::normalize(glm::vec3(1, 0, 0.001f)));
  EXPECT_GT(rim.x + rim.y + rim.z, 0.5f);
}

}  // namespace
}  // namespace airbrush
