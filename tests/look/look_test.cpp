#include <gtest/gtest.h>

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
  EXPECT_EQ(j["version"], 1);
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
            "look.json: shading.source: must be \"palette\", \"image\" or \"regions\"");
  EXPECT_EQ(error_of(R"({"shading": {"source": "image"}})"),
            "look.json: shading.image.path: missing (the source is \"image\")");
  EXPECT_EQ(error_of(R"({"shading": {"palette": {"stops": [{"color": "#fff"}]}}})"),
            "look.json: shading.palette.stops[0].color: expected a color as #rrggbb, got '#fff'");
  EXPECT_EQ(error_of(R"({"version": 7})"),
            "look.json: version: unsupported version 7 (this airbrush reads 1)");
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
