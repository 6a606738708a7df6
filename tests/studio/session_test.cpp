// Whole studio sessions in a real window under Xvfb, driven by a script of user actions and by xdotool;
// each is checked through the files the studio saves.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "../part_meshes.h"
#include "../test_support.h"
#include "airbrush/image/image_io.h"
#include "airbrush/look/look.h"
#include "airbrush/shading/regions.h"
#include "document.h"

namespace airbrush {
namespace {

namespace fs = std::filesystem;

bool have_xvfb() {
  return std::system("command -v xvfb-run >/dev/null 2>&1") == 0;
}

int run_studio(const std::string& args, const fs::path& dir) {
  const std::string cmd = "cd '" + dir.string() + "' && HOME='" + dir.string() +
                          "' timeout 120 xvfb-run -a -s '-screen 0 1400x900x24' '" + AIRBRUSH_STUDIO + "' " +
                          args + " --recovery '" + (dir / "recovery.json").string() + "' >'" +
                          (dir / "studio.log").string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The largest difference of any channel of any pixel (the images of one size).
float worst_difference(const Image& a, const Image& b) {
  float worst = 0.0f;
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(a.pixels[i][k] - b.pixels[i][k]));
  return worst;
}

double mean_difference(const Image& a, const Image& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    d += glm::length(glm::vec3(a.pixels[i]) - glm::vec3(b.pixels[i]));
  return d / static_cast<double>(a.pixels.size());
}

// The mean difference over the viewport's middle (away from the panels and the status bar's timings).
double viewport_difference(const Image& a, const Image& b) {
  double d = 0;
  int n = 0;
  for (int y = 80; y < 700; ++y)
    for (int x = 420; x < 1080; ++x, ++n) d += glm::length(glm::vec3(a.at(x, y)) - glm::vec3(b.at(x, y)));
  return d / n;
}

bool have_xdotool() {
  return have_xvfb() && std::system("command -v xdotool >/dev/null 2>&1") == 0;
}

// Runs the studio on `args` in one X server with a shell script of `steps` (xdotool input, `import`
// screenshots, `sleep`s) started 4 s after it, then stops it. The script's output is in log.txt.
int run_with_xdotool(const std::string& args, const fs::path& dir, const std::string& steps) {
  std::ofstream(dir / "drive.sh") << "#!/bin/sh\n"
                                  << "HOME='" << dir.string() << "' '" << AIRBRUSH_STUDIO << "' " << args
                                  << " --recovery '" << (dir / "r.json").string() << "' &\n"
                                  << "pid=$!\nsleep 4\n"
                                  << steps << "kill $pid\nwait $pid 2>/dev/null\nexit 0\n";
  const std::string cmd = "cd '" + dir.string() +
                          "' && timeout 120 xvfb-run -a -s '-screen 0 1400x900x24' sh '" +
                          (dir / "drive.sh").string() + "' >'" + (dir / "log.txt").string() + "' 2>&1";
  return std::system(cmd.c_str());
}

// Without a display, whatever the command line names is checked before a window is asked for: a bad
// argument, mesh, look, script or screenshot folder is the CLI's one line with exit 2; a good command line
// without a display is one line saying so, exit 1.
TEST(StudioCommandLine, BadInputIsOneLineBeforeAnyWindow) {
  const auto dir = test::output_dir("studio_command_line");
  test::write_file(dir / "broken.json", "{");
  const std::string studio = std::string("env -u DISPLAY -u WAYLAND_DISPLAY '") + AIRBRUSH_STUDIO + "' ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"/nonexistent/mesh.obj", "airbrush-studio: /nonexistent/mesh.obj: no such file"},
      {"--width 10", "airbrush-studio: --width: "},
      {"--bogus", "airbrush-studio: "},
      {"builtin:sphere --look '" + (dir / "broken.json").string() + "'", "broken.json: not valid JSON"},
      {"builtin:sphere --script /nonexistent/script.txt", "/nonexistent/script.txt: cannot read the script"},
      {"builtin:sphere --screenshot /nonexistent/dir/shot.png", "/nonexistent/dir/shot.png: no such folder"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = test::run_command(studio + args + " --recovery '" + (dir / "r.json").string() + "'");
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("airbrush-studio: ", 0), 0u) << r.err;
    EXPECT_EQ(r.err.find("airbrush-studio: airbrush-studio"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
  }
  const auto no_display =
      test::run_command(studio + "builtin:sphere --recovery '" + (dir / "r.json").string() + "'");
  EXPECT_EQ(no_display.exit_code, 1) << no_display.err;
  EXPECT_EQ(std::count(no_display.err.begin(), no_display.err.end(), '\n'), 1) << no_display.err;
  EXPECT_NE(no_display.err.find("cannot open a window"), std::string::npos) << no_display.err;
  EXPECT_NE(no_display.err.find("xvfb-run"), std::string::npos) << no_display.err;
}

TEST(StudioSession, UndoAndRedoBringTheMeshBack) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  const auto dir = test::output_dir("studio_undo_mesh");
  std::ofstream(dir / "session.txt") << "screenshot sphere.png\n"
                                     << "open_mesh builtin:torus\n"
                                     << "screenshot torus.png\n"
                                     << "undo\n"
                                     << "screenshot undone.png\n"
                                     << "redo\n"
                                     << "screenshot redone.png\n"
                                     << "quit\n";
  ASSERT_EQ(run_studio("builtin:sphere --script session.txt", dir), 0)
      << std::ifstream(dir / "studio.log").rdbuf();
  const Image sphere = read_image((dir / "sphere.png").string()),
              torus = read_image((dir / "torus.png").string()),
              undone = read_image((dir / "undone.png").string()),
              redone = read_image((dir / "redone.png").string());
  EXPECT_GT(viewport_difference(sphere, torus), 0.02) << "the torus replaced the sphere";
  EXPECT_LT(viewport_difference(sphere, undone), 1e-3) << "undo brought the sphere back";
  EXPECT_LT(viewport_difference(torus, redone), 1e-3) << "redo brought the torus back";
}

TEST(StudioSession, CaptureEditUndoRedoSaveReload) {
  AIRBRUSH_REQUIRE_SHARED_DATA();
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  const auto dir = test::output_dir("studio_session");
  const std::string art = (test::shared_data() / "art/vermeer_girl_with_a_pearl_earring.jpg").string();
  const std::string mesh = (test::shared_data() / "meshes/human/leeperrysmith_head.glb").string();
  std::ofstream(dir / "session.txt") << "open_mesh " << mesh << "\n"
                                     << "open_painting " << art << "\n"
                                     << "add_triangle 430,520 520,520 470,640\n"
                                     << "save_map a.png\n"
                                     << "move_target 0 1 0.8,-0.3\n"
                                     << "save_map b.png\n"
                                     << "undo\n"
                                     << "save_map c.png\n"
                                     << "redo\n"
                                     << "save_map d.png\n"
                                     << "save_look look.json\n"
                                     << "open_look look.json\n"
                                     << "save_look again.json\n"
                                     << "export render.png 320x400\n"
                                     << "export render.svg 320x400\n"
                                     << "export render.pdf 320x400\n"
                                     << "screenshot window.png\n"
                                     << "quit\n";
  ASSERT_EQ(run_studio("--script session.txt", dir), 0) << std::ifstream(dir / "studio.log").rdbuf();
  const Image a = read_image((dir / "a.png").string()), b = read_image((dir / "b.png").string()),
              c = read_image((dir / "c.png").string()), d = read_image((dir / "d.png").string());
  EXPECT_GT(mean_difference(a, b), 0.01) << "dragging a corner changed the map";
  EXPECT_LT(mean_difference(a, c), 1e-6) << "undo restored it";
  EXPECT_LT(mean_difference(b, d), 1e-6) << "redo brought the edit back";
  const Look look = load_look((dir / "look.json").string());
  ASSERT_EQ(look.source, ShadingSource::regions);
  const RegionsSpec spec = load_regions_spec(look.regions_path);
  ASSERT_EQ(spec.regions.size(), 1u);
  EXPECT_EQ(spec.regions[0].source[1], glm::vec2(520, 520));
  EXPECT_NEAR(spec.regions[0].target[1].x, 0.8f, 1e-3f);
  // Reloaded and saved again, the look is the same.
  std::ifstream l1(dir / "look.json"), l2(dir / "again.json");
  nlohmann::json j1 = nlohmann::json::parse(l1), j2 = nlohmann::json::parse(l2);
  j1["shading"].erase("regions"), j2["shading"].erase("regions");
  EXPECT_EQ(j1, j2);
  EXPECT_EQ(read_image((dir / "render.png").string()).width, 320);
  // The export dialog's vector formats: an SVG with the line layers over the picture, and a PDF.
  std::stringstream svg;
  svg << std::ifstream(dir / "render.svg").rdbuf();
  EXPECT_NE(svg.str().find("viewBox=\"0 0 320 400\""), std::string::npos);
  EXPECT_NE(svg.str().find("inkscape:label=\"0 shading\""), std::string::npos);
  EXPECT_NE(svg.str().find("contour_warm\""), std::string::npos);
  std::stringstream pdf;
  pdf << std::ifstream(dir / "render.pdf").rdbuf();
  EXPECT_EQ(pdf.str().rfind("%PDF", 0), 0u);
  EXPECT_EQ(read_image((dir / "window.png").string()).width, 1400);
  EXPECT_FALSE(fs::exists(dir / "recovery.json")) << "a clean exit leaves no recovery file";
}

// The studio renders through the same facade as the CLI: its export of the view it opens with is the CLI's
// render of that mesh with the default look, pixel for pixel, and its SVG the CLI's SVG.
TEST(StudioSession, AnExportOfTheOpeningViewIsWhatTheCliRenders) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  const auto dir = test::output_dir("studio_export_is_cli");
  test::write_file(dir / "export.txt", "export studio.png 240x300\nexport studio.svg 240x300\nquit\n");
  ASSERT_EQ(run_studio("builtin:head --script export.txt", dir), 0)
      << std::ifstream(dir / "studio.log").rdbuf();
  for (const char* ext : {"png", "svg"}) {
    const auto r =
        test::run_cli("render builtin:head --size 240x300 -o '" + (dir / "cli.").string() + ext + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const Image studio = read_image((dir / "studio.png").string()),
              cli = read_image((dir / "cli.png").string());
  ASSERT_EQ(studio.pixels.size(), cli.pixels.size());
  EXPECT_LE(worst_difference(studio, cli), 1e-6f) << "the same picture";
  EXPECT_GT(mean_difference(studio, Image(240, 300)), 0.1) << "and not an empty one";
  std::stringstream a, b;
  a << std::ifstream(dir / "studio.svg").rdbuf();
  b << std::ifstream(dir / "cli.svg").rdbuf();
  EXPECT_GT(a.str().size(), 1000u);
  EXPECT_EQ(a.str(), b.str()) << "the same drawing";
}

TEST(StudioSession, ScreenshotShowsThePortraitAndBadFilesAreNotACrash) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  const auto dir = test::output_dir("studio_screenshot");
  ASSERT_EQ(run_studio("builtin:head --screenshot shot.png", dir), 0)
      << std::ifstream(dir / "studio.log").rdbuf();
  const Image shot = read_image((dir / "shot.png").string());
  // The middle of the viewport shows skin, not the background.
  const glm::vec3 mid(shot.at(760, 420));
  EXPECT_GT(mid.x, mid.z + 0.05f) << "a warm skin tone at the centre";
  // A missing mesh is reported in the UI (and on stderr); the studio goes on with the built-in head.
  test::write_file(dir / "bad.txt", "open_mesh /nonexistent/mesh.obj\nquit\n");
  EXPECT_EQ(run_studio("--script bad.txt", dir), 2);
  std::stringstream log;
  log << std::ifstream(dir / "studio.log").rdbuf();
  EXPECT_NE(log.str().find("/nonexistent/mesh.obj: no such file"), std::string::npos) << log.str();
  // A script's `set` of a key the look has not, or of a value out of its range, is an error naming it.
  for (const auto& [line, message] : std::vector<std::pair<std::string, std::string>>{
           {"set /lines/no_such_kind 5", "/lines/no_such_kind: no such key"},
           {"set /lines/crease_degrees 500", "crease_degrees"},
           {"set /lines/ridge/width [[", "set /lines/ridge/width: not valid JSON"}}) {
    test::write_file(dir / "set.txt", line + "\nquit\n");
    EXPECT_EQ(run_studio("builtin:sphere --script set.txt", dir), 2) << line;
    const std::string err = test::read_file(dir / "studio.log");
    EXPECT_NE(err.find(message), std::string::npos) << line << "\n" << err;
  }
  // A missing mesh or a broken look on the command line is a one-line error and exit 2, as the CLI's are.
  test::write_file(dir / "broken.json", "{");
  for (const std::string args : {"/nonexistent/mesh.obj --screenshot none.png",
                                 "builtin:sphere --look broken.json --screenshot none.png"}) {
    EXPECT_EQ(run_studio(args, dir), 2) << args;
    std::stringstream err;
    err << std::ifstream(dir / "studio.log").rdbuf();
    const std::string text = err.str();
    EXPECT_EQ(text.rfind("airbrush-studio: ", 0), 0u) << text;
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
    EXPECT_FALSE(fs::exists(dir / "none.png"));
  }
}

TEST(StudioSession, XdotoolDragTurnsTheView) {
  if (!have_xdotool()) GTEST_SKIP() << "xvfb-run or xdotool missing";
  const auto dir = test::output_dir("studio_xdotool");
  // Screenshots before and after a drag across the viewport.
  ASSERT_EQ(run_with_xdotool("builtin:head", dir,
                             "import -window root before.png\n"
                             "xdotool mousemove 700 400 mousedown 1 mousemove 760 400 mousemove 820 410 "
                             "mousemove 880 420 mouseup 1\n"
                             "sleep 2\nimport -window root after.png\n"),
            0)
      << std::ifstream(dir / "log.txt").rdbuf();
  const Image before = read_image((dir / "before.png").string()),
              after = read_image((dir / "after.png").string());
  EXPECT_GT(mean_difference(before, after), 0.002) << "the drag turned the head";
}

TEST(StudioSession, TheLinesPanelTurnsOnSuggestiveContoursAndHiddenLinesLive) {
  if (!have_xdotool()) GTEST_SKIP() << "xvfb-run or xdotool missing";
  const auto dir = test::output_dir("studio_lines_panel");
  // The Lines panel sits at a fixed place (8, 556), so its rows do too: the "hidden lines" slider (a click
  // half-way along sets about half the opacity), then the "suggestive" kind's checkbox (which opens its
  // threshold's row above the slider). The autosave, every 5 s, shows what the clicks changed in the
  // document; a copy is kept before the studio is stopped (a clean exit removes it).
  fs::remove(dir / "r.json");
  fs::remove(dir / "seen.json");
  ASSERT_EQ(run_with_xdotool("builtin:head", dir,
                             "import -window root before.png\n"
                             "xdotool mousemove 124 862 click 1\nsleep 1\n"
                             "xdotool mousemove 25 793 click 1\nsleep 7\n"
                             "import -window root after.png\ncp r.json seen.json\n"),
            0)
      << std::ifstream(dir / "log.txt").rdbuf();
  const std::optional<studio::StudioDocument> doc = studio::read_recovery((dir / "seen.json").string());
  ASSERT_TRUE(doc.has_value()) << "no autosave after the clicks";
  EXPECT_TRUE(doc->look.strokes.suggestive.enabled);
  EXPECT_GT(doc->look.strokes.hidden_opacity, 0.3f);
  EXPECT_LT(doc->look.strokes.hidden_opacity, 0.7f);
  const Image before = read_image((dir / "before.png").string()),
              after = read_image((dir / "after.png").string());
  EXPECT_GT(viewport_difference(before, after), 0.001) << "the new lines show in the viewport";
}

// A click on the sphere in the viewport selects it (the Lines panel's title says so), and the crease
// slider then sets the sphere's own rule, not the look: as a user does it, with the mouse.
TEST(StudioSession, AClickOnAPartMakesThePanelsEditThatPart) {
  if (!have_xdotool()) GTEST_SKIP() << "xvfb-run or xdotool missing";
  const auto dir = test::output_dir("studio_part_click");
  test::write_file(dir / "figure.obj", test::sphere_and_plane_obj(0.3f));
  fs::remove(dir / "r.json");
  fs::remove(dir / "seen.json");
  ASSERT_EQ(run_with_xdotool("figure.obj", dir,
                             "xdotool mousemove 750 437 click 1\nsleep 1\n"
                             "xdotool mousemove 190 615 click 1\nsleep 7\n"
                             "import -window root after.png\ncp r.json seen.json\n"),
            0)
      << std::ifstream(dir / "log.txt").rdbuf();
  const std::optional<studio::StudioDocument> doc = studio::read_recovery((dir / "seen.json").string());
  ASSERT_TRUE(doc.has_value()) << "no autosave after the clicks";
  EXPECT_EQ(doc->look.crease_degrees, default_look().crease_degrees) << "the look's crease is as it was";
  ASSERT_EQ(doc->look.parts.size(), 1u);
  const PartRule& rule = doc->look.parts[0];
  EXPECT_EQ(rule.match, "sphere");
  ASSERT_TRUE(rule.lines.is_object() && rule.lines.contains("crease_degrees")) << rule.lines.dump();
  EXPECT_GT(rule.lines["crease_degrees"].get<float>(), default_look().crease_degrees + 5.0f);
  EXPECT_FALSE(rule.shading.is_object()) << "only what changed";
}

// Parts in a scripted session on a sphere crossing a plane: a click on the sphere selects it, and what
// the panels then edit becomes the sphere's own rule; the plane's toggle hides it; an image dropped on the
// sphere is its map; undo takes one step back; and the export is what the CLI renders with the saved look.
TEST(StudioSession, PartsArePickedHiddenAndGivenTheirOwnLook) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  const auto dir = test::output_dir("studio_parts");
  test::write_file(dir / "figure.obj", test::sphere_and_plane_obj(0.3f));
  Image blue(64, 64, glm::vec4(0, 0, 0, 1));
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      if (glm::length(glm::vec2(x - 31.5f, y - 31.5f)) < 30.0f)
        blue.at(x, y) = glm::vec4(0.1f, 0.2f, 0.9f, 1);
  write_image(blue, (dir / "blue.png").string());
  const std::string centre = "750,437", plane_corner = "1000,180";
  std::ofstream(dir / "session.txt") << "screenshot all.png\n"
                                     << "click " << centre << "\n"
                                     << "set /lines/ridge/width 5\n"
                                     << "click 360,40\n"  // the background: the whole look again
                                     << "set /lines/valley/width 4\n"
                                     << "show_part plane off\n"
                                     << "screenshot hidden.png\n"
                                     << "drop blue.png " << centre << "\n"
                                     << "save_look look.json\n"
                                     << "export studio.png 200x200\n"
                                     << "undo\n"
                                     << "save_look undone.json\n"
                                     << "quit\n";
  ASSERT_EQ(run_studio("figure.obj --script session.txt", dir), 0)
      << std::ifstream(dir / "studio.log").rdbuf();
  const nlohmann::json look = nlohmann::json::parse(std::ifstream(dir / "look.json"));
  ASSERT_TRUE(look.contains("parts")) << look.dump(2);
  const nlohmann::json& rules = look["parts"];
  const auto rule = [&](const std::string& match) {
    for (const nlohmann::json& r : rules)
      if (r["match"] == match) return r;
    ADD_FAILURE() << "no rule for " << match << " in " << rules.dump(2);
    return nlohmann::json::object();
  };
  EXPECT_EQ(rules.size(), 2u) << rules.dump(2);
  const nlohmann::json sphere = rule("sphere"), plane = rule("plane");
  EXPECT_EQ(sphere.value("/lines/ridge/width"_json_pointer, 0.0), 5.0)
      << "the edit made while it was selected";
  EXPECT_FALSE(sphere.contains("/lines/valley"_json_pointer)) << "the whole look's edit is the look's";
  EXPECT_EQ(look.value("/lines/valley/width"_json_pointer, 0.0), 4.0);
  EXPECT_EQ(sphere.value("/shading/source"_json_pointer, ""), "image");
  EXPECT_EQ(sphere.value("/shading/image/path"_json_pointer, ""), fs::absolute(dir / "blue.png").string());
  EXPECT_EQ(plane.value("visible", true), false);
  const nlohmann::json undone = nlohmann::json::parse(std::ifstream(dir / "undone.json"));
  EXPECT_FALSE(undone.contains("/parts/0/shading"_json_pointer) ||
               undone.contains("/parts/1/shading"_json_pointer))
      << "undo took the dropped map back: " << undone.dump(2);
  EXPECT_EQ(undone["parts"].size(), 2u);

  const Image all = read_image((dir / "all.png").string()),
              hidden = read_image((dir / "hidden.png").string());
  const auto at = [](const Image& im, const std::string& xy) {
    const auto comma = xy.find(',');
    return glm::vec3(im.at(std::stoi(xy.substr(0, comma)), std::stoi(xy.substr(comma + 1))));
  };
  EXPECT_GT(glm::length(at(all, plane_corner) - at(hidden, plane_corner)), 0.1f) << "the plane is gone";
  EXPECT_LT(glm::length(at(all, centre) - at(hidden, centre)), 0.02f) << "the sphere stays";
  // The export is the CLI's picture of the figure in the saved look: the plane hidden, the sphere blue.
  const auto r =
      test::run_cli("render '" + (dir / "figure.obj").string() + "' --look '" + (dir / "look.json").string() +
                    "' --size 200x200 -o '" + (dir / "cli.png").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Image studio = read_image((dir / "studio.png").string()),
              cli = read_image((dir / "cli.png").string());
  ASSERT_EQ(studio.pixels.size(), cli.pixels.size());
  EXPECT_LT(mean_difference(studio, cli), 1e-4) << "the same picture";
  const glm::vec3 middle(studio.at(100, 100));
  EXPECT_GT(middle.z, middle.x + 0.2f) << "the sphere shaded by the dropped blue sphere";
}

}  // namespace
}  // namespace airbrush

namespace airbrush {
namespace {

TEST(StudioSession, AColorAndADepthCueSetInThePanelsRenderAsTheCliRendersThem) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  const auto dir = test::output_dir("studio_color_cue");
  test::write_file(dir / "color.txt",
                   "set /shading/color \"#3050a0\"\nset /depth_cue/strength 0.8\n"
                   "set /depth_cue/near 0.2\nsave_look look.json\nexport studio.png 160x200\n"
                   "quit\n");
  ASSERT_EQ(run_studio("builtin:head --script color.txt", dir), 0)
      << std::ifstream(dir / "studio.log").rdbuf();
  const auto r = test::run_cli("render builtin:head --size 160x200 --look '" + (dir / "look.json").string() +
                               "' -o '" + (dir / "cli.png").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto plain =
      test::run_cli("render builtin:head --size 160x200 -o '" + (dir / "plain.png").string() + "'");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const Image studio = read_image((dir / "studio.png").string()),
              cli = read_image((dir / "cli.png").string());
  ASSERT_EQ(studio.pixels.size(), cli.pixels.size());
  EXPECT_LE(worst_difference(studio, cli), 1e-6f) << "the same picture";
  EXPECT_GT(mean_difference(studio, read_image((dir / "plain.png").string())), 0.02) << "and not today's";
  const std::string saved = test::read_file(dir / "look.json");
  EXPECT_NE(saved.find("\"color\": \"#3050a0\""), std::string::npos) << saved;
}

}  // namespace
}  // namespace airbrush

namespace airbrush {
namespace {

TEST(StudioSession, TheViewsTurntableIsRecordedToAVideoWhileTheWindowStaysLive) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  if (std::system("command -v ffprobe >/dev/null 2>&1") != 0) GTEST_SKIP() << "ffprobe is not installed";
  const auto dir = test::output_dir("studio_record");
  test::write_file(dir / "record.txt", "record turn.mp4 12 96x120\nrecord frames.png 3 48x60\nquit\n");
  ASSERT_EQ(run_studio("builtin:head:32 --script record.txt", dir), 0)
      << std::ifstream(dir / "studio.log").rdbuf();
  const auto r = test::run_command(
      "ffprobe -v error -count_frames -show_entries stream=nb_read_frames,width,height "
      "-of csv=p=0 '" +
      (dir / "turn.mp4").string() + "'");
  EXPECT_EQ(r.out, "96,120,12\n") << r.err;
  for (const char* name : {"frames_0000.png", "frames_0001.png", "frames_0002.png"})
    EXPECT_EQ(read_image((dir / name).string()).width, 48) << name;
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string().find("airbrush-tmp"), std::string::npos) << entry.path();
}

}  // namespace
}  // namespace airbrush
