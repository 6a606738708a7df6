// airbrush render and look, as a user runs them.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "../../test_support.h"
#include "airbrush/image/image_io.h"

namespace airbrush {
namespace {

using test::run_cli;

TEST(CliRender, DefaultIsTheDemoHead) {
  const auto dir = test::output_dir("cli_render");
  const auto out = (dir / "portrait.png").string();
  const auto r = run_cli("render --size 200x240 -o '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << "only machine-readable output goes to stdout";
  const Image img = read_image(out);
  EXPECT_EQ(img.width, 200);
  EXPECT_EQ(img.height, 240);
  EXPECT_GT(glm::length(glm::vec3(img.at(100, 110)) - glm::vec3(img.at(2, 2))), 0.05f) << "the head is drawn";
}

TEST(CliRender, StatsIsJsonAloneOnStdout) {
  const auto r = run_cli("render builtin:sphere --size 64x64 --repeat 3 --stats -o -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["frame_ms_median"].get<double>(), 0.0);
  EXPECT_EQ(j["frames"], 3);
  const auto bare =
      nlohmann::json::parse(run_cli("render builtin:sphere --size 64x64 --repeat 2 --stats --bare -o -").out);
  EXPECT_TRUE(bare["bare"].get<bool>());
}

TEST(CliRender, TurntableWritesNumberedFrames) {
  const auto dir = test::output_dir("cli_turntable");
  const auto r =
      run_cli("render builtin:cube --size 48x48 --turntable 3 -o '" + (dir / "spin.png").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"spin_0000.png", "spin_0001.png", "spin_0002.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
}

TEST(CliRender, EveryOptionWorksHeadless) {
  const auto dir = test::output_dir("cli_render_options");
  int run = 0;
  for (const std::string& args :
       std::vector<std::string>{"builtin:torus --ortho --margin 0 --no-lines --no-blur",
                                "builtin:sphere --fov 90 --eye 1,1,3 --target 0,0,0",
                                "builtin:cube --line-method stencil --background transparent",
                                "builtin:torus --line-method geometry --light -1,1,1",
                                "builtin:sphere --view-dir 1,0,0 --up 0,0,1"}) {
    // An output of its own, absent before, so a run that writes nothing cannot pass on an earlier file.
    const auto out = (dir / ("x" + std::to_string(run++) + ".exr")).string();
    std::filesystem::remove(out);
    const auto r = run_cli("render " + args + " --size 64x64 -o '" + out + "'");
    EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
    ASSERT_TRUE(std::filesystem::exists(out)) << args;
    EXPECT_EQ(read_image(out).width, 64) << args;
  }
  if (!test::shared_data().empty()) {
    const auto matcap = (test::shared_data() / "matcaps/blender/clay_studio.png").string();
    EXPECT_EQ(run_cli("render builtin:sphere --size 64x64 --matcap '" + matcap + "' -o '" +
                      (dir / "m.png").string() + "'")
                  .exit_code,
              0);
  }
}

TEST(CliRender, BadInputIsOneLineExitTwo) {
  const auto dir = test::output_dir("cli_render_bad");
  test::write_file(dir / "bad_look.json", R"({"lines": {"ridge": {"colour": "#ffffff"}}})");
  test::write_file(dir / "garbage.png", "not a png at all");
  for (const std::string& args : std::vector<std::string>{
           "render /nonexistent.obj", "render --look '" + (dir / "bad_look.json").string() + "'",
           "render --matcap '" + (dir / "garbage.png").string() + "'", "render --size 0x10",
           "render --line-method magic", "render --eye 0,0,0 --target 0,0,0", "render --background red",
           "look --check /nonexistent.json"}) {
    const auto r = run_cli(args + " -o '" + (dir / "out.png").string() + "'");
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
  }
  const auto bad = run_cli("render --look '" + (dir / "bad_look.json").string() + "'");
  EXPECT_NE(bad.err.find("lines.ridge.colour: unknown key"), std::string::npos) << bad.err;
}

TEST(CliLook, DefaultPrintsAValidLook) {
  const auto dir = test::output_dir("cli_look");
  const auto r = run_cli("look --default");
  ASSERT_EQ(r.exit_code, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["version"], 3);
  test::write_file(dir / "look.json", r.out);
  const auto check = run_cli("look --check '" + (dir / "look.json").string() + "'");
  EXPECT_EQ(check.exit_code, 0) << check.err;
  EXPECT_EQ(nlohmann::json::parse(check.out), j);
  // Written as a person writes it: 0.8, not 0.800000011920929; the version first; the same text back.
  EXPECT_NE(r.out.find("\"blur_pixels\": 0.8,"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.rfind("{\n  \"version\": 3,", 0), 0u) << r.out.substr(0, 80);
  EXPECT_EQ(check.out, r.out);
}

}  // namespace
}  // namespace airbrush
