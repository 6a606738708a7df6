// Editing a look's part rules one part at a time (the studio's Parts panel): a part's own rule holds only
// what differs from the look, wins over the globs after it, and goes away when it changes nothing.
#include <gtest/gtest.h>

#include "airbrush/image/color.h"
#include "airbrush/look/look.h"
#include "airbrush/look/part_rule_edit.h"

namespace airbrush {
namespace {

MeshPart part(const std::string& name, const std::string& material = "") {
  return MeshPart{name, material, 0, 1};
}

TEST(PartRuleEdit, AnEditIsARuleOfTheChangesAloneFirstInTheList) {
  Look look = default_look();
  look.parts.push_back(PartRule{"eye*", true, {{"rim", nullptr}}, nullptr});
  const MeshPart eye = part("eye-left");
  ASSERT_EQ(rule_of_part(look, eye), 0u);
  Look edited = look_of_part(look, eye);
  EXPECT_FALSE(edited.post.rim.has_value());                           // the glob's override
  edited.palette.stops[1].color = parse_hex_color("#3050e0", "test");  // colors are stored as hex
  edited.line(LineKind::ridge).width = 5.0f;
  set_part_look(look, eye, edited, true);

  ASSERT_EQ(look.parts.size(), 2u);
  const PartRule& own = look.parts[0];
  EXPECT_EQ(own.match, "eye-left");
  // Only the stops, the rim it inherited from the glob, and the ridge's width: nothing else is written.
  EXPECT_EQ(own.shading.size(), 2u) << own.shading.dump();
  EXPECT_TRUE(own.shading.contains("rim") && own.shading["rim"].is_null());
  ASSERT_TRUE(own.shading.contains("palette"));
  EXPECT_EQ(own.shading["palette"].size(), 1u);
  EXPECT_EQ(own.lines.size(), 1u) << own.lines.dump();
  EXPECT_EQ(own.lines["ridge"].size(), 1u);
  EXPECT_EQ(look_of_part(look, eye), edited);
  // The other eye still follows the glob, and the look round-trips through its file.
  EXPECT_EQ(rule_of_part(look, part("eye-right")), 1u);
  const Look back = parse_look(to_json(look), "look", "");
  EXPECT_EQ(to_json(back), to_json(look));
  EXPECT_EQ(look_of_part(back, eye), edited);
}

TEST(PartRuleEdit, VisibilityAloneAndUndoingAnEditRemovesTheRule) {
  Look look = default_look();
  look.parts.push_back(PartRule{"helper-*", false, nullptr, nullptr});
  const MeshPart helper = part("helper-tights"), body = part("body");
  EXPECT_FALSE(part_visible(look, helper));
  set_part_look(look, helper, look_of_part(look, helper), true);  // show one helper
  ASSERT_EQ(look.parts.size(), 2u);
  EXPECT_TRUE(part_visible(look, helper));
  EXPECT_TRUE(look.parts[0].shading.is_null() && look.parts[0].lines.is_null());
  EXPECT_FALSE(part_visible(look, part("helper-skirt")));
  set_part_look(look, helper, look_of_part(look, helper), false);  // hidden again: the glob already does it
  EXPECT_EQ(look.parts.size(), 1u);

  set_part_look(look, body, look_of_part(look, body), false);
  EXPECT_FALSE(part_visible(look, body));
  set_part_look(look, body, look_of_part(look, body), true);
  EXPECT_EQ(look.parts.size(), 1u) << "a rule that changes nothing is removed";
}

TEST(PartRuleEdit, ANewImageReplacesTheOldOneAndItsDisk) {
  Look look = default_look();
  look.source = ShadingSource::image;
  look.image_path = "/maps/skin.png";
  look.image_circle = Circle{100, 100, 90};
  const MeshPart cloth = part("cloth", "denim");
  Look edited = look_of_part(look, cloth);
  edited.image_path = "/maps/denim.png";
  edited.image_circle.reset();
  set_part_look(look, cloth, edited, true);
  const Look back = look_of_part(look, cloth);
  EXPECT_EQ(back.image_path, "/maps/denim.png");
  EXPECT_FALSE(back.image_circle.has_value()) << "the old image's disk would not fit the new one";
  EXPECT_EQ(look.parts[0].shading.size(), 1u) << look.parts[0].shading.dump();
}

TEST(PartRuleEdit, NamesWithGlobCharactersMatchOnlyThemselves) {
  EXPECT_EQ(exact_glob("a*[b]?\\c"), "a\\*\\[b]\\?\\\\c");
  Look look = default_look();
  const MeshPart odd = part("arm[1]*"), other = part("arm1x");
  Look edited = look_of_part(look, odd);
  edited.crease_degrees = 20.0f;
  set_part_look(look, odd, edited, true);
  EXPECT_EQ(rule_of_part(look, odd), 0u);
  EXPECT_FALSE(rule_of_part(look, other).has_value());
}

}  // namespace
}  // namespace airbrush
