#include <gtest/gtest.h>

#include <regex>

#include <glm/geometric.hpp>

#include "../test_support.h"
#include "airbrush/core/error.h"
#include "airbrush/look/look.h"
#include "airbrush/look/look_map.h"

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
  EXPECT_EQ(j["version"], 2);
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
            "look.json: version: unsupported version 7 (this airbrush reads 1 and 2)");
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
}

}  // namespace
}  // namespace airbrush
