// Stroke textures: the built-in patterns, images read as strips, strokes split where the pattern has gaps,
// and the look's keys.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "../test_support.h"
#include "airbrush/core/error.h"
#include "airbrush/image/image_io.h"
#include "airbrush/look/look.h"
#include "airbrush/look/stroke_texture.h"

namespace airbrush {
namespace {

Stroke straight(float length, bool with_u = false, float u0 = 0.0f) {
  Stroke s;
  s.kind = StrokeKind::ridge;
  for (float x = 0.0f; x <= length + 1e-3f; x += 0.5f) s.points.emplace_back(10.0f + x, 20.0f, 1.0f, 1.0f);
  if (with_u)
    for (const glm::vec4& p : s.points) s.u.push_back(u0 + p.x - 10.0f);
  return s;
}

TEST(StrokeTexture, TheBuiltInPatternsAreStripsWithTheirGaps) {
  for (const std::string& name : builtin_stroke_textures()) {
    const StrokeTexture t = load_stroke_texture(name);
    EXPECT_GT(t.width, t.height) << name;
    ASSERT_EQ(t.coverage.size(), std::size_t(t.width) * t.height);
    for (float c : t.coverage) ASSERT_TRUE(c >= 0.0f && c <= 1.0f) << name;
  }
  const auto dashes = load_stroke_texture("dashes").runs();
  ASSERT_EQ(dashes.size(), 1u);
  EXPECT_NEAR(dashes[0].first, 0.0f, 0.01f);
  EXPECT_NEAR(dashes[0].second, 0.6f, 0.01f) << "on for 60% of the period, as hidden lines' dashes";
  const auto dots = load_stroke_texture("dots").runs();
  ASSERT_EQ(dots.size(), 1u);
  EXPECT_NEAR(0.5f * (dots[0].first + dots[0].second), 0.5f, 0.02f) << "a dot in the middle of each period";
  EXPECT_FALSE(is_builtin_stroke_texture("stripes"));
}

TEST(StrokeTexture, AStrokeSplitsIntoItsDashesByItsParameter) {
  const StrokeTexture dashes = load_stroke_texture("dashes");
  std::vector<Stroke> pieces;
  split_by_texture(straight(100.0f), dashes, 10.0f, pieces);
  ASSERT_EQ(pieces.size(), 10u);
  for (const Stroke& p : pieces) {
    EXPECT_NEAR(p.screen_length(), 6.0f, 0.6f);
    EXPECT_TRUE(p.cut_end || &p == &pieces.back());
  }
  EXPECT_NEAR(pieces[3].points.front().x, 10.0f + 30.0f, 0.6f);
  EXPECT_FALSE(pieces.front().cut_start) << "the first dash begins where the stroke does: tapered there";
  // By u, not by arc length: the dashes move with the parameter.
  pieces.clear();
  split_by_texture(straight(100.0f, true, 5.0f), dashes, 10.0f, pieces);
  EXPECT_NEAR(pieces[1].points.front().x, 10.0f + 5.0f, 0.6f) << "u 10 at x 15";
  // A pattern without gaps keeps the stroke whole.
  StrokeTexture solid{4, 2, std::vector<float>(8, 1.0f)};
  pieces.clear();
  split_by_texture(straight(50.0f), solid, 10.0f, pieces);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(pieces[0].points.size(), straight(50.0f).points.size());
}

TEST(StrokeTexture, AnImageIsReadAsItsLuminanceTimesAlpha) {
  const auto dir = test::output_dir("stroke_texture_image");
  Image strip(8, 2, glm::vec4(1.0f));
  for (int x = 4; x < 8; ++x) strip.at(x, 0) = strip.at(x, 1) = glm::vec4(1.0f, 1.0f, 1.0f, 0.0f);
  write_image(strip, (dir / "strip.png").string());
  const StrokeTexture t = load_stroke_texture((dir / "strip.png").string());
  EXPECT_EQ(t.width, 8);
  EXPECT_NEAR(t.at(1, 0), 1.0f, 1e-3f);
  EXPECT_NEAR(t.at(6, 1), 0.0f, 1e-3f);
  ASSERT_EQ(t.runs().size(), 1u);
  EXPECT_NEAR(t.runs()[0].second, 0.5f, 1e-6f);
  EXPECT_THROW(load_stroke_texture((dir / "missing.png").string()), Error);
}

TEST(StrokeTexture, TheLookNamesItAndItsPeriod) {
  const auto dir = test::output_dir("stroke_texture_look");
  std::ofstream(dir / "look.json")
      << R"({"version": 3, "lines": {"texture": "strip.png", "texture_period_pixels": 9},
      "parts": [{"match": "eye*", "lines": {"texture": "grain"}}]})";
  const Look look = load_look((dir / "look.json").string());
  EXPECT_EQ(look.strokes.texture, (dir / "strip.png").string()) << "relative to the look";
  EXPECT_EQ(look.strokes.texture_period_pixels, 9.0f);
  // Written and read back alike; a built-in pattern is its name.
  const Look again = parse_look(nlohmann::json::parse(look_text(look)), "again.json", "");
  EXPECT_EQ(again.strokes.texture, look.strokes.texture);
  EXPECT_EQ(default_look().strokes.texture, "");
  const Look grain =
      parse_look(nlohmann::json::parse(R"({"version": 3, "lines": {"texture": "grain"}})"), "l.json", "/x");
  EXPECT_EQ(grain.strokes.texture, "grain");
  for (const char* bad :
       {R"({"version": 3, "lines": {"texture": ""}})", R"({"version": 3, "lines": {"texture": 3}})",
        R"({"version": 3, "lines": {"texture_period_pixels": 0}})"}) {
    try {
      parse_look(nlohmann::json::parse(bad), "look.json", "");
      ADD_FAILURE() << bad;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("lines.texture"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace airbrush
