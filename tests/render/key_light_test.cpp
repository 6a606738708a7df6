// One key light: for every shading source, the rim's warm side and the warm lines follow the look's light.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "../test_support.h"
#include "airbrush/image/image_io.h"

namespace airbrush {
namespace {

// Red minus blue, a warmth measure, of pixel (x, y).
float warmth(const Image& img, int x, int y) {
  const glm::vec4 p = img.at(x, y);
  return p.x - p.z;
}

TEST(KeyLight, TheRimAndTheLinesFollowTheLooksLightForEverySource) {
  const auto dir = test::output_dir("key_light");
  // A flat grey painting and art of our own: whatever warmth appears comes from the rim and the lines.
  Image grey(64, 64);
  for (glm::vec4& p : grey.pixels) p = glm::vec4(0.55f, 0.55f, 0.55f, 1.0f);
  write_image(grey, (dir / "grey.png").string());
  test::write_file(dir / "regions.json", R"({"version": 1, "art": "grey.png", "size": 128, "regions": [
      {"source": [[2, 2], [60, 2], [30, 60]], "target": [[-0.70711, 0.5, 0.5], [0.70711, 0.5, 0.5], [0, -0.70711, 0.70711]]}]})");
  const nlohmann::json shading[] = {
      {{"source", "palette"},
       {"palette",
        {{"stops", {{{"color", "#8c8c8c"}, {"t", 0}}, {{"color", "#8c8c8c"}, {"t", 1}}}},
         {"highlight", nullptr}}}},
      {{"source", "image"}, {"image", {{"path", "grey.png"}, {"circle", {32, 32, 30}}}}},
      {{"source", "regions"}, {"regions", {{"spec", "regions.json"}}}}};
  for (const nlohmann::json& source : shading) {
    nlohmann::json look = {
        {"version", 2},
        {"light", {-0.9, 0.0, 0.45}},  // from the left
        {"shading", source},
        {"lines",
         {{"silhouette_warm", {{"color", "#ff0000"}, {"width", 4}, {"opacity", 1}, {"softness", 0}}},
          {"silhouette_cool", {{"color", "#0000ff"}, {"width", 4}, {"opacity", 1}, {"softness", 0}}}}},
        {"blur_pixels", 0}};
    look["shading"]["rim"] = {
        {"width_degrees", 40}, {"strength", 1}, {"warm", "#ff0000"}, {"cool", "#0000ff"}};
    test::write_file(dir / "look.json", look.dump());
    const std::string name = source["source"];
    const auto out = dir / (name + ".png");
    const auto r = test::run_cli("render builtin:sphere:96 --ortho --size 200x200 --margin 0.2 --look '" +
                                 (dir / "look.json").string() + "' -o '" + out.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
    const Image img = read_image(out.string());
    // The sphere spans 100 +- 83 px. The contour line on the left (x about 17) is warm, on the right cool;
    // the rim just inside it likewise.
    const int c = 100, radius = int(100 / 1.2f);
    EXPECT_GT(warmth(img, c - radius, c), 0.3f) << name << ": the left contour is not warm";
    EXPECT_LT(warmth(img, c + radius - 1, c), -0.3f) << name << ": the right contour is not cool";
    EXPECT_GT(warmth(img, c - radius + 8, c), warmth(img, c + radius - 8, c) + 0.1f)
        << name << ": the rim's warm side is not towards the light";
  }
}

}  // namespace
}  // namespace airbrush
