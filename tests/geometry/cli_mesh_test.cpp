// The info and lines subcommands, as a user runs them.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../test_support.h"

namespace airbrush {
namespace {

using test::run_cli;

TEST(CliInfo, JsonHasTheDocumentedKeys) {
  const auto r = run_cli("info builtin:cube --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"triangles", "vertices", "edges", "boundary_edges", "nonmanifold_edges",
                          "components", "dropped_faces", "flipped_faces", "bounds"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["triangles"], 12);
  EXPECT_EQ(j["vertices"], 8);
  EXPECT_EQ(j["edges"], 18);
  EXPECT_EQ(j["bounds"]["min"][0], -1.0);
}

TEST(CliLines, CubeFromACornerAsJsonWithEdges) {
  const auto r = run_cli("lines builtin:cube --eye 4,4,4 --json --edges --repeat 3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"silhouette_warm", "silhouette_cool", "boundary", "nonmanifold", "ridge", "valley",
                          "triangles", "edges", "extract_ms_median"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["silhouette_warm"].get<int>() + j["silhouette_cool"].get<int>(), 6);
  EXPECT_EQ(j["ridge"], 3);
  EXPECT_EQ(j["edge_lists"]["ridge"].size(), 3u);
}

TEST(CliLines, LightDefaultsTowardsTheEyeAndCanFlip) {
  const auto toward = nlohmann::json::parse(run_cli("lines builtin:sphere --view-dir 0,0,-1 --json").out);
  EXPECT_GT(toward["silhouette_cool"].get<int>() + toward["silhouette_warm"].get<int>(), 0);
  const auto side =
      nlohmann::json::parse(run_cli("lines builtin:sphere --view-dir 0,0,-1 --light 1,0,0 --json").out);
  const auto flip =
      nlohmann::json::parse(run_cli("lines builtin:sphere --view-dir 0,0,-1 --light -1,0,0 --json").out);
  EXPECT_EQ(side["silhouette_warm"], flip["silhouette_cool"]);
  EXPECT_GT(side["silhouette_warm"].get<int>(), 0);
}

TEST(CliErrors, BadInputIsOneLineExitTwo) {
  const auto dir = test::output_dir("cli_errors");
  test::write_file(dir / "bad.ply",
                   "ply\nformat binary_little_endian 1.0\nelement vertex 100\nproperty float x\n"
                   "property float y\nproperty float z\nend_header\nabc");
  for (const std::string& args : std::vector<std::string>{
           "info /nonexistent/mesh.obj", "info " + dir.string(), "info " + (dir / "bad.ply").string(),
           "lines builtin:cube --view-dir 1,2", "lines builtin:cube", "lines builtin:nothing --eye 1,1,1"}) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
  }
}

TEST(CliHelp, EveryCommandHasHelp) {
  for (const char* cmd : {"--help", "info --help", "lines --help"}) {
    const auto r = run_cli(cmd);
    EXPECT_EQ(r.exit_code, 0) << cmd;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << cmd;
  }
}

}  // namespace
}  // namespace airbrush
