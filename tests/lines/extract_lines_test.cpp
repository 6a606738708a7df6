// Feature lines against analytic cases.
#include <gtest/gtest.h>

#include <map>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "airbrush/geometry/procedural.h"
#include "airbrush/lines/extract_lines.h"

namespace airbrush {
namespace {

FeatureLines lines_of(const MeshTopology& t, const View& v, float crease = 60.0f,
                      glm::vec3 light = {0, 0, 1}) {
  LineParams p;
  p.crease_degrees = crease;
  p.light = light;
  return extract_lines(t, v, p);
}

TEST(ExtractLines, CubeSeenFromACorner) {
  const MeshTopology t = build_topology(make_cube());
  for (const View& v : {View::ortho({-1, -1, -1}), View::perspective({4, 4, 4})}) {
    const FeatureLines l = lines_of(t, v, 60.0f, {1, 1, 1});
    EXPECT_EQ(l.count(LineKind::contour_warm) + l.count(LineKind::contour_cool), 6u);
    EXPECT_EQ(l.count(LineKind::ridge), 3u);
    EXPECT_EQ(l.count(LineKind::valley), 0u);
    EXPECT_EQ(l.count(LineKind::boundary), 0u);
    // The three ridges meet at the corner nearest the eye, vertex 7 = (1,1,1).
    for (const auto& e : l[LineKind::ridge]) EXPECT_TRUE(e.x == 7 || e.y == 7);
  }
}

TEST(ExtractLines, CubeSeenFaceOn) {
  const MeshTopology t = build_topology(make_cube());
  for (const View& v : {View::ortho({0, 0, -1}), View::perspective({0, 0, 5})}) {
    const FeatureLines l = lines_of(t, v);
    EXPECT_EQ(l.count(LineKind::contour_warm) + l.count(LineKind::contour_cool), 4u);
    EXPECT_EQ(l.count(LineKind::ridge), 0u) << "the face diagonal is flat";
    const FeatureLines all = lines_of(t, v, 0.0f);
    EXPECT_EQ(all.count(LineKind::ridge) + all.count(LineKind::valley), 1u)
        << "at 0 degrees every front edge is a crease";
  }
}

TEST(ExtractLines, SphereSilhouetteIsAClosedRingThatGrowsWithResolution) {
  std::size_t previous = 0;
  for (int bands : {8, 16, 32, 64}) {
    const MeshTopology t = build_topology(make_sphere(bands));
    const FeatureLines l = lines_of(t, View::ortho({0.3f, -0.2f, -1.0f}));
    const auto& warm = l[LineKind::contour_warm];
    const auto& cool = l[LineKind::contour_cool];
    std::map<std::uint32_t, int> degree;
    const glm::vec3 axis = glm::normalize(glm::vec3(0.3f, -0.2f, -1.0f));
    for (const auto* list : {&warm, &cool})
      for (const auto& e : *list) {
        ++degree[e.x], ++degree[e.y];
        for (auto v : {e.x, e.y}) EXPECT_LT(std::abs(glm::dot(t.positions[v], axis)), 3.2f / bands);
      }
    for (auto [v, d] : degree) EXPECT_EQ(d % 2, 0) << "the ring is closed";
    const std::size_t n = warm.size() + cool.size();
    EXPECT_GT(n, previous * 3 / 2) << bands;
    previous = n;
    EXPECT_EQ(l.count(LineKind::ridge), 0u);
  }
}

TEST(ExtractLines, WarmAndCoolSwapWhenTheLightFlips) {
  const MeshTopology t = build_topology(make_sphere(32));
  const View v = View::ortho({0, 0, -1});
  const FeatureLines a = lines_of(t, v, 60.0f, {1, 0.3f, 0});
  const FeatureLines b = lines_of(t, v, 60.0f, {-1, -0.3f, 0});
  EXPECT_GT(a.count(LineKind::contour_warm), 0u);
  EXPECT_GT(a.count(LineKind::contour_cool), 0u);
  EXPECT_EQ(a[LineKind::contour_warm], b[LineKind::contour_cool]);
  EXPECT_EQ(a[LineKind::contour_cool], b[LineKind::contour_warm]);
}

TEST(ExtractLines, WarmSilhouetteEdgesFaceTheLight) {
  // On a unit sphere a point's position is its normal: every warm edge lies on the lit half, every cool one
  // on the other, for lights all round the contour (so a warm/cool swap fails here, not only on a GPU).
  const MeshTopology t = build_topology(make_sphere(64));
  const View v = View::ortho({0, 0, -1});
  for (const glm::vec3 light : {glm::vec3(1, 0.3f, 0), glm::vec3(-0.2f, 1, 0.4f), glm::vec3(-1, -1, -0.5f)}) {
    const glm::vec3 l = glm::normalize(light);
    const FeatureLines lines = lines_of(t, v, 60.0f, l);
    ASSERT_GT(lines.count(LineKind::contour_warm), 20u);
    ASSERT_GT(lines.count(LineKind::contour_cool), 20u);
    for (const LineKind kind : {LineKind::contour_warm, LineKind::contour_cool})
      for (const glm::uvec2& e : lines[kind]) {
        const float facing = glm::dot(glm::normalize(t.positions[e.x] + t.positions[e.y]), l);
        if (kind == LineKind::contour_warm)
          EXPECT_GT(facing, -0.05f) << "a warm edge faces away from the light";
        else
          EXPECT_LT(facing, 0.05f) << "a cool edge faces the light";
      }
    // And the edges well inside the lit half are all warm.
    std::size_t lit = 0, lit_warm = 0;
    for (const LineKind kind : {LineKind::contour_warm, LineKind::contour_cool})
      for (const glm::uvec2& e : lines[kind])
        if (glm::dot(glm::normalize(t.positions[e.x] + t.positions[e.y]), l) > 0.2f)
          ++lit, lit_warm += kind == LineKind::contour_warm;
    EXPECT_GT(lit, 10u);
    EXPECT_EQ(lit_warm, lit);
  }
}

TEST(ExtractLines, TorusInnerRingGivesValleys) {
  const MeshTopology t = build_topology(make_torus(1.0f, 0.35f, 24, 12));
  // From above, with a threshold below the angle between neighbouring faces.
  const FeatureLines l = lines_of(t, View::ortho({0, -1, 0}), 10.0f);
  ASSERT_GT(l.count(LineKind::valley), 0u);
  ASSERT_GT(l.count(LineKind::ridge), 0u);
  for (const auto& e : l[LineKind::valley]) {
    const glm::vec3 mid = 0.5f * (t.positions[e.x] + t.positions[e.y]);
    EXPECT_LT(glm::length(glm::vec2(mid.x, mid.z)), 1.0f) << "valleys lie on the inner half";
  }
}

TEST(ExtractLines, ConcaveDentGivesValleys) {
  // A cube whose +z face is pushed in to a point at its centre: four concave edges meet there.
  Mesh m = make_cube();
  m.triangles.erase(m.triangles.end() - 2, m.triangles.end());
  m.positions.push_back({0, 0, 0.4f});
  const std::uint32_t c = 8, q[4] = {4, 5, 7, 6};
  for (int k = 0; k < 4; ++k) m.triangles.push_back({q[k], q[(k + 1) % 4], c});
  const MeshTopology t = build_topology(m);
  EXPECT_EQ(t.flipped_faces, 0u);
  const FeatureLines l = lines_of(t, View::ortho({0, 0, -1}), 20.0f);
  ASSERT_EQ(l.count(LineKind::valley), 4u);
  for (const auto& e : l[LineKind::valley]) EXPECT_EQ(e.y, c);
}

TEST(ExtractLines, BoundaryAndNonManifoldAreViewIndependent) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0.5f, 1, 0}, {0.5f, -1, 0}, {0.5f, 0, 1}};
  m.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  const MeshTopology t = build_topology(m);
  for (const View& v : {View::ortho({0, 0, -1}), View::ortho({0, 0, 1}), View::perspective({3, -2, 1})}) {
    const FeatureLines l = lines_of(t, v);
    EXPECT_EQ(l.count(LineKind::boundary), 6u);
    EXPECT_EQ(l.count(LineKind::nonmanifold), 1u);
  }
}

// Found by fuzz_mesh_lines (clang's UBSan): every triangle collapses, so the topology has no faces.
TEST(ExtractLines, AMeshWhoseTrianglesAllCollapseHasNoLines) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 0, 0}};
  m.triangles = {{0, 0, 1}, {0, 2, 1}, {1, 1, 1}};
  const MeshTopology t = build_topology(m);
  ASSERT_EQ(t.face_count(), 0u);
  for (const View& v : {View::ortho({0, 0, -1}), View::perspective({3, -2, 1})})
    for (LineKind k : {LineKind::boundary, LineKind::contour_warm, LineKind::ridge})
      EXPECT_EQ(lines_of(t, v).count(k), 0u);
}

TEST(ExtractLines, ParallelEqualsSerialAndReusesScratch) {
  const MeshTopology t = build_topology(make_head(64));
  LineParams p;
  p.crease_degrees = 20.0f;
  p.light = glm::normalize(glm::vec3(-1, 1, 1));
  const View v = View::perspective({1.5f, 0.5f, 4.0f});
  const FeatureLines parallel = extract_lines(t, v, p);
  p.serial = true;
  const FeatureLines serial = extract_lines(t, v, p);
  EXPECT_EQ(parallel, serial);
  EXPECT_GT(parallel.total(), 100u);
  FeatureLines again;
  LineScratch scratch;
  p.serial = false;
  for (int i = 0; i < 3; ++i) extract_lines(t, v, p, again, scratch);
  EXPECT_EQ(again, parallel);
}

}  // namespace
}  // namespace airbrush
