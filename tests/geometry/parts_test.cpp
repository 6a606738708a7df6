// Parts: kept on load from OBJ groups and materials, glTF nodes and primitives and several files; welded
// each alone; chosen by globs; the curves where they cross; the edges where they meet on screen.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "../part_meshes.h"
#include "../test_support.h"
#include "airbrush/core/error.h"
#include "airbrush/geometry/load_mesh.h"
#include "airbrush/geometry/mesh_parts.h"
#include "airbrush/geometry/topology.h"
#include "airbrush/lines/figure_strokes.h"
#include "airbrush/lines/intersections.h"
#include "airbrush/lines/mesh_data.h"

namespace airbrush {
namespace {

std::vector<std::string> names_of(const std::vector<MeshPart>& parts) {
  std::vector<std::string> out;
  for (const MeshPart& p : parts) out.push_back(p.name);
  return out;
}

TEST(Parts, ObjObjectsGroupsAndMaterialsAreParts) {
  const auto dir = test::output_dir("parts_obj");
  // Two quads sharing an edge (vertices 2 and 3), in two groups; a face in two groups takes the first; a
  // group named again later gathers its faces; a material change within a group splits it by material.
  test::write_file(dir / "figure.obj", R"(v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 2 0 0
v 2 1 0
g skin
usemtl Face
f 1 2 3 4
g cloth body
f 2 5 6 3
g skin
usemtl Lips
f 1 3 4
o Hat
f 4 3 6
)");
  const Mesh mesh = load_mesh((dir / "figure.obj").string());
  EXPECT_EQ(names_of(mesh.parts), (std::vector<std::string>{"skin/Face", "cloth", "skin/Lips", "Hat"}));
  EXPECT_EQ(mesh.parts[0].material, "Face");
  EXPECT_EQ(mesh.parts[1].material, "Face") << "the material in use carries on into the next group";
  EXPECT_EQ(mesh.parts[0].face_count, 2u);
  EXPECT_EQ(mesh.parts[2].first_face, 4u);
  EXPECT_EQ(mesh.parts[3].face_count, 1u);
  // Welded within each part only: the shared edge is a boundary of both quads, no edge joins two parts.
  const MeshTopology t = build_topology(mesh);
  EXPECT_EQ(t.parts.size(), 4u);
  for (std::size_t e = 0; e < t.edge_count(); ++e) {
    if (t.edge_faces[e].y >= kNonmanifoldEdge) continue;
    EXPECT_EQ(t.part_of(t.edge_faces[e].x), t.part_of(t.edge_faces[e].y)) << "edge " << e;
  }
  EXPECT_EQ(t.vertex_count(), 4u + 4u + 3u + 3u);
  for (std::uint32_t f = 0; f < t.face_count(); ++f)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(t.part_of_vertex(t.triangles[f][k]), t.part_of(f));
}

TEST(Parts, GltfNodesInstancingOneMeshAreTwoPartsWhereTheirTransformsPutThem) {
  const auto dir = test::output_dir("parts_gltf");
  test::write_file(dir / "pair.gltf", test::instanced_cube_gltf());
  const Mesh mesh = load_mesh((dir / "pair.gltf").string());
  ASSERT_EQ(names_of(mesh.parts), (std::vector<std::string>{"Figure/Left", "Figure/Right"}));
  EXPECT_EQ(mesh.parts[0].material, "Skin");
  EXPECT_EQ(mesh.parts[1].face_count, 12u);
  const MeshTopology t = build_topology(mesh);
  const std::vector<PartFacts> facts = part_facts(t);
  EXPECT_NEAR(facts[0].bounds.min.x, -3.0f, 1e-5f);
  EXPECT_NEAR(facts[0].bounds.max.x, -1.0f, 1e-5f);
  EXPECT_NEAR(facts[1].bounds.min.x, 1.5f, 1e-5f);
  EXPECT_NEAR(facts[1].bounds.max.y, 0.5f, 1e-5f) << "scaled by its node";
  EXPECT_TRUE(facts[0].closed && facts[1].closed);
}

TEST(Parts, SeveralFilesAreOneFigureWithEachFilesPartsUnderItsStem) {
  const auto dir = test::output_dir("parts_files");
  test::write_file(dir / "spheres.obj", test::two_spheres_obj(8));
  const Mesh figure = load_meshes({(dir / "spheres.obj").string(), "builtin:cube"});
  EXPECT_EQ(names_of(figure.parts), (std::vector<std::string>{"spheres/left", "spheres/right", "cube"}));
  EXPECT_EQ(figure.parts[2].first_face, figure.parts[1].end_face());
  EXPECT_EQ(figure.triangles.size(), figure.parts[2].end_face());
}

TEST(Parts, GlobsKeepAndHidePartsByNameOrMaterialAndAGlobThatMatchesNothingIsAnError) {
  const std::vector<MeshPart> parts = {
      {"body", "Skin"}, {"joint-neck", ""}, {"joint-hip", ""}, {"helper-l-eye", "Eye"}};
  EXPECT_EQ(kept_parts(parts, {{}, {"joint-*"}}), (std::vector<bool>{true, false, false, true}));
  EXPECT_EQ(kept_parts(parts, {{"body", "Eye"}, {}}), (std::vector<bool>{true, false, false, true}));
  EXPECT_EQ(kept_parts(parts, {{"*"}, {"helper-?-eye"}}), (std::vector<bool>{true, true, true, false}));
  EXPECT_EQ(split_globs("joint-*, helper-*,,"), (std::vector<std::string>{"joint-*", "helper-*"}));
  try {
    kept_parts(parts, {{}, {"helpr-*"}});
    ADD_FAILURE() << "a glob that matches nothing";
  } catch (const Error& e) {
    EXPECT_TRUE(e.names_field());
    EXPECT_EQ(e.message_as_options(), "--hide: 'helpr-*' matches no part");
  }
  EXPECT_THROW(kept_parts(parts, {{"nothing"}, {}}), Error);
  EXPECT_THROW(kept_parts(parts, {{}, {"*"}}), Error) << "nothing left to draw";
}

TEST(Intersections, ASphereCrossingAPlaneMeetsItOnOneClosedCircle) {
  const auto dir = test::output_dir("parts_intersection");
  test::write_file(dir / "sp.obj", test::sphere_and_plane_obj(0.3f));
  const auto mesh = load_mesh_data((dir / "sp.obj").string());
  IntersectionStats stats;
  const std::vector<SpaceCurve> curves = intersection_curves(mesh->topology(), false, &stats);
  ASSERT_EQ(curves.size(), 1u);
  const SpaceCurve& c = curves[0];
  EXPECT_TRUE(c.closed);
  EXPECT_EQ(c.part, 0u);
  EXPECT_EQ(c.other_part, 1u);
  EXPECT_GT(c.points.size(), 200u);
  const float radius = std::sqrt(1.0f - 0.3f * 0.3f);
  for (const glm::vec3& p : c.points) {
    EXPECT_NEAR(p.z, 0.3f, 1e-5f);
    // The points lie on the sphere's faces: within their chords' sagitta of the true circle.
    EXPECT_NEAR(glm::length(glm::vec2(p)), radius, 2e-3f);
  }
  EXPECT_GT(stats.bvh_bytes, 0u);
  // One part alone crosses nothing, and a sphere does not cross itself.
  const auto sphere = mesh->with_parts({true, false});
  EXPECT_TRUE(sphere->intersection_curves(false).empty());
  EXPECT_TRUE(sphere->intersection_curves(true).empty());
}

TEST(PartBoundaries, WhereTwoPartsMeetOnScreenNotWhereOneHidesTheOther) {
  DepthRaster r;
  r.width = 20, r.height = 10;
  r.depth.assign(200, 5.0f);
  r.part.assign(200, 1);
  for (int y = 0; y < 10; ++y)
    for (int x = 10; x < 20; ++x) r.part[std::size_t(y) * 20 + x] = 2;
  std::vector<Stroke> strokes;
  part_boundary_strokes(r, 0.01f, 0.0f, strokes);
  ASSERT_EQ(strokes.size(), 1u);
  EXPECT_EQ(strokes[0].kind, StrokeKind::part_boundary);
  for (const glm::vec4& p : strokes[0].points) EXPECT_FLOAT_EQ(p.x, 10.0f);
  EXPECT_NEAR(strokes[0].screen_length(), 9.0f, 1.01f);
  // The right half much nearer: it hides the left, and its contour says so; no part boundary.
  for (int y = 0; y < 10; ++y)
    for (int x = 10; x < 20; ++x) r.depth[std::size_t(y) * 20 + x] = 3.0f;
  part_boundary_strokes(r, 0.01f, 0.0f, strokes);
  EXPECT_TRUE(strokes.empty());
}

}  // namespace
}  // namespace airbrush
