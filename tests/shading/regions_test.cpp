#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "../test_support.h"
#include "airbrush/core/error.h"
#include "airbrush/image/image_io.h"
#include "airbrush/shading/regions.h"

namespace airbrush {
namespace {

TEST(Regions, FlatSourceTriangleGivesItsColorAcrossTheSphericalTriangle) {
  Image art(100, 100, glm::vec4(0.1f, 0.1f, 0.1f, 1.0f));
  const glm::vec3 skin(0.8f, 0.5f, 0.35f);
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x)
      if (x + y < 90) art.at(x, y) = glm::vec4(skin, 1.0f);
  Region r;
  r.source = {glm::vec2(5, 5), glm::vec2(80, 5), glm::vec2(5, 80)};
  r.target = {glm::normalize(glm::vec3(-0.6f, 0.6f, 0.5f)), glm::normalize(glm::vec3(0.6f, 0.5f, 0.6f)),
              glm::normalize(glm::vec3(-0.5f, -0.6f, 0.6f))};
  for (RegionMapping mapping : {RegionMapping::spherical, RegionMapping::planar})
    for (Parameterization p : {Parameterization::orthographic, Parameterization::equal_angle}) {
      r.mapping = mapping;
      const SphereMap m = from_regions(art, {r}, 256, p);
      // The whole disk is filled, and the inside of the spherical triangle has exactly the flat color.
      int inside = 0;
      for_each_disk_texel(256, p, [&](int x, int y, const glm::vec3& n) {
        const glm::vec3 c(m.image.at(x, y));
        ASSERT_TRUE(std::isfinite(c.x + c.y + c.z));
        ASSERT_GT(c.x, 0.0f);
        const glm::vec3 centre = glm::normalize(r.target[0] + r.target[1] + r.target[2]);
        if (glm::dot(n, centre) > 0.97f) {
          EXPECT_LT(glm::length(c - skin), 1e-3f);
          ++inside;
        }
      });
      EXPECT_GT(inside, 100);
    }
}

TEST(Regions, VertexOrderCanBeRotatedAndFlipped) {
  Region r;
  r.rotate = 1;
  EXPECT_EQ(r.target_of(0), 1);
  EXPECT_EQ(r.target_of(2), 0);
  r.flip = true;
  r.rotate = 0;
  EXPECT_EQ(r.target_of(0), 0);
  EXPECT_EQ(r.target_of(1), 2);
  EXPECT_EQ(r.target_of(2), 1);
}

TEST(Regions, SpecErrorsNameTheJsonPath) {
  auto error_of = [](const std::string& text) {
    try {
      parse_regions_spec(nlohmann::json::parse(text), "spec.json", "");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string tri = R"("source": [[0,0],[50,0],[0,50]], "target": [[0,0,1],[0.6,0,0.8],[0,0.6,0.8]])";
  EXPECT_EQ(error_of(R"({"art": "a.png", "regions": [{)" + tri + "}]}"), "no error");
  EXPECT_EQ(error_of(R"({"regions": [{)" + tri + "}]}"), "spec.json: art: missing");
  EXPECT_EQ(error_of(R"({"art": "a.png", "colour": 1, "regions": [{)" + tri + "}]}"),
            "spec.json: colour: unknown key");
  EXPECT_EQ(error_of(R"({"art": "a.png", "regions": [{)" + tri + R"(, "maping": "planar"}]})"),
            "spec.json: regions[0].maping: unknown key");
  EXPECT_EQ(
      error_of(
          R"({"art": "a.png", "regions": [{"source": [[0,0],[50,0],[100,0]], "target": [[0,0,1],[0.6,0,0.8],[0,0.6,0.8]]}]})"),
      "spec.json: regions[0].source: degenerate triangle (area under half a pixel)");
  EXPECT_EQ(
      error_of(
          R"({"art": "a.png", "regions": [{"source": [[0,0],[50,0],[0,50]], "target": [[0,0,1],[0.6,0,-0.8],[0,0.6,0.8]]}]})"),
      "spec.json: regions[0].target[1]: below the horizon (z < 0)");
  EXPECT_EQ(
      error_of(
          R"({"art": "a.png", "regions": [{"source": [[0,0],[50,0],[0,50]], "target": [[0,0,1],[0,0,1],[0,0.6,0.8]]}]})"),
      "spec.json: regions[0].target: degenerate spherical triangle");
  EXPECT_EQ(
      error_of(
          R"({"art": "a.png", "regions": [{"source": [[0,0],[50,0]], "target": [[0,0,1],[0.6,0,0.8],[0,0.6,0.8]]}]})"),
      "spec.json: regions[0].source: expected 3 points");
  EXPECT_EQ(error_of(R"({"art": "a.png", "version": 2, "regions": []})"),
            "spec.json: version: unsupported version 2 (this airbrush reads 1)");
  EXPECT_EQ(error_of(R"({"art": 5, "regions": []})"), "spec.json: art: expected a string");
  // The spec round-trips through JSON.
  const RegionsSpec spec = parse_regions_spec(
      nlohmann::json::parse(R"({"art": "a.png", "regions": [{)" + tri + "}]}"), "spec.json", "/tmp/x");
  EXPECT_EQ(spec.art_path, "/tmp/x/a.png");
  const RegionsSpec again = parse_regions_spec(to_json(spec), "again", "/tmp/x");
  EXPECT_EQ(again.regions.size(), 1u);
  EXPECT_EQ(again.regions[0].source[1], spec.regions[0].source[1]);
}

TEST(Regions, CaptureFromARealPainting) {
  AIRBRUSH_REQUIRE_SHARED_DATA();
  // Vermeer's Girl with a Pearl Earring: lit cheek and forehead, the shadowed side of the face, and the dark
  // background behind the neck, placed where such light would fall on a sphere lit from the upper left.
  const std::string art_path = (test::shared_data() / "art/vermeer_girl_with_a_pearl_earring.jpg").string();
  const Image art = read_image(art_path);
  const std::string spec_text = R"({"version": 1, "art": ")" + art_path + R"(", "size": 256, "regions": [
    {"source": [[430,520],[520,520],[470,640]], "target": [[-0.45,0.6,0.66],[0.1,0.5,0.86],[-0.3,0.1,0.95]]},
    {"source": [[600,560],[660,600],[610,700]], "target": [[0.5,0.1,0.86],[0.85,-0.1,0.52],[0.45,-0.45,0.77]]},
    {"source": [[100,900],[220,900],[150,1050]], "target": [[0.3,-0.85,0.43],[0.8,-0.55,0.24],[0.55,-0.8,0.24]]}]})";
  const RegionsSpec spec = parse_regions_spec(nlohmann::json::parse(spec_text), "vermeer.json", "");
  const SphereMap m = from_regions(art, spec.regions, spec.size, spec.parameterization);
  // Each spherical triangle's centre takes the mean color of its source triangle's middle.
  for (const Region& r : spec.regions) {
    const glm::vec2 s = (r.source[0] + r.source[1] + r.source[2]) / 3.0f;
    glm::vec3 mean(0.0f);
    for (int dy = -3; dy <= 3; ++dy)
      for (int dx = -3; dx <= 3; ++dx) mean += glm::vec3(art.at(int(s.x) + dx, int(s.y) + dy)) / 49.0f;
    const glm::vec3 got = m.lookup(glm::normalize(r.target[0] + r.target[1] + r.target[2]));
    EXPECT_LT(glm::length(got - mean), 0.1f);
  }
  // The lit side is lighter than the shadow side, as in the painting.
  const glm::vec3 lit = m.lookup(glm::normalize(glm::vec3(-0.2f, 0.4f, 0.9f)));
  const glm::vec3 dark = m.lookup(glm::normalize(glm::vec3(0.6f, -0.7f, 0.3f)));
  EXPECT_GT(lit.x + lit.y + lit.z, 2.0f * (dark.x + dark.y + dark.z));
}

}  // namespace
}  // namespace airbrush
