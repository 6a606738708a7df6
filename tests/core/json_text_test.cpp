// Writing JSON as people write it: shortest floats that read back exactly, keys in a stable given order.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string_view>

#include "airbrush/core/json_text.h"

namespace airbrush {
namespace {

TEST(JsonText, FloatsPrintShortAndReadBackAsTheSameFloat) {
  constexpr std::string_view none[] = {""};
  auto text_of = [&](float f) { return dump_in_order(nlohmann::json(double(f)), none, -1); };
  EXPECT_EQ(text_of(0.8f), "0.8");
  EXPECT_EQ(text_of(-0.45f), "-0.45");
  EXPECT_EQ(text_of(50.0f), "50.0");
  EXPECT_EQ(text_of(231.03613f), "231.03613");
  EXPECT_EQ(float_as_written(0.8f), 0.8);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1e4f, 1e4f);
  for (int i = 0; i < 20000; ++i) {
    const float f = i % 2 ? u(rng) : std::ldexp(u(rng), -40);
    const std::string text = text_of(f);
    EXPECT_EQ(nlohmann::json::parse(text).get<float>(), f) << text;
    EXPECT_EQ(float(float_as_written(f)), f);
    EXPECT_LE(text.size(), 16u) << text;  // at most 9 significant digits, a sign, a point and an exponent
  }
}

TEST(JsonText, EveryFloatAtAnyDepthIsShortened) {
  nlohmann::json j = {{"a", double(0.8f)}, {"b", {1, double(0.1f), {{"c", double(0.3f)}}}}, {"n", 3}};
  write_floats_as_written(j);
  EXPECT_EQ(j["a"].get<double>(), 0.8);
  EXPECT_EQ(j["b"][1].get<double>(), 0.1);
  EXPECT_EQ(j["b"][2]["c"].get<double>(), 0.3);
  EXPECT_TRUE(j["n"].is_number_integer());
}

TEST(JsonText, KeysFollowTheGivenOrderThenTheAlphabet) {
  const nlohmann::json j = {{"zeta", 1}, {"alpha", 2}, {"version", 2}, {"inner", {{"y", 1}, {"x", 2}}}};
  constexpr std::string_view order[] = {"version", "inner", "y"};
  EXPECT_EQ(dump_in_order(j, order, -1), R"({"version":2,"inner":{"y":1,"x":2},"alpha":2,"zeta":1})");
  EXPECT_EQ(dump_in_order({{"a", nlohmann::json::array()}, {"b", {1, "x"}}}, order, 1),
            "{\n \"a\": [],\n \"b\": [\n  1,\n  \"x\"\n ]\n}");
  // Laid out as nlohmann lays it out, so only the order and the numbers differ.
  EXPECT_EQ(dump_in_order({{"a", {{"b", true}}}, {"c", nullptr}}, order, 2),
            nlohmann::json({{"a", {{"b", true}}}, {"c", nullptr}}).dump(2));
  // The same value always gives the same text, and it parses back to the value.
  EXPECT_EQ(dump_in_order(j, order, 2), dump_in_order(nlohmann::json::parse(j.dump()), order, 2));
  EXPECT_EQ(nlohmann::json::parse(dump_in_order(j, order, 2)), j);
}

}  // namespace
}  // namespace airbrush
