// airbrush envmap, as a user runs it.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "../test_support.h"
#include "airbrush/image/color.h"
#include "airbrush/image/image_io.h"

namespace airbrush {
namespace {

using test::run_cli;

TEST(CliEnvmap, EverySourceAndConversion) {
  const auto dir = test::output_dir("cli_envmap");
  auto out = [&](const char* name) { return (dir / name).string(); };
  ASSERT_EQ(
      run_cli("envmap palette --cool '#404080' --mid '#c08060' --warm '#ffe0b0' --size 64 -o " + out("p.png"))
          .exit_code,
      0);
  ASSERT_EQ(run_cli("envmap palette --stops '#202040@0,#c08060@0.6,#ffffff@1' --param equal-area -o " +
                    out("s.exr"))
                .exit_code,
            0);
  ASSERT_EQ(
      run_cli(
          "envmap palette --preset monk-3 --rim strong --blur 3 --rotate 20 --recolor monk-7 --size 96 -o " +
          out("m.png"))
          .exit_code,
      0);
  const Image p = read_image(out("p.png"));
  EXPECT_EQ(p.width, 64);
  EXPECT_EQ(p.at(0, 0).w, 0.0f) << "outside the disk is transparent";
  ASSERT_EQ(run_cli("envmap convert " + out("p.png") + " --to equal-angle -o " + out("c.png")).exit_code, 0);
  EXPECT_EQ(read_image(out("c.png")).width, 64) << "convert keeps the size";
  if (!test::shared_data().empty()) {
    const auto r = run_cli("envmap sphere '" +
                           (test::shared_data() / "matcaps/makehuman/skinmat_caucasian.png").string() +
                           "' --size 128 -o " + out("sphere.png"));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("found the sphere"), std::string::npos);
    test::write_file(
        dir / "spec.json",
        R"({"art": ")" + (test::shared_data() / "art/kodim04.png").string() +
            R"(", "regions": [{"source": [[100,100],[300,120],[150,300]], "target": [[0,0,1],[0.7,0.1,0.7],[0.1,-0.7,0.7]]}]})");
    const auto g =
        run_cli("envmap regions " + (dir / "spec.json").string() + " --size 128 -o " + out("regions.png"));
    EXPECT_EQ(g.exit_code, 0) << g.err;
    EXPECT_EQ(read_image(out("regions.png")).width, 128);
  }
}

TEST(CliEnvmap, BadInputNamesTheFileAndJsonPath) {
  const auto dir = test::output_dir("cli_envmap_bad");
  test::write_file(
      dir / "unknown.json",
      R"({"art": "a.png", "extra": 1, "regions": [{"source": [[0,0],[50,0],[0,50]], "target": [[0,0,1],[0.6,0,0.8],[0,0.6,0.8]]}]})");
  test::write_file(
      dir / "horizon.json",
      R"({"art": "a.png", "regions": [{"source": [[0,0],[50,0],[0,50]], "target": [[0,0,1],[0.6,0,-0.8],[0,0.6,0.8]]}]})");
  test::write_file(dir / "empty.png", "");
  const std::string o = " -o " + (dir / "x.png").string();
  const struct {
    std::string args, expect;
  } cases[] = {
      {"envmap regions " + (dir / "unknown.json").string(), "unknown.json: extra: unknown key"},
      {"envmap regions " + (dir / "horizon.json").string(),
       "horizon.json: regions[0].target[1]: below the horizon"},
      {"envmap sphere " + (dir / "empty.png").string(), "empty.png: file is empty"},
      {"envmap palette --cool '#12' --mid '#000000' --warm '#ffffff'", "--cool: expected a color"},
      {"envmap palette --preset monk-12", "unknown preset"},
      {"envmap convert " + (dir / "empty.png").string() + " --to orthogonal", "empty.png"},
  };
  for (const auto& c : cases) {
    const auto r = run_cli(c.args + o);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
  }
}

TEST(ImageIo, ReadsBlenderExrMatcaps) {
  AIRBRUSH_REQUIRE_SHARED_DATA();
  const Image exr = read_image((test::shared_data() / "matcaps/blender/exr/skin.exr").string());
  const Image png = read_image((test::shared_data() / "matcaps/blender/skin.png").string());
  ASSERT_EQ(exr.width, 512);
  ASSERT_EQ(png.width, 512);
  // The PNG is the EXR converted to sRGB 8-bit: the same picture.
  double err = 0;
  for (std::size_t i = 0; i < exr.pixels.size(); ++i)
    err += std::abs(linear_to_srgb(std::min(exr.pixels[i].x, 1.0f)) - linear_to_srgb(png.pixels[i].x));
  EXPECT_LT(err / exr.pixels.size(), 0.01);
}

}  // namespace
}  // namespace airbrush
