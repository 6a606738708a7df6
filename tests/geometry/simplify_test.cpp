// The studio's stand-in for dense meshes: near the asked size, and the same shape.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "airbrush/geometry/procedural.h"
#include "airbrush/geometry/simplify.h"
#include "airbrush/geometry/topology.h"

namespace airbrush {
namespace {

TEST(SimplifiedMesh, NearTheTargetAndTheSameShape) {
  const MeshTopology sphere = build_topology(make_sphere(256));
  ASSERT_GT(sphere.face_count(), 100000u);
  const Mesh small = simplified_mesh(sphere, 5000);
  EXPECT_LE(small.triangles.size(), 7500u);
  EXPECT_GE(small.triangles.size(), 1000u);
  // Every kept vertex still lies on the unit sphere, and the stand-in is still closed and as large.
  for (const glm::vec3& p : small.positions) EXPECT_NEAR(glm::length(p), 1.0f, 0.01f);
  const MeshTopology t = build_topology(small);
  EXPECT_EQ(t.boundary_edges, 0u);
  const Bounds b = compute_bounds(t.positions);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(b.max[k] - b.min[k], 2.0f, 0.04f) << k;
  // Only used vertices are kept.
  EXPECT_EQ(t.vertex_count(), small.positions.size());
}

TEST(SimplifiedMesh, AMeshUnderTheTargetComesBackAsItIs) {
  const MeshTopology cube = build_topology(make_cube());
  const Mesh same = simplified_mesh(cube, 100);
  EXPECT_EQ(same.triangles, cube.triangles);
  EXPECT_EQ(same.positions, cube.positions);
}

}  // namespace
}  // namespace airbrush
