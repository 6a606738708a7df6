#include <gtest/gtest.h>

#include <regex>

#include <glm/geometric.hpp>

#include "../test_support.h"
#include "airbrush/core/error.h"
#include "airbrush/image/color.h"
#include "airbrush/image/image_io.h"
#include "airbrush/look/look.h"
#include "airbrush/look/look_map.h"
#include "airbrush/look/part_looks.h"

namespace airbrush {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_look(nlohmann::json::parse(text), "look.json", "");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(Look, DefaultRoundTripsThroughJson) {
  const Look look = default_look();
  const nlohmann::json j = to_json(look);
  const Look back = parse_look(j, "default", "");
  EXPECT_EQ(to_json(back), j);
  EXPECT_TRUE(back.post.rim.has_value());
  EXPECT_EQ(back.palette.stops.size(), 3u);
  EXPECT_EQ(j["version"], Look::kVersion);
  EXPECT_TRUE(back.strokes.smooth_contours);
}

TEST(Look, FilesAreWrittenAsPeopleWriteThem) {
  Look look = default_look();
  look.lines[0].width = 2.7182817f;  // a float with no short decimal: still read back exactly
  look.light = glm::normalize(glm::vec3(-0.3f, 0.7f, 0.5f));
  const std::string text = look_text(look);
  EXPECT_NE(text.find("\"blur_pixels\": 0.8,"), std::string::npos) << text.substr(0, 400);
  // No number carries more digits than a float needs (9 significant digits).
  const std::regex long_number("[0-9]\\.[0-9]{10,}");
  EXPECT_FALSE(std::regex_search(text, long_number)) << text;
  // Reading order: version first, the light next, shading before lines; a style's fields as documented.
  auto at = [&](const char* key) { return text.find(std::string("\"") + key + "\""); };
  EXPECT_EQ(at("version"), 4u);
  EXPECT_LT(at("version"), at("light"));
  EXPECT_LT(at("light"), at("shading"));
  EXPECT_LT(at("shading"), at("lines"));
  const std::size_t ridge = at("ridge");
  const std::size_t enabled = text.find("\"enabled\"", ridge), color = text.find("\"color\"", ridge),
                    width = text.find("\"width\"", ridge), opacity = text.find("\"opacity\"", ridge),
                    softness = text.find("\"softness\"", ridge);
  EXPECT_TRUE(enabled < color && color < width && width < opacity && opacity < softness);
  // And it reads back to the same look, float for float.
  const Look back = parse_look(nlohmann::json::parse(text), "look.json", "");
  EXPECT_EQ(back.lines[0].width, look.lines[0].width);
  EXPECT_EQ(back.light, look.light);
  EXPECT_EQ(to_json(back), to_json(look));
  EXPECT_EQ(look_text(back), text);
}

TEST(Look, MapInputsLeaveOutWhatTheMapIsNotMadeFrom) {
  const Look a = default_look();
  Look b = a;
  b.line(LineKind::ridge).width += 1.0f, b.strokes.taper_pixels += 2.0f, b.blur_pixels += 1.0f;
  b.background.reset();
  EXPECT_EQ(map_inputs(a), map_inputs(b)) << "lines, blur and background do not make the map";
  // A look is its map's inputs and its DrawStyle, which is what the renderer is given.
  Look whole = map_inputs(b);
  static_cast<DrawStyle&>(whole) = b;
  EXPECT_EQ(whole, b);
  for (auto change : {+[](Look& l) { l.light.x += 0.1f; }, +[](Look& l) { l.palette.stops[0].t += 0.05f; },
                      +[](Look& l) { l.map_size = 256; }, +[](Look& l) { l.post.rim.reset(); }}) {
    Look c = a;
    change(c);
    EXPECT_NE(map_inputs(a), map_inputs(c));
  }
}

TEST(Look, AVersion1LookKeepsItsMeaningAndVersion2AddsStrokes) {
  // Version 1 drew polygonal silhouettes edge by edge: no hysteresis, no taper, no minimum length.
  Look v1 = parse_look(nlohmann::json::parse(R"({"version": 1, "lines": {"crease_degrees": 40}})"), "v1", "");
  EXPECT_FALSE(v1.strokes.smooth_contours);
  EXPECT_EQ(v1.strokes.crease_low_degrees, 40.0f);
  EXPECT_EQ(v1.strokes.taper_pixels, 0.0f);
  EXPECT_EQ(v1.strokes.min_length_pixels, 0.0f);
  // Saved again it is a version 2 look that means the same.
  const Look again = parse_look(to_json(v1), "again", "");
  EXPECT_EQ(to_json(again), to_json(v1));
  EXPECT_FALSE(again.strokes.smooth_contours);
  // Version 2 keys, and the low crease angle following a lower crease angle by default.
  const Look v2 = parse_look(nlohmann::json::parse(R"({"version": 2, "lines": {"crease_degrees": 30,
      "contours": "polygonal", "taper_pixels": 8, "min_length_pixels": 2, "warm_blend": 0.5}})"),
                             "v2", "");
  EXPECT_FALSE(v2.strokes.smooth_contours);
  EXPECT_EQ(v2.strokes.crease_low_degrees, 30.0f);
  EXPECT_EQ(v2.strokes.taper_pixels, 8.0f);
  EXPECT_EQ(v2.strokes.min_length_pixels, 2.0f);
  EXPECT_EQ(v2.strokes.warm_blend, 0.5f);
}

TEST(Look, BadStrokeSettingsNameTheFileAndKey) {
  EXPECT_EQ(error_of(R"({"lines": {"contours": "wiggly"}})"),
            "look.json: lines.contours: must be \"smooth\" or \"polygonal\"");
  EXPECT_EQ(error_of(R"({"lines": {"taper_pixels": -1}})"),
            "look.json: lines.taper_pixels: must be from 0.0000 to 10000.");
  EXPECT_EQ(error_of(R"({"lines": {"crease_low_degrees": 1e39}})").rfind("look.json: ", 0), 0u);
  EXPECT_EQ(error_of(R"({"lines": {"crease_degrees": 30, "crease_low_degrees": 40}})"),
            "look.json: lines.crease_low_degrees: must not exceed lines.crease_degrees");
  EXPECT_EQ(error_of(R"({"lines": {"min_length_pixels": "4"}})"),
            "look.json: lines.min_length_pixels: expected a number");
  EXPECT_EQ(error_of(R"({"lines": {"contour_profile": "outside"}})"),
            "look.json: lines.contour_profile: must be \"centred\" or \"inside\"");
  EXPECT_EQ(error_of(R"({"lines": {"curvature_threshold": 5, "curvature_low_threshold": 9}})"),
            "look.json: lines.curvature_low_threshold: must not exceed lines.curvature_threshold");
  for (const char* bad :
       {R"({"lines": {"width_by_depth": 3}})", R"({"lines": {"width_by_curvature": -1}})",
        R"({"lines": {"hidden_opacity": 2}})", R"({"lines": {"warm_blend": -0.1}})",
        R"({"lines": {"hidden_dash_pixels": -3}})", R"({"lines": {"hidden_dash_pixels": "6"}})",
        R"({"lines": {"suggestive_threshold": -1}})", R"({"lines": {"suggestive": {"width": -2}}})",
        R"({"lines": {"curvature_ridge": {"colour": "#ffffff"}}})"})
    EXPECT_EQ(error_of(bad).rfind("look.json: lines.", 0), 0u) << bad << ": " << error_of(bad);
  EXPECT_EQ(error_of(R"({"light": [0, 0, 0]})"), "look.json: light: must not be zero");
  EXPECT_EQ(error_of(R"({"light": [1, 2]})"), "look.json: light: expected [x, y, z]");
  // Version 1 has no stroke keys.
  EXPECT_EQ(error_of(R"({"version": 1, "lines": {"taper_pixels": 3}})"),
            "look.json: lines.taper_pixels: unknown key");
}

TEST(Look, StrictValidationNamesTheJsonPath) {
  EXPECT_EQ(error_of("{}"), "no error");
  EXPECT_EQ(error_of(R"({"colour": 1})"), "look.json: colour: unknown key");
  EXPECT_EQ(error_of(R"({"lines": {"ridge": {"widht": 2}}})"), "look.json: lines.ridge.widht: unknown key");
  EXPECT_EQ(error_of(R"({"lines": {"ridge": {"width": "2"}}})"),
            "look.json: lines.ridge.width: expected a number");
  EXPECT_EQ(error_of(R"({"lines": {"ridge": {"opacity": 3}}})"),
            "look.json: lines.ridge.opacity: must be from 0.0000 to 1.0000");
  EXPECT_EQ(error_of(R"({"shading": {"source": "photo"}})"),
            "look.json: shading.source: unknown shading source 'photo' (use palette, image or regions)");
  EXPECT_EQ(error_of(R"({"shading": {"source": "image"}})"),
            "look.json: shading.image.path: missing (the source is \"image\")");
  EXPECT_EQ(error_of(R"({"shading": {"palette": {"stops": [{"color": "#fff"}]}}})"),
            "look.json: shading.palette.stops[0].color: expected a color as #rrggbb, got '#fff'");
  EXPECT_EQ(error_of(R"({"version": 7})"),
            "look.json: version: unsupported version 7 (this airbrush reads 1 to 3)");
  EXPECT_EQ(error_of(R"({"background": 3})"),
            "look.json: background: expected \"#rrggbb\" or \"transparent\"");
  EXPECT_EQ(error_of(R"([1, 2])"), "look.json: the file: expected an object");
}

TEST(Look, SaveIsAtomicAndLoadResolvesPaths) {
  const auto dir = test::output_dir("look_io");
  Look look = default_look();
  look.source = ShadingSource::image;
  look.image_path = "paintings/sphere.png";
  save_look(look, (dir / "a.json").string());
  test::write_file(dir / "b.json",
                   R"({"shading": {"source": "image", "image": {"path": "paintings/sphere.png"}}})");
  const Look b = load_look((dir / "b.json").string());
  EXPECT_EQ(b.image_path, (dir / "paintings/sphere.png").string());
  EXPECT_THROW(load_look((dir / "missing.json").string()), Error);
  test::write_file(dir / "broken.json", "{\"lines\": ");
  try {
    load_look((dir / "broken.json").string());
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos);
  }
}

TEST(Look, SaveReplacesTheOldFileRatherThanWritingIntoIt) {
  const auto dir = test::output_dir("look_replace");
  test::expect_save_replaces(dir / "look.json",
                             [&] { save_look(default_look(), (dir / "look.json").string()); });
}

TEST(Look, BuildsItsMapFromEverySource) {
  Look look = default_look();
  look.map_size = 64;
  EXPECT_EQ(build_map(look).size(), 64);
  look.source = ShadingSource::image;
  look.image_path = "/nonexistent/sphere.png";
  EXPECT_THROW(build_map(look), Error);
  if (!test::shared_data().empty()) {
    look.image_path = (test::shared_data() / "matcaps/makehuman/skinmat_african.png").string();
    EXPECT_EQ(build_map(look).size(), 64);
  }
  // Regions: an artwork written here, its left half red and its right half blue, two triangles placed on
  // the left and right of the sphere; the map shows each color on its own side.
  const auto dir = test::output_dir("look_regions");
  Image art(64, 32, glm::vec4(0.8f, 0.05f, 0.05f, 1.0f));
  for (int y = 0; y < 32; ++y)
    for (int x = 32; x < 64; ++x) art.at(x, y) = glm::vec4(0.05f, 0.05f, 0.8f, 1.0f);
  write_image(art, (dir / "art.png").string());
  test::write_file(dir / "spec.json", R"({"version": 1, "art": "art.png", "regions": [
    {"source": [[2, 2], [30, 2], [2, 30]], "target": [[-0.9, 0.3, 0.3], [-0.3, 0.3, 0.9], [-0.9, -0.3, 0.3]]},
    {"source": [[62, 2], [34, 2], [62, 30]], "target": [[0.9, 0.3, 0.3], [0.3, 0.3, 0.9], [0.9, -0.3, 0.3]]}]})");
  look.source = ShadingSource::regions;
  look.regions_path = (dir / "spec.json").string();
  look.post = {};
  const SphereMap regions = build_map(look);
  EXPECT_EQ(regions.size(), 64);
  const glm::vec3 left = regions.lookup(glm::normalize(glm::vec3(-0.6f, 0.1f, 0.5f)));
  const glm::vec3 right = regions.lookup(glm::normalize(glm::vec3(0.6f, 0.1f, 0.5f)));
  EXPECT_GT(left.x, 3.0f * left.z) << "red on the left";
  EXPECT_GT(right.z, 3.0f * right.x) << "blue on the right";
  look.regions_path = (dir / "missing.json").string();
  EXPECT_THROW(build_map(look), Error);
}

TEST(Look, PartRulesRoundTripAndOverrideOnlyWhatTheyName) {
  const Look look = parse_look(nlohmann::json::parse(R"({"version": 3, "parts": [
      {"match": "joint-*", "visible": false},
      {"match": "helper-?-eye", "shading": {"palette": {"preset": "monk-1"}}, "lines": {"ridge": {"width": 5}}},
      {"match": "Lips", "shading": {"rim": null}}]})"),
                               "look.json", "");
  ASSERT_EQ(look.parts.size(), 3u);
  EXPECT_FALSE(look.parts[0].visible);
  EXPECT_EQ(look.parts[1].match, "helper-?-eye");
  const Look eye = apply_rule(look, look.parts[1]);
  EXPECT_EQ(eye.palette, preset_palette("monk-1", "t"));
  EXPECT_EQ(eye.line(LineKind::ridge).width, 5.0f);
  EXPECT_EQ(eye.line(LineKind::ridge).color, look.line(LineKind::ridge).color)
      << "what the rule does not name";
  EXPECT_EQ(eye.post.rim, look.post.rim);
  EXPECT_EQ(eye.light, look.light) << "one light";
  EXPECT_FALSE(apply_rule(look, look.parts[2]).post.rim.has_value());
  // Written and read back as it was.
  const Look back = parse_look(to_json(look), "again", "");
  EXPECT_EQ(back, look);
  EXPECT_EQ(look_text(back), look_text(look));
}

TEST(Look, TheContourStylesOldNamesAreStillRead) {
  // contour_warm and contour_cool were silhouette_warm and silhouette_cool (the look key, the studio's
  // label), while the SVG layer said "contour warm": one name now, and the old keys still read.
  const Look old = parse_look(nlohmann::json::parse(R"({"version": 3, "lines": {
      "silhouette_warm": {"color": "#ff0000", "width": 5}, "silhouette_cool": {"opacity": 0.25}},
      "parts": [{"match": "eye*", "lines": {"silhouette_cool": {"width": 1}}}]})"),
                              "old", "");
  EXPECT_EQ(old.line(LineKind::contour_warm).color, parse_hex_color("#ff0000", "test"));
  EXPECT_EQ(old.line(LineKind::contour_warm).width, 5.0f);
  EXPECT_EQ(old.line(LineKind::contour_cool).opacity, 0.25f);
  const nlohmann::json saved = to_json(old);
  EXPECT_TRUE(saved["lines"].contains("contour_warm"));
  EXPECT_FALSE(saved["lines"].contains("silhouette_warm")) << "written with the one name";
  EXPECT_EQ(saved["parts"][0]["lines"], nlohmann::json::parse(R"({"contour_cool": {"width": 1}})"));
  EXPECT_EQ(to_json(parse_look(saved, "again", "")), saved);
  EXPECT_EQ(error_of(R"({"lines": {"silhouette_cool": {}, "contour_cool": {}}})"),
            "look.json: lines.silhouette_cool: the old name of contour_cool; give one of them");
}

TEST(Look, OlderVersionsLoadWithTheirMeaningAndBadRulesNameTheirPath) {
  // A version 2 look reads as it did: no rules, its own keys.
  const Look v2 =
      parse_look(nlohmann::json::parse(R"({"version": 2, "lines": {"crease_degrees": 30}})"), "v2", "");
  EXPECT_TRUE(v2.parts.empty());
  EXPECT_EQ(v2.crease_degrees, 30.0f);
  EXPECT_EQ(error_of(R"({"version": 2, "parts": []})"),
            "look.json: parts: part rules came with look version 3 (this look says version 2)");
  EXPECT_EQ(error_of(R"({"parts": {}})"), "look.json: parts: expected an array of part rules");
  EXPECT_EQ(error_of(R"({"parts": [{"visible": false}]})"), "look.json: parts[0].match: missing");
  EXPECT_EQ(error_of(R"({"parts": [{"match": "a"}, {"match": "b", "colour": 1}]})"),
            "look.json: parts[1].colour: unknown key");
  EXPECT_EQ(
      error_of(
          R"({"parts": [{"match": "a"}, {"match": "b"}, {"match": "c", "shading": {"palette": {"preset": "monk-11"}}}]})")
          .rfind("look.json: parts[2].shading.palette.preset: ", 0),
      0u);
  EXPECT_EQ(error_of(R"({"parts": [{"match": "a", "lines": {"ridge": {"widht": 2}}}]})"),
            "look.json: parts[0].lines.ridge.widht: unknown key");
  EXPECT_EQ(error_of(R"({"parts": [{"match": "a", "shading": {"size": 3}}]})"),
            "look.json: parts[0].shading.size: must be from 16 to 4096");
  EXPECT_EQ(error_of(R"({"parts": [{"match": "a", "shading": {"palette": {"light": [1, 0, 0]}}}]})")
                .rfind("look.json: parts[0].shading.palette.light: a look has one light", 0),
            0u);
  EXPECT_EQ(error_of(R"({"parts": [{"match": "a", "visible": "no"}]})"),
            "look.json: parts[0].visible: expected true or false");
}

}  // namespace
}  // namespace airbrush

namespace airbrush {
namespace {

TEST(PartLooks, TheFirstMatchingRuleDecidesAndEqualLooksAreOne) {
  const Look look = parse_look(nlohmann::json::parse(R"({"parts": [
      {"match": "joint-*", "visible": false},
      {"match": "helper-?-eye", "shading": {"palette": {"preset": "monk-1"}}},
      {"match": "Skin", "shading": {"palette": {"preset": "monk-1"}}},
      {"match": "helper-*", "lines": {"ridge": {"width": 5}}},
      {"match": "nothing-*"}]})"),
                               "look.json", "");
  const std::vector<MeshPart> parts = {{"body", "Skin", 0, 10},
                                       {"helper-l-eye", "", 10, 2},
                                       {"helper-hair", "", 12, 4},
                                       {"joint-neck", "", 16, 1},
                                       {"helper-r-eye", "Eye", 17, 2}};
  const PartLooks p = part_looks(look, parts);
  EXPECT_EQ(p.visible, (std::vector<bool>{true, true, true, false, true}));
  // body (by its material) and the eyes share one look: two rules, one distinct look.
  EXPECT_EQ(p.look_of[0], p.look_of[1]);
  EXPECT_EQ(p.look_of[1], p.look_of[4]);
  EXPECT_NE(p.look_of[2], p.look_of[1]);
  EXPECT_EQ(p.looks[p.look_of[2]].line(LineKind::ridge).width, 5.0f);
  EXPECT_EQ(p.looks[0].parts.size(), 0u);
  EXPECT_EQ(p.unmatched, (std::vector<std::size_t>{4})) << "a rule for parts this mesh lacks: a warning";
  EXPECT_FALSE(p.uniform());
  EXPECT_TRUE(part_looks(default_look(), parts).uniform());
}

}  // namespace
}  // namespace airbrush
