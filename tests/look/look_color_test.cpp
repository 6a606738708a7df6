// A look's color, its image's specular layer and RGBK set, and its depth cue: read, written back, checked,
// and applied per part.
#include <gtest/gtest.h>

#include "../test_support.h"
#include "airbrush/core/error.h"
#include "airbrush/image/color.h"
#include "airbrush/image/image_io.h"
#include "airbrush/look/look.h"
#include "airbrush/look/look_map.h"
#include "airbrush/look/part_looks.h"

namespace airbrush {
namespace {

Look parsed(const std::string& text, const std::string& base = "") {
  return parse_look(nlohmann::json::parse(text), "look.json", base);
}

std::string color_error_of(const std::string& text) {
  try {
    parsed(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(LookColor, EveryFormRoundTrips) {
  for (const std::string color :
       {R"("#3366cc")", R"("monk-7")", R"("vertex")", R"("texture")",
        R"({"stops": [{"color": "#202050", "t": 0}, {"color": "#f0c090", "t": 1}]})"}) {
    SCOPED_TRACE(color);
    const Look look = parsed(R"({"shading": {"color": )" + color + "}}");
    EXPECT_NE(look.color.source, SurfaceColor::Source::none);
    EXPECT_EQ(parse_look(nlohmann::json::parse(look_text(look)), "again", ""), look);
  }
  EXPECT_EQ(parsed(R"({"shading": {"color": "monk-7"}})").color.color,
            parse_hex_color(monk_swatches()[6], "test"))
      << "a Monk preset is its swatch";
  EXPECT_EQ(parsed(R"({"shading": {"color": null}})").color.source, SurfaceColor::Source::none);
  EXPECT_EQ(default_look().color.source, SurfaceColor::Source::none) << "white by default";
}

TEST(LookColor, BadColorsNameTheirKey) {
  EXPECT_NE(color_error_of(R"({"shading": {"color": "teal"}})").find("shading.color"), std::string::npos);
  EXPECT_NE(color_error_of(R"({"shading": {"color": 3}})").find("shading.color"), std::string::npos);
  EXPECT_NE(color_error_of(R"({"shading": {"color": {"stops": [{"color": "#000000", "t": 0}]}}})")
                .find("at least two"),
            std::string::npos);
  EXPECT_NE(color_error_of(R"({"shading": {"color": {"colors": []}}})").find("stops"), std::string::npos);
}

TEST(LookColor, APartRuleSetsItsOwnColor) {
  const Look look = parsed(R"({"shading": {"color": "#d0a080"}, "parts": [
      {"match": "eyes*", "shading": {"color": "#304060"}}, {"match": "hair", "lines": {"crease_degrees": 20}}]})");
  const PartLooks looks = part_looks(look, {MeshPart{"skin"}, MeshPart{"eyes_left"}, MeshPart{"hair"}});
  EXPECT_EQ(looks.looks[looks.look_of[0]].color.color, parse_hex_color("#d0a080", "t"));
  EXPECT_EQ(looks.looks[looks.look_of[1]].color.color, parse_hex_color("#304060", "t"));
  EXPECT_EQ(looks.looks[looks.look_of[2]].color.color, parse_hex_color("#d0a080", "t")) << "the look's own";
}

TEST(LookColor, AColoredPaletteKeepsItsHighlightsColor) {
  Look look = default_look();
  look.map_size = 64;
  const SphereMap plain = build_map(look);
  look.color = parse_surface_color("#4060a0", "test");
  const SphereMap tinted = build_map(look);
  EXPECT_EQ(tinted.layers(), MapLayers::one) << "a look's color is applied when the map is built";
  look.color = parse_surface_color("vertex", "test");
  EXPECT_EQ(build_map(look).layers(), MapLayers::diffuse_specular) << "the mesh's own colors: per pixel";
  // At the highlight's peak the red of a blue tint is the highlight's own (a tinted highlight would have
  // the tint's little red); away from it, much darker (diffuse times a dark blue).
  const float tint_red = parse_hex_color("#4060a0", "test").r;
  const glm::vec3 peak = glm::normalize(glm::normalize(look.light) + glm::vec3(0, 0, 1));
  EXPECT_GT(tinted.lookup(peak).r, 4.0f * tint_red * plain.lookup(peak).r);
  const glm::vec3 side = glm::normalize(glm::vec3(0.6f, -0.5f, 0.6f));
  EXPECT_LT(tinted.lookup(side).r, 0.5f * plain.lookup(side).r);
}

TEST(LookImage, ASpecularPaintingAndAnRgbkSetAreRead) {
  const Look look =
      parsed(R"({"shading": {"source": "image", "image": {"path": "a.png", "specular": "b.png"}}})", "/maps");
  EXPECT_EQ(look.image_specular_path, "/maps/b.png") << "resolved as the path is";
  EXPECT_EQ(parse_look(nlohmann::json::parse(look_text(look)), "again", ""), look);
  const Look rgbk =
      parsed(R"({"shading": {"source": "image", "image": {"path": "clay_r.png", "rgbk": true}}})");
  EXPECT_TRUE(rgbk.image_rgbk);
  EXPECT_NE(
      color_error_of(R"({"shading": {"image": {"path": "a_r.png", "rgbk": true, "specular": "s.png"}}})")
          .find("specular"),
      std::string::npos);
}

TEST(LookImage, BadLayerAndLoopSettingsNameTheirKey) {
  EXPECT_NE(color_error_of(R"({"shading": {"image": {"path": "a.png", "specular": 3}}})")
                .find("shading.image.specular"),
            std::string::npos);
  EXPECT_NE(color_error_of(R"({"shading": {"image": {"path": "a.png", "rgbk": "yes"}}})")
                .find("shading.image.rgbk"),
            std::string::npos);
  EXPECT_NE(color_error_of(R"({"lines": {"min_loop_pixels": -1}})").find("lines.min_loop_pixels"),
            std::string::npos);
  // A regions spec's specular artwork that is not there: the look's build names it.
  const auto dir = test::output_dir("look_specular_art");
  test::write_file(dir / "spec.json", R"({"art": "art.png", "specular_art": "gloss.png", "regions": [
      {"source": [[0, 0], [8, 0], [0, 8]], "target": [[0, 0, 1], [0.5, 0, 0.86], [0, 0.5, 0.86]]}]})");
  Image art(16, 16, glm::vec4(0.5f, 0.4f, 0.3f, 1.0f));
  write_image(art, (dir / "art.png").string());
  Look look = parsed(R"({"shading": {"source": "regions", "size": 32, "regions": {"spec": "spec.json"}}})",
                     dir.string());
  try {
    build_map(look);
    FAIL() << "the specular artwork is missing";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("gloss.png"), std::string::npos) << e.what();
  }
}

TEST(LookDepthCue, ReadsWritesAndChecksItsRange) {
  const Look look =
      parsed(R"({"depth_cue": {"by": "focus", "strength": 0.7, "near": 0.1, "far": 0.5, "focus": 0.3}})");
  EXPECT_EQ(look.depth_cue.by, DepthCue::By::focus);
  EXPECT_FLOAT_EQ(look.depth_cue.strength, 0.7f);
  EXPECT_EQ(parse_look(nlohmann::json::parse(look_text(look)), "again", ""), look);
  EXPECT_FALSE(default_look().depth_cue.enabled()) << "off by default";
  EXPECT_NE(color_error_of(R"({"depth_cue": {"near": 0.8, "far": 0.2}})").find("depth_cue.far"),
            std::string::npos);
  EXPECT_NE(color_error_of(R"({"depth_cue": {"by": "fog"}})").find("depth_cue.by"), std::string::npos);
  EXPECT_NE(color_error_of(R"({"depth_cue": {"strength": 2}})").find("depth_cue.strength"),
            std::string::npos);
  EXPECT_EQ(map_inputs(look), map_inputs(default_look())) << "the cue is drawn, not built into the map";
}

}  // namespace
}  // namespace airbrush
