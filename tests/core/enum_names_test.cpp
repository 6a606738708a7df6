// The enum name tables: every value's name reads back as the value, and a bad name is one error style.
#include <gtest/gtest.h>

#include <set>

#include "airbrush/core/enum_names.h"
#include "airbrush/lines/feature_lines.h"
#include "airbrush/lines/stroke.h"
#include "airbrush/look/look.h"
#include "airbrush/shading/parameterization.h"

namespace airbrush {
namespace {

template <class Enum, std::size_t N>
void expect_round_trips(const EnumNames<Enum, N>& table) {
  std::set<std::string_view> seen;
  for (std::size_t i = 0; i < N; ++i) {
    const auto value = static_cast<Enum>(i);
    const std::string_view name = table.name(value);
    EXPECT_FALSE(name.empty()) << i;
    EXPECT_TRUE(seen.insert(name).second) << name << " twice";
    EXPECT_EQ(table.find(name), value) << name;
    EXPECT_STREQ(table.c_names()[i], table.c_name(value));
  }
  EXPECT_FALSE(table.find("no such name").has_value());
}

TEST(EnumNames, EveryTableRoundTrips) {
  expect_round_trips(kLineKindNames);
  expect_round_trips(kStrokeKindNames);
  expect_round_trips(kParameterizationNames);
  expect_round_trips(kShadingSourceNames);
  EXPECT_EQ(kLineKindNames.size(), kLineKindCount);
  EXPECT_EQ(kStrokeKindNames.size(), kStrokeKindCount);
  EXPECT_EQ(kStrokeKindNames.name(StrokeKind::curvature_valley), "curvature_valley");
  EXPECT_EQ(parameterization_name(Parameterization::equal_area), "equal-area");
}

TEST(EnumNames, ABadNameIsOneErrorNamingWhereAndTheChoices) {
  EXPECT_EQ(kShadingSourceNames.choices(), "palette, image or regions");
  try {
    kParameterizationNames.parse("fisheye\nand more", "look.json: shading.parameterization");
    FAIL();
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("look.json: shading.parameterization: unknown parameterization 'fisheye"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("(use orthographic, equal-angle or equal-area)"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line";
  }
  EXPECT_EQ(kShadingSourceNames.name(static_cast<ShadingSource>(7)), "");
}

}  // namespace
}  // namespace airbrush
