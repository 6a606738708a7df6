// Colors applied to maps: a one-layer map tinted in OKLab keeps its lightness structure and takes the
// tint's hue and chroma; two-layer and RGBK maps by their formulas; gradients; map files with layers.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include <glm/geometric.hpp>

#include "../test_support.h"
#include "airbrush/core/error.h"
#include "airbrush/image/color.h"
#include "airbrush/image/exr_layers.h"
#include "airbrush/image/image_io.h"
#include "airbrush/shading/lit_sphere.h"
#include "airbrush/shading/map_color.h"
#include "airbrush/shading/map_file.h"
#include "airbrush/shading/palette.h"
#include "airbrush/shading/post.h"

namespace airbrush {
namespace {

// CIE L*a*b* (D65) of a linear sRGB color.
glm::dvec3 cielab(const glm::vec3& linear) {
  const glm::dvec3 c = glm::max(glm::dvec3(linear), glm::dvec3(0.0));
  const double x = (0.4124564 * c.r + 0.3575761 * c.g + 0.1804375 * c.b) / 0.95047;
  const double y = 0.2126729 * c.r + 0.7151522 * c.g + 0.0721750 * c.b;
  const double z = (0.0193339 * c.r + 0.1191920 * c.g + 0.9503041 * c.b) / 1.08883;
  const auto f = [](double t) {
    return t > 216.0 / 24389.0 ? std::cbrt(t) : (24389.0 / 27.0 * t + 16.0) / 116.0;
  };
  return {116.0 * f(y) - 16.0, 500.0 * (f(x) - f(y)), 200.0 * (f(y) - f(z))};
}

// CIEDE2000 (Sharma, Wu, Dalal 2005).
double delta_e_2000(const glm::dvec3& lab1, const glm::dvec3& lab2) {
  const double pi = std::numbers::pi, deg = pi / 180.0;
  const double c1 = std::hypot(lab1.y, lab1.z), c2 = std::hypot(lab2.y, lab2.z), cm = 0.5 * (c1 + c2);
  const double g = 0.5 * (1.0 - std::sqrt(std::pow(cm, 7) / (std::pow(cm, 7) + std::pow(25.0, 7))));
  const double a1 = (1.0 + g) * lab1.y, a2 = (1.0 + g) * lab2.y;
  const double cp1 = std::hypot(a1, lab1.z), cp2 = std::hypot(a2, lab2.z);
  const auto hue = [&](double b, double a) {
    if (a == 0.0 && b == 0.0) return 0.0;
    const double h = std::atan2(b, a) / deg;
    return h < 0 ? h + 360.0 : h;
  };
  const double h1 = hue(lab1.z, a1), h2 = hue(lab2.z, a2);
  const double dl = lab2.x - lab1.x, dc = cp2 - cp1;
  double dh = 0.0;
  if (cp1 * cp2 != 0.0)
    dh = std::abs(h2 - h1) <= 180.0 ? h2 - h1 : (h2 <= h1 ? h2 - h1 + 360.0 : h2 - h1 - 360.0);
  const double dhh = 2.0 * std::sqrt(cp1 * cp2) * std::sin(0.5 * dh * deg);
  const double lm = 0.5 * (lab1.x + lab2.x), cpm = 0.5 * (cp1 + cp2);
  double hm = h1 + h2;
  if (cp1 * cp2 != 0.0)
    hm = std::abs(h1 - h2) <= 180.0 ? 0.5 * (h1 + h2)
                                    : (h1 + h2 < 360.0 ? 0.5 * (h1 + h2 + 360.0) : 0.5 * (h1 + h2 - 360.0));
  const double t = 1.0 - 0.17 * std::cos((hm - 30.0) * deg) + 0.24 * std::cos(2.0 * hm * deg) +
                   0.32 * std::cos((3.0 * hm + 6.0) * deg) - 0.20 * std::cos((4.0 * hm - 63.0) * deg);
  const double sl = 1.0 + 0.015 * (lm - 50.0) * (lm - 50.0) / std::sqrt(20.0 + (lm - 50.0) * (lm - 50.0));
  const double sc = 1.0 + 0.045 * cpm, sh = 1.0 + 0.015 * cpm * t;
  const double rt = -2.0 * std::sqrt(std::pow(cpm, 7) / (std::pow(cpm, 7) + std::pow(25.0, 7))) *
                    std::sin(60.0 * std::exp(-std::pow((hm - 275.0) / 25.0, 2)) * deg);
  return std::sqrt(std::pow(dl / sl, 2) + std::pow(dc / sc, 2) + std::pow(dhh / sh, 2) +
                   rt * (dc / sc) * (dhh / sh));
}

TEST(DeltaE2000, MatchesSharmasTestPairs) {
  EXPECT_NEAR(delta_e_2000({50.0, 2.6772, -79.7751}, {50.0, 0.0, -82.7485}), 2.0425, 1e-4);
  EXPECT_NEAR(delta_e_2000({50.0, 2.5, 0.0}, {73.0, 25.0, -18.0}), 27.1492, 1e-4);
}

// The correlation of the maps' L* over their disks, and the mean of `map` (by solid angle) in CIELAB.
double lightness_correlation(const SphereMap& a, const SphereMap& b) {
  const DiskLayout& d = disk_layout(a.size(), a.parameterization);
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  const double n = double(d.inside.size());
  for (const std::uint32_t i : d.inside) {
    const double la = cielab(glm::vec3(a.image.pixels[i])).x, lb = cielab(glm::vec3(b.image.pixels[i])).x;
    sa += la, sb += lb, saa += la * la, sbb += lb * lb, sab += la * lb;
  }
  return (sab / n - sa / n * sb / n) / std::sqrt((saa / n - sa * sa / n / n) * (sbb / n - sb * sb / n / n));
}

TEST(MapColor, ATintedSkinMapKeepsItsLightnessAndTakesTheTintsHueAndChroma) {
  const auto path = test::shared_data() / "matcaps" / "blender" / "skin.png";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "needs ../shared/data (" << path << ")";
  const Image painting = read_image(path.string());
  const SphereMap skin =
      from_lit_sphere(painting, find_disk(painting, "skin"), 256, Parameterization::orthographic, "skin");
  for (const std::string tint : {"#3b6fb6", "monk-9", "#6a9a3a", "monk-2"}) {
    SCOPED_TRACE(tint);
    const SurfaceColor color = parse_surface_color(tint, "test");
    const SphereMap tinted = colored_map(skin, color);
    const double correlation = lightness_correlation(skin, tinted);
    EXPECT_GE(correlation, 0.99) << "the map's value structure";
    // The mean's hue and chroma against the tint's, at one lightness.
    glm::dvec3 mean = cielab(mean_color(tinted)), goal = cielab(color.color);
    goal.x = mean.x;
    const double de = delta_e_2000(mean, goal);
    EXPECT_LE(de, 2.0) << "mean " << mean.y << "," << mean.z << " tint " << goal.y << "," << goal.z;
    std::cout << "tint " << tint << ": L* correlation " << correlation << ", mean hue/chroma dE2000 " << de
              << "\n";
  }
}

TEST(MapColor, NoColorLeavesAOneLayerMapAsItIsAndFlattensLayers) {
  const PaletteParams palette = preset_palette("monk-4", "test");
  const glm::vec3 light = glm::normalize(glm::vec3(-1, 1, 1));
  const SphereMap one = from_palette(palette, light, 64, Parameterization::orthographic);
  const SphereMap two =
      from_palette(palette, light, 64, Parameterization::orthographic, "test", MapLayers::diffuse_specular);
  EXPECT_EQ(colored_map(one, {}).image.pixels, one.image.pixels);
  const SphereMap flat = colored_map(two, {});
  EXPECT_EQ(flat.layers(), MapLayers::one);
  float worst = 0.0f;
  for (std::size_t i = 0; i < flat.image.pixels.size(); ++i)
    worst = std::max(worst, glm::length(flat.image.pixels[i] - one.image.pixels[i]));
  EXPECT_LT(worst, 1e-5f) << "diffuse + specular is the one-layer palette";
}

TEST(MapColor, AGradientFollowsTheMapsLightness) {
  const SphereMap map = make_sphere_map(64, Parameterization::orthographic, [](const glm::vec3& n) {
    return glm::vec3(0.05f + 0.8f * std::max(n.x, 0.0f));
  });
  SurfaceColor gradient{SurfaceColor::Source::gradient,
                        glm::vec3(1.0f),
                        {{parse_hex_color("#2040c0", "t"), 0.0f}, {parse_hex_color("#f0a020", "t"), 1.0f}}};
  const SphereMap out = colored_map(map, gradient);
  const glm::vec3 dark = out.lookup(glm::normalize(glm::vec3(-1, 0, 0.2f)));
  const glm::vec3 light = out.lookup(glm::normalize(glm::vec3(1, 0, 0.2f)));
  EXPECT_GT(dark.b, dark.r) << "the darkest texels take the first stop's hue (blue)";
  EXPECT_GT(light.r, light.b) << "the lightest the last's (orange)";
  EXPECT_GE(lightness_correlation(map, out), 0.99);
}

TEST(MapFile, ATwoLayerMapRoundTripsThroughAMultilayerExr) {
  const auto dir = test::output_dir("map_file");
  SphereMap two = from_palette(preset_palette("monk-3", "test"), glm::normalize(glm::vec3(-1, 1, 1)), 64,
                               Parameterization::orthographic, "test", MapLayers::diffuse_specular);
  const std::string path = (dir / "two.exr").string();
  write_map(two, path);
  const std::vector<ExrLayer> layers = read_exr_layers(path, kMaxImagePixels);
  ASSERT_EQ(layers.size(), 2u);
  EXPECT_EQ(layers[0].name, "diffuse");
  EXPECT_EQ(layers[1].name, "specular");
  const SphereMap back = read_map(path, Parameterization::orthographic);
  ASSERT_EQ(back.layers(), MapLayers::diffuse_specular);
  for (std::size_t l = 0; l < 2; ++l)
    for (std::size_t i = 0; i < two.image.pixels.size(); ++i)
      for (int k = 0; k < 4; ++k)
        ASSERT_NEAR(back.layer(l).pixels[i][k], two.layer(l).pixels[i][k],
                    1e-3f * std::max(1.0f, two.layer(l).pixels[i][k]))
            << "half floats keep 11 bits";
  EXPECT_THROW(write_map(two, (dir / "two.png").string()), Error) << "a PNG holds one layer";
}

TEST(MapFile, BlenderStyleLayerNamesAreFound) {
  // Blender's compositor writes a view layer's passes as "ViewLayer.diffuse.R"; its matcap reader looks for
  // the passes by name, as read_painting does.
  const auto dir = test::output_dir("map_file_blender");
  Image d(16, 16, glm::vec4(0.5f, 0.4f, 0.3f, 1.0f)), s(16, 16, glm::vec4(0.1f, 0.1f, 0.1f, 1.0f));
  const std::string path = (dir / "matcap.exr").string();
  write_exr_layers({{"View Layer.Diffuse", &d}, {"View Layer.Specular", &s}}, path);
  const PaintedLayers painted = read_painting(path);
  ASSERT_EQ(painted.layers, MapLayers::diffuse_specular);
  EXPECT_NEAR(painted.images[0].pixels[0].r, 0.5f, 1e-3f);
  EXPECT_NEAR(painted.images[1].pixels[0].g, 0.1f, 1e-3f);
  write_exr_layers({{"diffuse", &d}}, path);
  try {
    read_painting(path);
    FAIL() << "a diffuse layer alone";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("has diffuse"), std::string::npos) << e.what();
  }
}

TEST(MapFile, AnRgbkSetIsReadFromAnyOfItsFourNames) {
  const auto dir = test::output_dir("map_file_rgbk");
  for (const char c : {'r', 'g', 'b', 'k'}) {
    Image image(32, 32,
                glm::vec4(c == 'r' ? 0.8f : 0.1f, c == 'g' ? 0.8f : 0.1f, c == 'b' ? 0.8f : 0.1f, 1.0f));
    write_image(image, (dir / (std::string("clay_") + c + ".png")).string());
  }
  const SphereMap map = read_map((dir / "clay_g.png").string(), Parameterization::orthographic, true);
  ASSERT_EQ(map.layers(), MapLayers::rgbk);
  EXPECT_NEAR(map.layer(1).pixels[0].r, srgb_to_linear(std::round(linear_to_srgb(0.8f) * 255) / 255), 1e-4f)
      << "R second";
  std::filesystem::remove(dir / "clay_b.png");
  EXPECT_THROW(read_rgbk((dir / "clay_r.png").string()), Error) << "one missing";
  EXPECT_THROW(read_rgbk((dir / "clay.png").string()), Error) << "not an RGBK name";
}

}  // namespace
}  // namespace airbrush
