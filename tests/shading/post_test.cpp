#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include <tbb/task_arena.h>

#include <glm/ext/vector_double3.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "airbrush/image/color.h"
#include "airbrush/shading/blur_on_sphere.h"
#include "airbrush/shading/palette.h"
#include "airbrush/shading/post.h"

namespace airbrush {
namespace {

SphereMap gradient_map(int size, Parameterization p) {
  PaletteParams pal;
  pal.stops = {{{0.05f, 0.03f, 0.10f}, 0.0f}, {{0.60f, 0.35f, 0.25f}, 0.5f}, {{0.95f, 0.85f, 0.70f}, 1.0f}};
  return from_palette(pal, {-0.5f, 0.6f, 0.62f}, size, p);
}

TEST(BlurOnSphere, KeepsAConstantMapExactlyInEveryParameterization) {
  for (Parameterization p :
       {Parameterization::orthographic, Parameterization::equal_angle, Parameterization::equal_area}) {
    SphereMap m = make_sphere_map(128, p, [](const glm::vec3&) { return glm::vec3(0.9f, 0.7f, 0.5f); });
    blur_on_sphere(m, 8.0f);
    for_each_disk_texel(128, p, [&](int x, int y, const glm::vec3&) {
      const glm::vec4 c = m.image.at(x, y);
      ASSERT_NEAR(c.x, 0.9f, 1e-5f);
      ASSERT_NEAR(c.z, 0.5f, 1e-5f);
    });
  }
}

TEST(BlurOnSphere, DoesNotDarkenTheRimOfABrightMap) {
  SphereMap m = make_sphere_map(256, Parameterization::orthographic, [](const glm::vec3& n) {
    return glm::vec3(1.0f, 0.95f, 0.9f) * (0.8f + 0.2f * n.x);
  });
  blur_on_sphere(m, 6.0f);
  for (float a = 0; a < 6.28f; a += 0.3f) {
    const glm::vec3 n(std::cos(a) * 0.999f, std::sin(a) * 0.999f, std::sqrt(1 - 0.999f * 0.999f));
    EXPECT_GT(m.lookup(n).x, 0.8f * (0.8f + 0.2f * n.x) * 0.99f);
  }
}

TEST(BlurOnSphere, SameResultInEveryParameterization) {
  SphereMap ortho = gradient_map(256, Parameterization::orthographic);
  SphereMap area = resample(ortho, Parameterization::equal_area, 256);
  SphereMap angle = resample(ortho, Parameterization::equal_angle, 256);
  for (SphereMap* m : {&ortho, &area, &angle}) blur_on_sphere(*m, 10.0f);
  double err_area = 0, err_angle = 0;
  int n = 0;
  for (float y = -0.9f; y <= 0.9f; y += 0.1f)
    for (float x = -0.9f; x <= 0.9f; x += 0.1f) {
      if (x * x + y * y > 0.95f) continue;
      const glm::vec3 nrm(x, y, std::sqrt(1 - x * x - y * y));
      err_area += glm::length(area.lookup(nrm) - ortho.lookup(nrm));
      err_angle += glm::length(angle.lookup(nrm) - ortho.lookup(nrm));
      ++n;
    }
  EXPECT_LT(err_area / n, 0.01);
  EXPECT_LT(err_angle / n, 0.01);
}

TEST(BlurOnSphere, MatchesADirectGaussianOverTheSphere) {
  // The reference: at probe texels, the Gaussian-weighted mean over every disk texel, weighted by the solid
  // angle each covers, with the distance between normals (the chord, which is the angle to within 0.1% at
  // these sigmas).
  for (Parameterization p : {Parameterization::orthographic, Parameterization::equal_area}) {
    const int size = 160;
    const SphereMap original = gradient_map(size, p);
    const DiskLayout& disk = disk_layout(size, p);
    for (float sigma_degrees : {1.0f, 2.0f, 3.0f, 8.0f, 20.0f}) {
      SphereMap blurred = original;
      blur_on_sphere(blurred, sigma_degrees);
      const float sigma = sigma_degrees * 3.14159265f / 180.0f;
      double error = 0.0, worst = 0.0;
      int probes = 0;
      for (std::size_t i = 0; i < disk.inside.size(); i += 211, ++probes) {
        glm::dvec3 sum(0.0);
        double weight = 0.0;
        for (std::size_t j = 0; j < disk.inside.size(); ++j) {
          const glm::vec3 d = disk.normal[j] - disk.normal[i];
          const double w = disk.solid_angle[j] * std::exp(-0.5 * glm::dot(d, d) / (sigma * sigma));
          sum += w * glm::dvec3(glm::vec3(original.image.pixels[disk.inside[j]]));
          weight += w;
        }
        const double e =
            glm::length(glm::dvec3(glm::vec3(blurred.image.pixels[disk.inside[i]])) - sum / weight);
        error += e;
        worst = std::max(worst, e);
      }
      EXPECT_LT(error / probes, 0.003) << parameterization_name(p) << " sigma " << sigma_degrees;
      EXPECT_LT(worst, 0.015) << parameterization_name(p) << " sigma " << sigma_degrees;
    }
  }
}

TEST(BlurOnSphere, IsTheSameOnAnyNumberOfThreads) {
  for (float sigma_degrees : {1.5f, 6.0f}) {
    SphereMap reference = gradient_map(200, Parameterization::equal_angle);
    blur_on_sphere(reference, sigma_degrees);
    for (int threads : {1, 3}) {
      SphereMap m = gradient_map(200, Parameterization::equal_angle);
      tbb::task_arena(threads).execute([&] { blur_on_sphere(m, sigma_degrees); });
      EXPECT_EQ(std::memcmp(m.image.pixels.data(), reference.image.pixels.data(),
                            m.image.pixels.size() * sizeof(glm::vec4)),
                0)
          << threads << " threads, sigma " << sigma_degrees;
    }
  }
}

TEST(BlurOnSphere, SmoothsAStep) {
  SphereMap m = make_sphere_map(256, Parameterization::orthographic,
                                [](const glm::vec3& n) { return glm::vec3(n.x > 0 ? 1.0f : 0.0f); });
  blur_on_sphere(m, 5.0f);
  EXPECT_NEAR(m.lookup({0, 0, 1}).x, 0.5f, 0.05f);
  const float off = std::sin(5.0f * 3.14159f / 180.0f);  // one sigma away
  EXPECT_NEAR(m.lookup({off, 0, std::sqrt(1 - off * off)}).x, 0.84f, 0.05f);
}

TEST(Rim, DarkensTheRimWarmTowardsTheLightCoolAway) {
  SphereMap m =
      make_sphere_map(256, Parameterization::orthographic, [](const glm::vec3&) { return glm::vec3(0.8f); });
  RimParams rim;
  add_rim(m, rim, {-1, 0, 0.5f});
  const glm::vec3 centre = m.lookup({0, 0, 1});
  const glm::vec3 left = m.lookup(glm::normalize(glm::vec3(-1, 0, 0.05f)));
  const glm::vec3 right = m.lookup(glm::normalize(glm::vec3(1, 0, 0.05f)));
  EXPECT_NEAR(centre.x, 0.8f, 1e-5f);
  EXPECT_LT(left.x + left.y + left.z, 2.0f);
  EXPECT_GT(left.x - left.z, right.x - right.z) << "the lit side's rim is warmer";
}

TEST(Rotate, TurnsTheLightAboutTheViewAxis) {
  SphereMap m = gradient_map(256, Parameterization::orthographic);
  const glm::vec3 before = m.lookup(glm::normalize(glm::vec3(-0.5f, 0.6f, 0.62f)));
  rotate_about_view(m, 90.0f);
  // A counter-clockwise quarter turn takes (x, y) to (-y, x).
  const glm::vec3 after = m.lookup(glm::normalize(glm::vec3(-0.6f, -0.5f, 0.62f)));
  EXPECT_LT(glm::length(before - after), 0.02f);
}

TEST(Recolor, MovesTheToneAndKeepsTheShading) {
  SphereMap m = gradient_map(256, Parameterization::orthographic);
  const glm::vec3 target = parse_hex_color(monk_swatches()[7], "t");
  const glm::vec3 lit_before = m.lookup({-0.4f, 0.5f, 0.77f}), dark_before = m.lookup({0.6f, -0.6f, 0.53f});
  recolor(m, target);
  const glm::vec3 mean = linear_to_oklab(mean_color(m)), goal = linear_to_oklab(target);
  EXPECT_NEAR(mean.x, goal.x, 0.04f);
  EXPECT_NEAR(mean.y, goal.y, 0.03f);
  EXPECT_NEAR(mean.z, goal.z, 0.03f);
  const float lit = linear_to_oklab(m.lookup({-0.4f, 0.5f, 0.77f})).x,
              dark = linear_to_oklab(m.lookup({0.6f, -0.6f, 0.53f})).x;
  EXPECT_GT(lit, dark) << "shading structure kept";
  EXPECT_GT(linear_to_oklab(lit_before).x, linear_to_oklab(dark_before).x);
}

}  // namespace
}  // namespace airbrush
