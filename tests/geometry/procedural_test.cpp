#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include "airbrush/core/error.h"
#include "airbrush/geometry/load_mesh.h"
#include "airbrush/geometry/procedural.h"
#include "airbrush/geometry/topology.h"

namespace airbrush {
namespace {

TEST(Procedural, SphereIsClosedUnitAndOutward) {
  const MeshTopology t = build_topology(make_sphere(16));
  EXPECT_EQ(t.boundary_edges, 0u);
  EXPECT_EQ(t.nonmanifold_edges, 0u);
  EXPECT_EQ(t.flipped_faces, 0u);
  EXPECT_EQ(t.component_count, 1u);
  EXPECT_EQ(static_cast<long>(t.vertex_count()) - static_cast<long>(t.edge_count()) +
                static_cast<long>(t.face_count()),
            2);
  for (std::size_t v = 0; v < t.vertex_count(); ++v) {
    EXPECT_NEAR(glm::length(t.positions[v]), 1.0f, 1e-5f);
    EXPECT_GT(glm::dot(t.vertex_normals[v], t.positions[v]), 0.99f);
  }
}

TEST(Procedural, TorusHasGenusOne) {
  const MeshTopology t = build_topology(make_torus(1.0f, 0.35f, 24, 12));
  EXPECT_EQ(t.boundary_edges, 0u);
  EXPECT_EQ(t.flipped_faces, 0u);
  EXPECT_EQ(static_cast<long>(t.vertex_count()) - static_cast<long>(t.edge_count()) +
                static_cast<long>(t.face_count()),
            0);
}

TEST(Procedural, HeadIsAClosedOrientedBustOfPortraitSize) {
  const MeshTopology t = build_topology(make_head());
  EXPECT_GE(t.face_count(), 20000u);
  EXPECT_LE(t.face_count(), 200000u);
  EXPECT_EQ(t.boundary_edges, 0u);
  EXPECT_EQ(t.nonmanifold_edges, 0u);
  EXPECT_EQ(t.component_count, 1u);
  EXPECT_EQ(t.flipped_faces, 0u);
  EXPECT_EQ(static_cast<long>(t.vertex_count()) - static_cast<long>(t.edge_count()) +
                static_cast<long>(t.face_count()),
            2);
  const Bounds b = compute_bounds(t.positions);
  EXPECT_GT(b.max.z, 0.9f);  // the nose points at the viewer
  EXPECT_GT(b.max.y - b.min.y, 2.0f);
}

TEST(Procedural, BuiltinSpecsAndErrors) {
  EXPECT_EQ(load_mesh("builtin:cube").triangles.size(), 12u);
  EXPECT_EQ(load_mesh("builtin:sphere:8").triangles.size(), 2u * 16u * 7u);
  EXPECT_THROW(load_mesh("builtin:teapot"), Error);
  EXPECT_THROW(load_mesh("builtin:sphere:x"), Error);
  EXPECT_THROW(load_mesh("builtin:sphere:1"), Error);
}

}  // namespace
}  // namespace airbrush
