#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "../test_support.h"
#include "airbrush/core/error.h"
#include "airbrush/image/image_io.h"
#include "airbrush/shading/regions_builder.h"

#include <tbb/task_arena.h>

#include <cstring>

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

// A painting with a color gradient and eight overlapping regions spread over the hemisphere, some crossing
// the map's middle rows, with every mapping and correspondence.
struct Capture {
  Image art{300, 200};
  std::vector<Region> regions;
  Capture() {
    for (int y = 0; y < art.height; ++y)
      for (int x = 0; x < art.width; ++x)
        art.at(x, y) = {x / 300.0f, y / 200.0f, 0.5f + 0.4f * std::sin(0.05f * (x + y)), 1.0f};
    for (int i = 0; i < 8; ++i) {
      const float a = 6.2831853f * i / 8, b = a + 1.1f;
      Region r;
      const glm::vec2 o(10.0f + 35.0f * i, 10.0f + 12.0f * i);
      r.source = {o, o + glm::vec2(90, 5), o + glm::vec2(-5, 100)};
      r.target = {glm::normalize(glm::vec3(0.1f, 0.05f, 1)),
                  glm::normalize(glm::vec3(std::cos(a), std::sin(a), 0.2f)),
                  glm::normalize(glm::vec3(std::cos(b), std::sin(b), 0.4f))};
      r.mapping = i % 3 == 0 ? RegionMapping::planar : RegionMapping::spherical;
      r.rotate = i % 3;
      r.flip = i % 2 == 1;
      regions.push_back(r);
    }
  }
};

bool same_pixels(const SphereMap& a, const SphereMap& b) {
  return a.image.width == b.image.width && a.image.pixels.size() == b.image.pixels.size() &&
         std::memcmp(a.image.pixels.data(), b.image.pixels.data(),
                     a.image.pixels.size() * sizeof(glm::vec4)) == 0;
}

TEST(Regions, BuildIsTheSameOnAnyNumberOfThreadsAndWithAReusedBuilder) {
  const Capture c;
  for (Parameterization p : {Parameterization::orthographic, Parameterization::equal_area}) {
    const SphereMap reference = from_regions(c.art, c.regions, 200, p);
    for (int threads : {1, 2, 3, 7}) {
      SphereMap m;
      tbb::task_arena(threads).execute([&] { m = from_regions(c.art, c.regions, 200, p); });
      EXPECT_TRUE(same_pixels(m, reference)) << threads << " threads";
    }
    // One builder and one map, rebuilt at other sizes and with other regions in between, as in the studio.
    RegionsBuilder builder;
    SphereMap m;
    builder.build(c.art, c.regions, 333, p, m);
    builder.build(c.art, {c.regions[2]}, 200, p, m);
    builder.build(c.art, c.regions, 200, p, m);
    EXPECT_TRUE(same_pixels(m, reference));
  }
}

TEST(Regions, SplatMatchesAPlainSerialSplatOfEveryPixel) {
  // The reference: every art pixel whose centre is inside a source triangle or on its edge, splatted one by
  // one. The triangles' integer corners put many pixel centres exactly on edges.
  const Capture c;
  const int size = 160;
  SampleGrid grid(size, size);
  for (const Region& r : c.regions) {
    const glm::vec2 a = r.source[0], b = r.source[1], d = r.source[2];
    const float area = (b.x - a.x) * (d.y - a.y) - (b.y - a.y) * (d.x - a.x);
    for (int y = 0; y < c.art.height; ++y)
      for (int x = 0; x < c.art.width; ++x) {
        const glm::vec2 q(x + 0.5f, y + 0.5f);
        const float w0 = ((b.x - q.x) * (d.y - q.y) - (b.y - q.y) * (d.x - q.x)) / area;
        const float w1 = ((d.x - q.x) * (a.y - q.y) - (d.y - q.y) * (a.x - q.x)) / area;
        const float w2 = 1.0f - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        const glm::vec3 t0 = r.target[r.target_of(0)], t1 = r.target[r.target_of(1)],
                        t2 = r.target[r.target_of(2)];
        glm::vec3 n;
        if (r.mapping == RegionMapping::spherical) {
          n = glm::normalize(w0 * t0 + w1 * t1 + w2 * t2);
        } else {
          const glm::vec2 e = w0 * glm::vec2(t0) + w1 * glm::vec2(t1) + w2 * glm::vec2(t2);
          n = glm::vec3(e, std::sqrt(std::max(0.0f, 1.0f - glm::dot(e, e))));
        }
        const glm::vec2 uv = to_uv(Parameterization::orthographic, n);
        grid.splat(uv.x * size, uv.y * size, glm::vec3(c.art.at(x, y)));
      }
  }
  std::vector<glm::vec3> expected = push_pull(grid);
  const SphereMap m = from_regions(c.art, c.regions, size, Parameterization::orthographic);
  double error = 0.0;
  float worst = 0.0f;
  int count = 0;
  for_each_disk_texel(size, Parameterization::orthographic, [&](int x, int y, const glm::vec3&) {
    const float e = glm::length(glm::vec3(m.image.at(x, y)) - expected[std::size_t(y) * size + x]);
    error += e;
    worst = std::max(worst, e);
    ++count;
  });
  // The same samples (those on an edge included), added up in another order.
  EXPECT_LT(error / count, 1e-5);
  EXPECT_LT(worst, 1e-4f);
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
