#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "../test_support.h"
#include "airbrush/core/error.h"
#include "airbrush/image/image_io.h"
#include "airbrush/shading/lit_sphere.h"

namespace airbrush {
namespace {

// Pastes the inscribed disk of `matcap` (scaled to radius r) at (cx, cy) on a canvas of a uniform color, with
// small "labels" in the corners, as a scan of a painted sphere would have.
Image paste_on_canvas(const Image& matcap, int w, int h, Circle c, glm::vec3 background) {
  Image canvas(w, h, glm::vec4(background, 1.0f));
  const int labels[4][2] = {{4, 4}, {w - 40, 6}, {5, h - 20}, {w - 36, h - 18}};
  for (auto& l : labels)
    for (int y = l[1]; y < l[1] + 12; ++y)
      for (int x = l[0]; x < l[0] + 30; ++x)
        if ((x / 3 + y / 4) % 2) canvas.at(x, y) = {0.02f, 0.02f, 0.03f, 1.0f};
  const float mr = 0.5f * matcap.width;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float dx = x + 0.5f - c.cx, dy = y + 0.5f - c.cy;
      const float d = std::sqrt(dx * dx + dy * dy);
      const float coverage = std::clamp(c.r - d + 0.5f, 0.0f, 1.0f);
      if (coverage <= 0) continue;
      // Sample slightly inside the matcap's own rim, whose outermost pixels blend with its background.
      const float s = (mr - 1.5f) / c.r;
      const glm::vec3 col(matcap.sample({mr + dx * s, mr + dy * s}));
      canvas.at(x, y) = glm::vec4(glm::mix(background, col, coverage), 1.0f);
    }
  return canvas;
}

TEST(LitSphere, FindsRealMatcapsPlacedOffCentreWithinOnePixel) {
  AIRBRUSH_REQUIRE_SHARED_DATA();
  const auto data = test::shared_data() / "matcaps";
  const char* names[] = {"makehuman/skinmat_caucasian.png",
                         "makehuman/skinmat_african.png",
                         "blender/skin.png",
                         "blender/clay_studio.png",
                         "blender/jade.png",
                         "blender/toon.png"};
  const Circle placements[] = {{231.3f, 190.8f, 120.0f}, {420.0f, 260.5f, 160.2f}, {300.7f, 330.0f, 201.5f}};
  const glm::vec3 backgrounds[] = {{0.9f, 0.9f, 0.88f}, {0.05f, 0.3f, 0.1f}, {0.8f, 0.85f, 0.95f}};
  int case_no = 0;
  for (const char* name : names) {
    const Image matcap = read_image((data / name).string());
    for (int k = 0; k < 3; ++k, ++case_no) {
      const Circle truth = placements[(case_no + k) % 3];
      const Image canvas = paste_on_canvas(matcap, 640, 560, truth, backgrounds[(case_no + 2 * k) % 3]);
      const Circle found = find_disk(canvas, name);
      EXPECT_NEAR(found.cx, truth.cx, 1.0f) << name << " case " << k;
      EXPECT_NEAR(found.cy, truth.cy, 1.0f) << name << " case " << k;
      EXPECT_NEAR(found.r, truth.r, 1.0f) << name << " case " << k;
    }
  }
}

TEST(LitSphere, ResamplesThePaintedSphere) {
  // A painted sphere whose color encodes the normal: the map must give each normal its own color back.
  const Circle c{90.0f, 70.0f, 50.0f};
  Image painting(200, 150, glm::vec4(1.0f));
  for (int y = 0; y < 150; ++y)
    for (int x = 0; x < 200; ++x) {
      const float nx = (x + 0.5f - c.cx) / c.r, ny = -(y + 0.5f - c.cy) / c.r;
      if (nx * nx + ny * ny < 1.0f) painting.at(x, y) = {0.5f + 0.5f * nx, 0.5f + 0.5f * ny, 0.0f, 1.0f};
    }
  for (Parameterization p : {Parameterization::orthographic, Parameterization::equal_area}) {
    const SphereMap m = from_lit_sphere(painting, std::nullopt, 128, p, "painting");
    for (glm::vec3 n : {glm::vec3(0, 0, 1), glm::normalize(glm::vec3(0.5f, -0.3f, 0.6f)),
                        glm::normalize(glm::vec3(-0.7f, 0.6f, 0.2f))}) {
      const glm::vec3 got = m.lookup(n);
      EXPECT_NEAR(got.x, 0.5f + 0.5f * n.x, 0.03f);
      EXPECT_NEAR(got.y, 0.5f + 0.5f * n.y, 0.03f);
    }
  }
  EXPECT_THROW(from_lit_sphere(painting, Circle{10, 10, 50}, 64, Parameterization::orthographic, "p"), Error);
  EXPECT_THROW(find_disk(Image(200, 100, glm::vec4(0.5f)), "flat"), Error);
}

}  // namespace
}  // namespace airbrush
