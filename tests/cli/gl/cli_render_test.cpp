// airbrush render and look, as a user runs them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "../../geometry/animated_gltf.h"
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

TEST(CliRender, ProfileTimesEachPassOfTheStats) {
  const auto r = run_cli("render builtin:sphere --size 64x64 --repeat 2 --stats --profile -o -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j["passes_ms"].is_array());
  std::vector<std::string> names;
  for (const auto& p : j["passes_ms"]) {
    names.push_back(p["pass"].get<std::string>());
    EXPECT_GE(p["ms"].get<double>(), 0.0);
  }
  EXPECT_EQ(names.front(), "clear");
  EXPECT_NE(std::find(names.begin(), names.end(), "shade"), names.end());
  EXPECT_FALSE(nlohmann::json::parse(run_cli("render builtin:sphere --size 64x64 --stats -o -").out)
                   .contains("passes_ms"));
  for (const char* args : {"--profile -o -", "--profile -o x.png", "--stats --profile -o x.svg"}) {
    const auto bad = run_cli(std::string("render builtin:sphere --size 64x64 ") + args);
    EXPECT_EQ(bad.exit_code, 2) << args;
    EXPECT_EQ(bad.err.rfind("airbrush: --profile: ", 0), 0u) << bad.err;
  }
}

// A picture's alpha mask (alpha over a half): its bounding box, area and the box's size.
struct Mask {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  double area = 0;
  int width() const { return x1 - x0 + 1; }
  int height() const { return y1 - y0 + 1; }
};

Mask mask_of(const Image& im) {
  Mask m;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      if (im.at(x, y).w > 0.5f)
        m.x0 = std::min(m.x0, x), m.x1 = std::max(m.x1, x), m.y0 = std::min(m.y0, y),
        m.y1 = std::max(m.y1, y), m.area += 1;
  return m;
}

// Where the picture is brightest: the mean position of its brightest 2% of covered pixels.
glm::vec2 brightest(const Image& im) {
  std::vector<std::pair<float, glm::vec2>> lit;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      if (im.at(x, y).w > 0.99f)
        lit.push_back({glm::dot(glm::vec3(im.at(x, y)), glm::vec3(1)), glm::vec2(x, y)});
  std::sort(lit.begin(), lit.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  glm::vec2 sum(0.0f);
  const std::size_t n = std::max<std::size_t>(1, lit.size() / 50);
  for (std::size_t i = 0; i < n && i < lit.size(); ++i) sum += lit[i].second;
  return sum / float(n);
}

// Intersection over union of two masks of one size.
double mask_iou(const Image& a, const Image& b) {
  double both = 0, either = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const bool in_a = a.pixels[i].w > 0.5f, in_b = b.pixels[i].w > 0.5f;
    both += in_a && in_b, either += in_a || in_b;
  }
  return either > 0 ? both / either : 1.0;
}

// The picture turned half a turn in its plane.
Image turned_half(const Image& im) {
  Image out(im.width, im.height);
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) out.at(im.width - 1 - x, im.height - 1 - y) = im.at(x, y);
  return out;
}

class Renders {
 public:
  explicit Renders(const char* name) : dir_(test::output_dir(name)) {}
  /// `airbrush render ARGS` at 64x64 (unless ARGS sizes it) into an EXR of its own, read back (linear,
  /// straight alpha).
  Image operator()(const std::string& args) {
    // An output of its own, absent before, so a run that writes nothing cannot pass on an earlier file.
    const auto out = (dir_ / ("r" + std::to_string(run_++) + ".exr")).string();
    std::filesystem::remove(out);
    // Transparent unless asked otherwise, so the alpha is the figure's mask.
    const std::string size = args.find("--size") == std::string::npos ? " --size 64x64" : "";
    const std::string clear =
        args.find("--background") == std::string::npos ? " --background transparent" : "";
    const auto r = run_cli("render " + args + size + clear + " -o '" + out + "'");
    EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
    if (!std::filesystem::exists(out)) {
      ADD_FAILURE() << args << ": no picture";
      return Image(64, 64);
    }
    return read_image(out);
  }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  int run_ = 0;
};

TEST(CliRender, TurntableFramesTurnByEqualStepsFramedAlike) {
  Renders render("cli_turntable");
  const auto spin = [&](const std::string& mesh, int frames) {
    const auto r =
        run_cli("render " + mesh + " --size 64x64 --no-blur --background transparent --turntable " +
                std::to_string(frames) + " -o '" + (render.dir() / "spin.exr").string() + "'");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::vector<Image> out;
    for (int i = 0; i < frames; ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "spin_%04d.exr", i);
      EXPECT_TRUE(std::filesystem::exists(render.dir() / name)) << name;
      out.push_back(read_image((render.dir() / name).string()));
      std::filesystem::remove(render.dir() / name);
    }
    return out;
  };
  // A cube turned by quarter turns about its up axis shows the same outline every frame; by thirds, not.
  const std::vector<Image> quarters = spin("builtin:cube --view-dir 0,-0.5,-1", 4),
                           thirds = spin("builtin:cube --view-dir 0,-0.5,-1", 3);
  for (int i = 1; i < 4; ++i) EXPECT_GT(mask_iou(quarters[0], quarters[i]), 0.97) << i;
  EXPECT_LT(mask_iou(thirds[0], thirds[1]), 0.95);
  // The head turns (its profile is another outline) and every frame shares one framing: the same height.
  const std::vector<Image> head = spin("builtin:head", 4);
  EXPECT_LT(mask_iou(head[0], head[1]), 0.9);
  for (int i = 1; i < 4; ++i) EXPECT_NEAR(mask_of(head[i]).y0, mask_of(head[0]).y0, 1) << i;
}

// Each view option does what it says, checked on the picture (every line method runs headless too).
TEST(CliRender, EveryOptionWorksHeadless) {
  Renders render("cli_render_options");
  // The light: the highlight lies towards it (eye space: x right, y up).
  const glm::vec2 upper_left = brightest(render("builtin:sphere --no-lines --no-blur --light -1,1,1")),
                  lower_right = brightest(render("builtin:sphere --no-lines --no-blur --light 1,-1,1"));
  EXPECT_LT(upper_left.x, 30.0f);
  EXPECT_LT(upper_left.y, 30.0f);
  EXPECT_GT(lower_right.x, 34.0f);
  EXPECT_GT(lower_right.y, 34.0f);
  // --up turns the picture: the head, taller than wide, lies on its side.
  const Mask upright = mask_of(render("builtin:head --no-lines")),
             side = mask_of(render("builtin:head --no-lines --up 1,0,0"));
  EXPECT_GT(upright.height(), upright.width());
  EXPECT_GT(side.width(), side.height());
  // --fov from a fixed eye: half the angle, about twice the size (tan 20 / tan 10 = 2.06).
  const Mask narrow = mask_of(render("builtin:sphere --eye 0,0,8 --target 0,0,0 --fov 20")),
             wide = mask_of(render("builtin:sphere --eye 0,0,8 --target 0,0,0 --fov 40"));
  EXPECT_NEAR(double(narrow.width()) / wide.width(), 2.06, 0.2);
  // --margin: a margin of 1 frames twice what the sphere spans.
  const Mask tight = mask_of(render("builtin:sphere --margin 0")),
             loose = mask_of(render("builtin:sphere --margin 1"));
  EXPECT_GE(tight.width(), 60);
  EXPECT_NEAR(double(tight.width()) / loose.width(), 2.0, 0.15);
  // --ortho: a cube seen along its diagonal is the same turned half a turn; in perspective from near, not.
  const Image ortho = render("builtin:cube --ortho --eye 2,2,2 --target 0,0,0"),
              near = render("builtin:cube --eye 1.6,1.6,1.6 --target 0,0,0 --fov 90");
  EXPECT_GT(mask_iou(ortho, turned_half(ortho)), 0.95);
  EXPECT_LT(mask_iou(near, turned_half(near)), 0.9);
  // --view-dir: the torus seen along its axis shows its hole; from the front, its middle is covered.
  EXPECT_LT(render("builtin:torus --view-dir 0,-1,0").at(32, 32).w, 0.5f);
  EXPECT_GT(render("builtin:torus --view-dir 0,0,-1").at(32, 32).w, 0.5f);
  // --background: transparent, or a color; the surface over it either way.
  const Image clear = render("builtin:cube --line-method stencil --background transparent"),
              red = render("builtin:cube --background ff0000");
  EXPECT_EQ(clear.at(0, 0).w, 0.0f);
  EXPECT_GT(red.at(0, 0).x, 0.9f);
  EXPECT_LT(red.at(0, 0).y, 0.05f);
  EXPECT_GT(clear.at(32, 32).w, 0.99f);
  // Lines darken the picture whatever the method draws them with; --no-blur keeps it sharper.
  const auto luminance = [](const Image& im) {
    double sum = 0;
    for (const auto& p : im.pixels) sum += p.x + p.y + p.z;
    return sum;
  };
  const double bare = luminance(render("builtin:torus --no-lines"));
  for (const char* method : {"strokes", "cpu", "stencil", "geometry"})
    EXPECT_LT(luminance(render(std::string("builtin:torus --line-method ") + method)), bare - 10.0) << method;
  EXPECT_FALSE(render("builtin:torus --no-blur").pixels == render("builtin:torus").pixels);
  if (!test::shared_data().empty()) {
    // A matcap: the sphere takes its colors (Blender's clay is grey, not the default skin).
    const auto matcap = (test::shared_data() / "matcaps/blender/clay_studio.png").string();
    const glm::vec4 middle = render("builtin:sphere --matcap '" + matcap + "'").at(32, 32);
    EXPECT_LT(std::abs(middle.x - middle.z), 0.1f) << "grey";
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

namespace airbrush {
namespace {

TEST(CliRender, ColorTakesAToneAndTheMeshsOwnColorsAndRefusesWhatIsMissing) {
  const auto dir = test::output_dir("cli_render_color");
  const std::string out = (dir / "c.png").string();
  const auto tone = test::run_cli("render builtin:sphere:16 --size 48x48 --color monk-9 -o " + out);
  ASSERT_EQ(tone.exit_code, 0) << tone.err;
  const auto plain = test::run_cli("render builtin:sphere:16 --size 48x48 -o " + (dir / "p.png").string());
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_LT(read_image(out).at(24, 24).r, 0.5f * read_image((dir / "p.png").string()).at(24, 24).r)
      << "a dark tone darkens the skin";
  const auto bad = test::run_cli("render builtin:sphere:16 --size 48x48 --color teal -o " + out);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err.rfind("airbrush: --color: expected", 0), 0u) << bad.err;
  const auto none = test::run_cli("render builtin:sphere:16 --size 48x48 --color vertex -o " + out);
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("no vertex colors"), std::string::npos) << none.err;
  EXPECT_EQ(std::count(none.err.begin(), none.err.end(), '\n'), 1) << none.err;
}

}  // namespace
}  // namespace airbrush

namespace airbrush {
namespace {

namespace fs = std::filesystem;

TEST(CliRender, ACameraPathRendersEachKeyAsThatCameraWould) {
  const auto dir = test::output_dir("cli_render_camera_path");
  test::write_file(dir / "path.json", R"({"keys": [
      {"time": 0, "eye": [0, 0, 6], "target": [0, 0, 0], "fov": 30},
      {"time": 0.5, "eye": [4, 1.5, 4], "target": [0, 0.3, 0], "fov": 24},
      {"time": 1, "eye": [6, 0, 0], "target": [0, 0, 0], "fov": 30}]})");
  const std::string mesh = "builtin:torus:16 --size 64x48";
  const auto r = test::run_cli("render " + mesh + " --camera-path '" + (dir / "path.json").string() +
                               "' --fps 4 -o '" + (dir / "p.png").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(fs::exists(dir / ("p_000" + std::to_string(i) + ".png"))) << i;
  EXPECT_FALSE(fs::exists(dir / "p_0005.png")) << "0 to 1 s at 4 fps: five frames";
  const auto key = test::run_cli("render " + mesh + " --eye 4,1.5,4 --target 0,0.3,0 --fov 24 -o '" +
                                 (dir / "key.png").string() + "'");
  ASSERT_EQ(key.exit_code, 0) << key.err;
  const Image a = read_image((dir / "p_0002.png").string()), b = read_image((dir / "key.png").string());
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  EXPECT_TRUE(std::equal(a.pixels.begin(), a.pixels.end(), b.pixels.begin()))
      << "frame 2 is the key at 0.5 s";
  const auto some = test::run_cli("render " + mesh + " --camera-path '" + (dir / "path.json").string() +
                                  "' --fps 4 --frames 3:4 -o '" + (dir / "q.png").string() + "'");
  ASSERT_EQ(some.exit_code, 0) << some.err;
  EXPECT_TRUE(fs::exists(dir / "q_0003.png") && fs::exists(dir / "q_0004.png") &&
              !fs::exists(dir / "q_0002.png"));
  for (const auto& [args, message] :
       {std::pair{"--turntable 4", "one sequence at a time"}, std::pair{"--eye 1,2,3", "camera path gives"},
        std::pair{"--fps 4 --frames 0:9", "past the sequence's last frame 4"}}) {
    const auto bad = test::run_cli("render " + mesh + " --camera-path '" + (dir / "path.json").string() +
                                   "' " + args + " -o '" + (dir / "x.png").string() + "'");
    EXPECT_EQ(bad.exit_code, 2) << args;
    EXPECT_NE(bad.err.find(message), std::string::npos) << args << ": " << bad.err;
  }
}

}  // namespace
}  // namespace airbrush

namespace airbrush {
namespace {

// A cylinder around y, bent a little more in each frame: one topology, other positions.
std::string bent_cylinder_obj(float bend, int rings = 12, int around = 24) {
  std::string obj;
  for (int r = 0; r <= rings; ++r)
    for (int a = 0; a < around; ++a) {
      const float y = -1.0f + 2.0f * r / rings, t = 6.2831853f * a / around;
      const float x = 0.4f * std::cos(t) + bend * y * y, z = 0.4f * std::sin(t);
      obj += "v " + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + "\n";
    }
  for (int r = 0; r < rings; ++r)
    for (int a = 0; a < around; ++a) {
      const int v0 = r * around + a + 1, v1 = r * around + (a + 1) % around + 1;
      obj += "f " + std::to_string(v0) + " " + std::to_string(v1) + " " + std::to_string(v1 + around) + "\n";
      obj += "f " + std::to_string(v0) + " " + std::to_string(v1 + around) + " " +
             std::to_string(v0 + around) + "\n";
    }
  return obj;
}

TEST(CliRender, AMeshSequenceOfADeformingCylinderMatchesItsFramesRenderedOneByOne) {
  const auto dir = test::output_dir("cli_render_sequence");
  fs::create_directories(dir / "frames");
  for (int i = 0; i < 3; ++i)
    test::write_file(dir / "frames" / ("bend_" + std::to_string(i) + ".obj"), bent_cylinder_obj(0.15f * i));
  const std::string view = " --size 64x80 --eye 0,0.5,5 --target 0,0,0 --no-blur";
  const auto r = test::run_cli("render --sequence '" + (dir / "frames").string() + "/*.obj'" + view +
                               " -o '" + (dir / "seq.png").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (int i = 0; i < 3; ++i) {
    const auto one =
        test::run_cli("render '" + (dir / "frames" / ("bend_" + std::to_string(i) + ".obj")).string() + "'" +
                      view + " -o '" + (dir / "one.png").string() + "'");
    ASSERT_EQ(one.exit_code, 0) << one.err;
    const Image a = read_image((dir / ("seq_000" + std::to_string(i) + ".png")).string()),
                b = read_image((dir / "one.png").string());
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    EXPECT_TRUE(std::equal(a.pixels.begin(), a.pixels.end(), b.pixels.begin())) << "frame " << i;
  }
  // A frame of another topology is named; a glob that matches nothing is an error too.
  test::write_file(dir / "frames" / "bend_3.obj", bent_cylinder_obj(0.5f, 10));
  const auto bad = test::run_cli("render --sequence '" + (dir / "frames").string() + "/*.obj'" + view +
                                 " -o '" + (dir / "bad.png").string() + "'");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("bend_3.obj: has another topology"), std::string::npos) << bad.err;
  const auto none = test::run_cli("render --sequence '" + (dir / "none").string() + "/*.obj' -o '" +
                                  (dir / "x.png").string() + "'");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("matches no file"), std::string::npos) << none.err;
}

TEST(CliRender, AGltfAnimationRendersItsFramesFromItsFirstPose) {
  const auto dir = test::output_dir("cli_render_animate");
  const std::string strip = "'" + test::skinned_strip(dir).string() + "'";
  const std::string view = " --size 64x80 --eye 0,1,6 --target 0,1,0 --no-blur";
  const auto r = test::run_cli("render " + strip + " --animate --fps 4" + view + " -o '" +
                               (dir / "bend.png").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "bend_0004.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "bend_0005.png")) << "one second at 4 fps: 5 frames";
  // Frame 0 is the rest pose: the file rendered as a still, byte for byte; the last frame bends.
  ASSERT_EQ(test::run_cli("render " + strip + view + " -o '" + (dir / "still.png").string() + "'").exit_code,
            0);
  const Image first = read_image((dir / "bend_0000.png").string()),
              still = read_image((dir / "still.png").string()),
              last = read_image((dir / "bend_0004.png").string());
  ASSERT_EQ(first.pixels.size(), still.pixels.size());
  EXPECT_TRUE(std::equal(first.pixels.begin(), first.pixels.end(), still.pixels.begin()));
  EXPECT_FALSE(std::equal(first.pixels.begin(), first.pixels.end(), last.pixels.begin()));
}

}  // namespace
}  // namespace airbrush
