// airbrush envmap with layered maps, as a user runs it: a Blender-style multilayer EXR matcap converted with
// its layers and values kept, two-layer palettes and paintings, RGBK sets, colors applied.
#include <gtest/gtest.h>

#include <algorithm>

#include "../test_support.h"
#include "airbrush/image/exr_layers.h"
#include "airbrush/image/image_io.h"
#include "airbrush/shading/map_file.h"
#include "airbrush/shading/palette.h"

namespace airbrush {
namespace {

using test::run_cli;

// A two-layer matcap as Blender's compositor writes one: a view layer's passes named "diffuse" and
// "specular", half floats, highlights over 1.
void write_blender_style_matcap(const std::string& path) {
  SphereMap map = from_palette(preset_palette("monk-5", "test"), glm::vec3(-0.5f, 0.5f, 0.7f), 128,
                               Parameterization::orthographic, "test", MapLayers::diffuse_specular);
  for (glm::vec4& p : map.extra_layers[0].pixels) p = glm::vec4(glm::vec3(p) * 3.0f, 1.0f);
  write_exr_layers({{"ViewLayer.diffuse", &map.image}, {"ViewLayer.specular", &map.extra_layers[0]}}, path);
}

TEST(CliMapLayers, AMultilayerExrMatcapConvertsWithItsLayersAndValues) {
  const auto dir = test::output_dir("cli_map_layers");
  const std::string in = (dir / "blender.exr").string(), out = (dir / "kept.exr").string();
  write_blender_style_matcap(in);
  const auto r = run_cli("envmap convert " + in + " --to orthographic -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("diffuse and specular"), std::string::npos) << r.err;
  const auto before = read_exr_layers(in, kMaxImagePixels), after = read_exr_layers(out, kMaxImagePixels);
  ASSERT_EQ(after.size(), 2u);
  EXPECT_EQ(after[0].name, "diffuse");
  EXPECT_EQ(after[1].name, "specular");
  for (std::size_t l = 0; l < 2; ++l)
    for (std::size_t i = 0; i < before[l].image.pixels.size(); ++i)
      ASSERT_EQ(before[l].image.pixels[i], after[l].image.pixels[i]) << "layer " << l << " texel " << i;
  // Another parameterization keeps both layers; one layer on request, or with a color.
  ASSERT_EQ(run_cli("envmap convert " + in + " --to equal-area -o " + (dir / "ea.exr").string()).exit_code,
            0);
  EXPECT_EQ(read_map((dir / "ea.exr").string(), Parameterization::equal_area).layers(),
            MapLayers::diffuse_specular);
  ASSERT_EQ(
      run_cli("envmap convert " + in + " --to orthographic --layers one -o " + (dir / "one.png").string())
          .exit_code,
      0);
  ASSERT_EQ(
      run_cli("envmap convert " + in + " --to orthographic --color monk-8 -o " + (dir / "c.png").string())
          .exit_code,
      0);
  const auto png = run_cli("envmap convert " + in + " --to orthographic -o " + (dir / "two.png").string());
  EXPECT_EQ(png.exit_code, 2);
  EXPECT_NE(png.err.find("multilayer .exr"), std::string::npos) << png.err;
  const auto vertex = run_cli("envmap convert " + in + " --to orthographic --color vertex -o " + out);
  EXPECT_EQ(vertex.exit_code, 2) << "a map file has no mesh";
}

TEST(CliMapLayers, TwoLayerPalettesAndPaintingsAndRgbkSets) {
  const auto dir = test::output_dir("cli_map_layers_make");
  auto at = [&](const char* name) { return (dir / name).string(); };
  ASSERT_EQ(run_cli("envmap palette --preset monk-4 --two-layer --size 64 -o " + at("p.exr")).exit_code, 0);
  EXPECT_EQ(read_map(at("p.exr"), Parameterization::orthographic).layers(), MapLayers::diffuse_specular);
  Image painting(96, 96, glm::vec4(0, 0, 0, 1)), gloss(96, 96, glm::vec4(0, 0, 0, 1));
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 96; ++x)
      if ((x - 48) * (x - 48) + (y - 48) * (y - 48) < 40 * 40)
        painting.at(x, y) = glm::vec4(0.6f, 0.4f, 0.3f, 1), gloss.at(x, y) = glm::vec4(0.2f, 0.2f, 0.2f, 1);
  write_image(painting, at("paint.png"));
  write_image(gloss, at("gloss.png"));
  const auto two = run_cli("envmap sphere " + at("paint.png") + " --specular " + at("gloss.png") +
                           " --size 64 -o " + at("s.exr"));
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(read_map(at("s.exr"), Parameterization::orthographic).layers(), MapLayers::diffuse_specular);
  for (const char c : {'r', 'g', 'b', 'k'})
    write_image(painting, (dir / (std::string("clay_") + c + ".png")).string());
  const auto rgbk = run_cli("envmap sphere " + at("clay_k.png") + " --rgbk --size 64 -o " + at("out_r.png"));
  ASSERT_EQ(rgbk.exit_code, 0) << rgbk.err;
  for (const char* name : {"out_r.png", "out_g.png", "out_b.png", "out_k.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / name)) << name;
  for (const std::string& args :
       {"envmap palette --preset monk-4 --layers three -o " + at("x.png"),
        "envmap sphere " + at("paint.png") + " --specular " + at("nope.png") + " -o " + at("x.png"),
        "envmap convert " + at("p.exr") + " --to orthographic --color teal -o " + at("x.png")}) {
    const auto bad = run_cli(args);
    EXPECT_EQ(bad.exit_code, 2) << args << "\n" << bad.err;
    EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
  }
  const auto missing = run_cli("envmap sphere " + at("paint.png") + " --rgbk -o " + at("x.png"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("NAME_r"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace airbrush

namespace airbrush {
namespace {

TEST(CliMapLayers, BlenderReadsOurTwoLayerMatcapWithItsSpecularPass) {
  if (test::run_command("command -v blender >/dev/null 2>&1").exit_code != 0)
    GTEST_SKIP() << "Blender is not installed (apt-get install blender to run this check)";
  const auto dir = test::output_dir("cli_map_layers_blender");
  const std::string map = (dir / "two.exr").string();
  ASSERT_EQ(test::run_cli("envmap palette --preset monk-4 --two-layer --size 64 -o '" + map + "'").exit_code,
            0);
  // The specular pass is known once the matcap is drawn (Blender loads studio lights lazily).
  test::write_file(dir / "check.py",
                   "import bpy\n"
                   "sl = bpy.context.preferences.studio_lights.load(r'" +
                       map +
                       "', 'MATCAP')\n"
                       "sc = bpy.context.scene\n"
                       "sc.render.engine = 'BLENDER_WORKBENCH'\n"
                       "sc.display.shading.light = 'MATCAP'\n"
                       "sc.display.shading.studio_light = sl.name\n"
                       "sc.render.resolution_x = sc.render.resolution_y = 16\n"
                       "sc.render.filepath = r'" +
                       (dir / "b.png").string() +
                       "'\n"
                       "bpy.ops.render.render(write_still=True)\n"
                       "print('SPECULAR_PASS', sl.has_specular_highlight_pass)\n");
  const auto r = test::run_command(
      "blender -b --factory-startup --python '" + (dir / "check.py").string() + "' 2>&1", 180);
  EXPECT_NE(r.out.find("SPECULAR_PASS True"), std::string::npos) << r.out.substr(0, 2000);
}

}  // namespace
}  // namespace airbrush
