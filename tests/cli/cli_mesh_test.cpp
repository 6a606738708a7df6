// The info and lines subcommands, as a user runs them.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../part_meshes.h"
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

TEST(CliInfo, ExactCountsOnOpenAndNonManifoldMeshes) {
  const auto dir = test::output_dir("cli_info_counts");
  // A square of two triangles: open, 5 edges of which 4 on the boundary.
  test::write_file(dir / "square.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n");
  // Three triangles on one edge (a fin) and a separate triangle: 1 non-manifold edge, 9 boundary edges.
  test::write_file(dir / "fin.obj",
                   "v 0 0 0\nv 0 0 1\nv 1 0 0\nv -1 0 0\nv 0 1 0\n"
                   "v 5 0 0\nv 6 0 0\nv 5 1 0\n"
                   "f 1 2 3\nf 1 2 4\nf 1 2 5\nf 6 7 8\n");
  struct Expected {
    const char* file;
    int triangles, vertices, edges, boundary, nonmanifold, components;
  };
  for (const Expected& e :
       {Expected{"square.obj", 2, 4, 5, 4, 0, 1}, Expected{"fin.obj", 4, 8, 10, 9, 1, 2}}) {
    const auto r = run_cli("info '" + (dir / e.file).string() + "' --json");
    ASSERT_EQ(r.exit_code, 0) << e.file << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["triangles"], e.triangles) << e.file;
    EXPECT_EQ(j["vertices"], e.vertices) << e.file;
    EXPECT_EQ(j["edges"], e.edges) << e.file;
    EXPECT_EQ(j["boundary_edges"], e.boundary) << e.file;
    EXPECT_EQ(j["nonmanifold_edges"], e.nonmanifold) << e.file;
    EXPECT_EQ(j["components"], e.components) << e.file;
    EXPECT_EQ(j["dropped_faces"], 0) << e.file;
  }
}

TEST(CliLines, CubeFromACornerAsJsonWithEdges) {
  const auto r = run_cli("lines builtin:cube --eye 4,4,4 --json --edges --repeat 3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"contour_warm", "contour_cool", "boundary", "nonmanifold", "ridge", "valley",
                          "triangles", "edges", "extract_ms_median"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["contour_warm"].get<int>() + j["contour_cool"].get<int>(), 6);
  EXPECT_EQ(j["ridge"], 3);
  EXPECT_EQ(j["edge_lists"]["ridge"].size(), 3u);
}

// Each line belongs to one part (no edge joins two): counted per part, and listed beside the edges.
TEST(CliLines, EachLineHasItsPart) {
  const auto dir = test::output_dir("cli_lines_parts");
  test::write_file(dir / "spheres.obj", test::two_spheres_obj(16));
  const std::string mesh = "'" + (dir / "spheres.obj").string() + "'";
  const auto r = run_cli("lines " + mesh + " --eye 0,0,12 --json --edges");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["part_names"], nlohmann::json::array({"left", "right"}));
  for (const char* kind : {"contour_warm", "contour_cool"}) {
    const int left = j["parts"]["left"].value(kind, 0), right = j["parts"]["right"].value(kind, 0);
    EXPECT_EQ(left + right, j[kind].get<int>()) << kind;
    EXPECT_GT(left, 0) << kind;
    EXPECT_GT(right, 0) << kind;
    ASSERT_EQ(j["edge_parts"][kind].size(), j["edge_lists"][kind].size()) << kind;
    const auto& parts = j["edge_parts"][kind];
    EXPECT_EQ(std::count(parts.begin(), parts.end(), 0), left) << kind;
  }
  const int both = j["contour_warm"].get<int>() + j["contour_cool"].get<int>();
  EXPECT_EQ(j["parts"]["left"].value("contour_warm", 0) + j["parts"]["left"].value("contour_cool", 0),
            both / 2)
      << "two equal spheres seen from the middle";
  const auto hidden = run_cli("lines " + mesh + " --eye 0,0,12 --json --hide right");
  ASSERT_EQ(hidden.exit_code, 0) << hidden.err;
  const auto h = nlohmann::json::parse(hidden.out);
  EXPECT_EQ(h["part_names"], nlohmann::json::array({"left"}));
  EXPECT_EQ(h["parts"]["left"], j["parts"]["left"])
      << "from the same eye, the other sphere changes none of its lines";
  const auto text = run_cli("lines " + mesh + " --view-dir 0,0,-1");
  EXPECT_NE(text.out.find("part left:"), std::string::npos) << text.out;
}

TEST(CliLines, SearchesAgreeAndReportWhatTheyVisited) {
  const std::string base = "lines builtin:head --eye 0.4,0.3,3 --crease 20 --json --edges";
  const auto brute = nlohmann::json::parse(run_cli(base + " --search brute").out);
  const auto fast = run_cli(base + " --repeat 2");  // hierarchy is the default
  ASSERT_EQ(fast.exit_code, 0) << fast.err;
  const auto j = nlohmann::json::parse(fast.out);
  EXPECT_EQ(j["search"], "hierarchy");
  EXPECT_EQ(brute["search"], "brute");
  EXPECT_EQ(j["edge_lists"], brute["edge_lists"]) << "the same edges, in the same order";
  EXPECT_EQ(j["contour_segments"], brute["contour_segments"]);
  EXPECT_GT(j["contour_segments"].get<int>(), 0);
  EXPECT_EQ(brute["faces_visited"].get<double>(), 1.0);
  EXPECT_EQ(j["search_used"], "hierarchy") << "the smooth head is worth it";
  EXPECT_GT(j["faces_visited"].get<double>(), 0.0);
  EXPECT_LT(j["faces_visited"].get<double>(), 0.5);
  EXPECT_LT(j["contour_faces_visited"].get<double>(), 0.5);
  for (const char* key : {"hierarchy_build_ms", "hierarchy_bytes", "extract_ms_median", "contour_ms_median"})
    EXPECT_TRUE(j.contains(key)) << key;
  const auto bad = run_cli("lines builtin:cube --eye 1,1,1 --search magic");
  EXPECT_EQ(bad.exit_code, 2);
}

TEST(CliLines, LightDefaultsTowardsTheEyeAndCanFlip) {
  const auto toward = nlohmann::json::parse(run_cli("lines builtin:sphere --view-dir 0,0,-1 --json").out);
  EXPECT_GT(toward["contour_cool"].get<int>() + toward["contour_warm"].get<int>(), 0);
  const auto side =
      nlohmann::json::parse(run_cli("lines builtin:sphere --view-dir 0,0,-1 --light 1,0,0 --json").out);
  const auto flip =
      nlohmann::json::parse(run_cli("lines builtin:sphere --view-dir 0,0,-1 --light -1,0,0 --json").out);
  EXPECT_EQ(side["contour_warm"], flip["contour_cool"]);
  EXPECT_GT(side["contour_warm"].get<int>(), 0);
}

TEST(CliErrors, BadInputIsOneLineExitTwo) {
  const auto dir = test::output_dir("cli_errors");
  test::write_file(dir / "bad.ply",
                   "ply\nformat binary_little_endian 1.0\nelement vertex 100\nproperty float x\n"
                   "property float y\nproperty float z\nend_header\nabc");
  for (const std::string& args : std::vector<std::string>{
           "info /nonexistent/mesh.obj", "info " + dir.string(), "info " + (dir / "bad.ply").string(),
           "lines builtin:cube --view-dir 1,2", "lines builtin:cube --view-dir 0,0,0",
           "lines builtin:cube --eye 1,1,1 --view-dir 0,0,-1", "lines builtin:nothing --eye 1,1,1",
           "lines builtin:cube --fov 0", "lines builtin:cube --crease 200"}) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
  }
}

TEST(CliHelp, VersionIsTheProjects) {
  const auto r = run_cli("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "airbrush 0.2.0\n");
}

TEST(CliHelp, EveryCommandHasHelp) {
  // Every subcommand the top-level help lists, so a new command is covered as soon as it exists.
  const auto top = run_cli("--help");
  ASSERT_EQ(top.exit_code, 0);
  const std::size_t section = top.out.find("Subcommands:");
  ASSERT_NE(section, std::string::npos) << top.out;
  std::vector<std::string> commands;
  std::istringstream lines(top.out.substr(section));
  std::string line;
  std::getline(lines, line);
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string name;
    if (line.rfind("  ", 0) == 0 && words >> name) commands.push_back(name);
  }
  for (const char* expected : {"info", "lines", "envmap", "look", "render", "batch"})
    EXPECT_NE(std::find(commands.begin(), commands.end(), expected), commands.end()) << expected;
  for (const std::string& command : commands) {
    const auto r = run_cli(command + " --help");
    EXPECT_EQ(r.exit_code, 0) << command;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << command;
    EXPECT_NE(r.out.find(command), std::string::npos) << command;
    EXPECT_NE(r.out.find("Options:"), std::string::npos) << command << "\n" << r.out;
    EXPECT_TRUE(r.err.empty()) << command << ": " << r.err;
  }
}

}  // namespace
}  // namespace airbrush
