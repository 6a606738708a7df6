// `airbrush lines --strokes` over a sequence: a frame a line, each stroke with its id and u, tracked
// through turntables and mesh sequences; --coherence measures pop and drift.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "../geometry/animated_gltf.h"
#include "../test_support.h"

namespace airbrush {
namespace {

using test::q;
using test::run_cli;

std::vector<nlohmann::json> frames_of(const std::string& out) {
  std::vector<nlohmann::json> frames;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) frames.push_back(nlohmann::json::parse(line));
  return frames;
}

// Checks that every stroke of a frame has an id and u growing along its points, and returns the ids.
std::set<std::uint32_t> ids_of(const nlohmann::json& frame) {
  std::set<std::uint32_t> ids;
  for (const auto& s : frame["strokes"]) {
    EXPECT_TRUE(s.contains("id"));
    ids.insert(s["id"].get<std::uint32_t>());
    float last = -1e9f;
    for (const auto& p : s["points"]) {
      EXPECT_EQ(p.size(), 5u);
      EXPECT_GE(p[4].get<float>(), last - 1e-3f);
      last = p[4].get<float>();
    }
  }
  return ids;
}

TEST(CliStrokeSequence, ATurntablePrintsAFrameALineWithIdsKeptFromFrameToFrame) {
  const auto r = run_cli("lines builtin:head --strokes --turntable 72 --frames 0:5 --size 240x300 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<nlohmann::json> frames = frames_of(r.out);
  ASSERT_EQ(frames.size(), 6u);
  std::set<std::uint32_t> before;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i]["frame"], int(i));
    const std::set<std::uint32_t> ids = ids_of(frames[i]);
    EXPECT_EQ(ids.size(), frames[i]["strokes"].size()) << "one id per stroke";
    if (i > 0) {
      std::size_t shared = 0;
      for (std::uint32_t id : ids) shared += before.count(id);
      EXPECT_GE(2 * shared, ids.size()) << "most strokes go on, 5 degrees on; frame " << i;
      EXPECT_EQ(frames[i]["tracking"]["kept"].get<std::size_t>(), shared);
    }
    before = ids;
  }
  // --frames picks frames out of the same run.
  const auto part = run_cli("lines builtin:head --strokes --turntable 72 --frames 3:4 --size 240x300 --json");
  ASSERT_EQ(part.exit_code, 0) << part.err;
  const auto two = frames_of(part.out);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0]["frame"], 3);
  EXPECT_EQ(two[0]["strokes"].size(), frames[3]["strokes"].size()) << "the same strokes as in the full run";
  // A single view's strokes stay as they were: no id, four values a point.
  const auto still = run_cli("lines builtin:sphere --strokes --size 100x100 --json");
  ASSERT_EQ(still.exit_code, 0) << still.err;
  const auto j = nlohmann::json::parse(still.out);
  EXPECT_FALSE(j["strokes"][0].contains("id"));
  EXPECT_EQ(j["strokes"][0]["points"][0].size(), 4u);
}

TEST(CliStrokeSequence, CoherenceIsMeasuredTrackedAndWithUResetEveryFrame) {
  const auto r =
      run_cli("lines builtin:head --strokes --turntable 360 --frames 0:40 --size 320x400 --coherence --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frames"], 41);
  EXPECT_EQ(j["steps"], 40);
  const double pop = j["tracked"]["pop"], drift = j["tracked"]["drift_pixels"];
  EXPECT_GE(pop, 0.0);
  EXPECT_LT(pop, 0.03);
  EXPECT_EQ(j["reset"]["pop"].get<double>(), pop) << "which strokes show does not depend on u";
  EXPECT_LT(drift, 0.5);
  EXPECT_GT(j["reset"]["drift_pixels"].get<double>(), 2.0 * drift);
  const auto text = run_cli("lines builtin:sphere --strokes --turntable 8 --size 100x100 --coherence");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("tracked: pop"), std::string::npos) << text.out;
}

// A cylinder bent by `bend` along x (x += bend * y^2), as an OBJ of one topology whatever the bend.
void write_cylinder(const std::filesystem::path& path, float bend, bool extra_vertex = false) {
  std::ofstream f(path);
  const int rings = 16, around = 32;
  for (int i = 0; i < rings; ++i)
    for (int k = 0; k < around; ++k) {
      const float y = -1.0f + 2.0f * float(i) / float(rings - 1), a = 6.2831853f * float(k) / float(around);
      f << "v " << 0.5f * std::cos(a) + bend * y * y << " " << y << " " << 0.5f * std::sin(a) << "\n";
    }
  if (extra_vertex) f << "v 0 0 0\n";
  for (int i = 0; i + 1 < rings; ++i)
    for (int k = 0; k < around; ++k) {
      const int a = i * around + k + 1, b = i * around + (k + 1) % around + 1;
      f << "f " << a << " " << b + around << " " << b << "\nf " << a << " " << a + around << " " << b + around
        << "\n";
    }
}

TEST(CliStrokeSequence, AMeshSequenceIsTrackedThroughItsVertices) {
  const auto dir = test::output_dir("cli_stroke_sequence_bend");
  for (int i = 0; i < 5; ++i) write_cylinder(dir / ("bend_" + std::to_string(i) + ".obj"), 0.02f * float(i));
  const std::string glob = q((dir / "bend_*.obj").string());
  const auto r = run_cli("lines --sequence " + glob + " --strokes --size 200x300 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto frames = frames_of(r.out);
  ASSERT_EQ(frames.size(), 5u);
  const std::set<std::uint32_t> first = ids_of(frames[0]);
  for (std::size_t i = 1; i < frames.size(); ++i) {
    EXPECT_EQ(ids_of(frames[i]), first) << "the same strokes, bent a little; frame " << i;
    EXPECT_EQ(frames[i]["tracking"]["new"], 0);
  }
  const auto coherence = run_cli("lines --sequence " + glob + " --strokes --size 200x300 --coherence --json");
  ASSERT_EQ(coherence.exit_code, 0) << coherence.err;
  const auto c = nlohmann::json::parse(coherence.out);
  EXPECT_LT(c["tracked"]["pop"].get<double>(), 0.02);
  EXPECT_LT(c["tracked"]["drift_pixels"].get<double>(), 0.5);
  // A frame of another topology is an error naming it.
  write_cylinder(dir / "bend_5.obj", 0.1f, true);
  const auto bad = run_cli("lines --sequence " + glob + " --strokes --size 200x300 --json");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("bend_5.obj: has another topology"), std::string::npos) << bad.err;
}

TEST(CliStrokeSequence, AGltfAnimationPlaysAsASequenceAtTheFps) {
  const auto dir = test::output_dir("cli_stroke_sequence_animate");
  const std::string strip = q(test::skinned_strip(dir));
  // One second at 4 fps: five frames, the strip bending, its boundary one stroke throughout.
  const auto r =
      run_cli("lines " + strip + " --animate --fps 4 --strokes --kinds boundary --size 120x160 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto frames = frames_of(r.out);
  ASSERT_EQ(frames.size(), 5u);
  const std::set<std::uint32_t> first = ids_of(frames[0]);
  EXPECT_EQ(first.size(), 1u);
  for (const auto& f : frames) EXPECT_EQ(ids_of(f), first) << "frame " << f["frame"];
  EXPECT_NE(frames[0]["strokes"][0]["points"].dump(), frames[4]["strokes"][0]["points"].dump()) << "it moves";
  // Bad requests: a mesh without an animation, a built-in mesh, two sequences at once.
  std::ofstream(dir / "still.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const std::pair<std::string, const char*> cases[] = {
      {"lines " + q(dir / "still.obj") + " --animate --strokes", "glTF or GLB files only"},
      {"lines builtin:head --animate --strokes", "--animate"},
      {"lines " + strip + " --animate --turntable 3 --strokes", "one sequence at a time"},
      {"lines " + strip + " --animate --fps 4 --frames 2:9 --strokes", "--frames"},
  };
  for (const auto& [args, says] : cases) {
    const auto bad = run_cli(args);
    EXPECT_EQ(bad.exit_code, 2) << args;
    EXPECT_NE(bad.err.find(says), std::string::npos) << args << ": " << bad.err;
  }
}

// The measures: 360 frames, a degree a frame, at 1024x1280, on a scanned head and a bust.
TEST(CliStrokeSequence, RealHeadsTurnWithLittlePopAndDrift) {
  if (test::kUnderSanitizers) GTEST_SKIP() << "a measure on large meshes; the Release suite runs it";
  const auto data = test::shared_data();
  if (data.empty()) GTEST_SKIP() << "../shared/data is absent";
  for (const char* mesh :
       {"meshes/human/leeperrysmith_head.glb", "meshes/human/demosthenes_bust_lowres.obj"}) {
    const auto r =
        run_cli("lines " + q(data / mesh) + " --strokes --turntable 360 --size 1024x1280 --coherence --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_LE(j["tracked"]["pop"].get<double>(), 0.02) << mesh;
    EXPECT_LE(j["tracked"]["drift_pixels"].get<double>(), 0.5) << mesh;
    EXPECT_GT(j["reset"]["drift_pixels"].get<double>(), 3.0 * j["tracked"]["drift_pixels"].get<double>())
        << mesh;
  }
}

TEST(CliStrokeSequence, BadRequestsAreOneLineErrors) {
  const std::pair<const char*, const char*> cases[] = {
      {"lines builtin:sphere --turntable 4", "--turntable"},
      {"lines builtin:sphere --strokes --coherence", "--coherence"},
      {"lines builtin:sphere --strokes --coherence --turntable 1", "--coherence"},
      {"lines builtin:sphere --strokes --turntable 4 --frames 3:9", "--frames"},
      {"lines builtin:sphere --strokes --turntable 4 --sequence 'x*.obj'", "--sequence"},
      {"lines --strokes --sequence '/nonexistent/*.obj'", "matches no file"},
  };
  for (const auto& [args, names] : cases) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find(names), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace
}  // namespace airbrush
