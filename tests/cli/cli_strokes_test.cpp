// `airbrush lines --strokes`: the visible strokes of a view as screen-space polylines, framed as render.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "../test_support.h"
#include "airbrush/geometry/load_mesh.h"

namespace airbrush {
namespace {

using test::run_cli;

TEST(CliStrokes, ASpheresContourIsOneClosedWarmToCoolStrokeOnTheFramedCircle) {
  for (const char* projection : {"--view-dir 0,0,-1 --ortho", "--eye 0,0,6 --ortho"}) {
    const auto r = run_cli(std::string("lines builtin:sphere:128 ") + projection +
                           " --size 512x512 --margin 0 --strokes --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["width"], 512);
    EXPECT_EQ(j["projection"], "orthographic");
    EXPECT_TRUE(j.contains("triangles"));
    ASSERT_EQ(j["strokes"].size(), 1u) << projection;
    const auto& s = j["strokes"][0];
    EXPECT_EQ(s["kind"], "contour");
    EXPECT_TRUE(s["closed"].get<bool>());
    float warm_min = 1, warm_max = 0, worst = 0;
    for (const auto& p : s["points"]) {
      ASSERT_EQ(p.size(), 4u);
      // The sphere, margin 0, touches the shorter side: a circle of radius 256 about the centre.
      worst = std::max(worst,
                       std::abs(std::hypot(p[0].get<float>() - 256.0f, p[1].get<float>() - 256.0f) - 256.0f));
      EXPECT_GT(p[2].get<float>(), 0.0f);  // in front of the eye
      warm_min = std::min(warm_min, p[3].get<float>()), warm_max = std::max(warm_max, p[3].get<float>());
    }
    EXPECT_LT(worst, 0.2f) << projection;
    EXPECT_EQ(warm_min, 0.0f);
    EXPECT_EQ(warm_max, 1.0f);
  }
}

TEST(CliStrokes, KindsAndHiddenPartsOnRequest) {
  // A torus seen from above its plane: the inner contour is partly hidden by the near tube.
  const std::string view = "lines builtin:torus:48 --eye 0,2,5 --size 400x400 --strokes --json";
  const auto j = nlohmann::json::parse(run_cli(view).out);
  const auto with_hidden = nlohmann::json::parse(run_cli(view + " --hidden").out);
  EXPECT_GT(with_hidden["strokes"].size(), j["strokes"].size());
  bool hidden = false;
  for (const auto& s : with_hidden["strokes"]) hidden |= s.contains("visible") && !s["visible"].get<bool>();
  EXPECT_TRUE(hidden);
  const auto polygonal = nlohmann::json::parse(run_cli(view + " --kinds silhouette").out);
  EXPECT_GT(polygonal["stroke_counts"]["silhouette"].get<int>(), 0);
  EXPECT_EQ(polygonal["stroke_counts"]["contour"].get<int>(), 0);
  for (const auto& s : polygonal["strokes"]) EXPECT_EQ(s["kind"], "silhouette");
}

TEST(CliStrokes, BadRequestsAreOneLineErrors) {
  for (const auto& [args, where] : std::vector<std::pair<std::string, std::string>>{
           {"--view-dir 0,0,-1 --strokes --kinds contour,wiggle", "--kinds"},
           {"--view-dir 0,0,-1 --strokes --crease 40 --crease-low 60", "--crease-low"},
           {"--view-dir 0,0,-1 --strokes --size 0x10", "--size"},
           {"--view-dir 0,0,-1 --strokes --min-length -1", "--min-length"},
           {"--view-dir 0,0,-1 --strokes --suggestive-threshold nan", "--suggestive-threshold"},
           {"--strokes --view-dir 0,0,0", "--view-dir: must not be zero"},
           {"--strokes --fov 200", "--fov: must be from 1 to 170"},
           {"--strokes --margin -1", "--margin: must be from 0 to 10"},
           {"--strokes --light 0,0,0", "--light: must not be zero"}}) {
    const auto r = run_cli("lines builtin:sphere " + args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(r.err.rfind("airbrush: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(where), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace
}  // namespace airbrush

namespace airbrush {
namespace {

TEST(CliStrokes, SmallClosedContourLoopsAreDroppedBelowTheLooksLoopSize) {
  // A large sphere and, beside it, a speck: its whole contour loop spans a few pixels.
  const auto dir = test::output_dir("cli_strokes_loops");
  std::string obj;
  const Mesh sphere = load_mesh("builtin:sphere:16");
  for (const auto& [scale, offset] : {std::pair{1.0f, 0.0f}, std::pair{0.02f, 1.6f}})
    for (const glm::vec3& p : sphere.positions)
      obj += "v " + std::to_string(scale * p.x + offset) + " " + std::to_string(scale * p.y) + " " +
             std::to_string(scale * p.z) + "\n";
  const auto n = sphere.positions.size();
  for (std::size_t s = 0; s < 2; ++s)
    for (const glm::uvec3& t : sphere.triangles)
      obj += "f " + std::to_string(t.x + 1 + s * n) + " " + std::to_string(t.y + 1 + s * n) + " " +
             std::to_string(t.z + 1 + s * n) + "\n";
  test::write_file(dir / "speck.obj", obj);
  test::write_file(dir / "keep.json", R"({"lines": {"min_loop_pixels": 0}})");
  const auto count = [&](const std::string& look) {
    const auto r =
        test::run_cli("lines " + (dir / "speck.obj").string() + " --strokes --json --size 256x160" +
                      (look.empty() ? "" : " --look " + (dir / look).string()));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out)["stroke_counts"]["contour"].get<int>();
  };
  EXPECT_EQ(count(""), 1) << "the speck's loop (about 3 px) is dropped by the default of 8 px";
  EXPECT_EQ(count("keep.json"), 2) << "and kept when the look keeps every loop";
}

}  // namespace
}  // namespace airbrush
