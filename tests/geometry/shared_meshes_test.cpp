// Property sweeps over every mesh under ../shared/data/meshes (skipped when it is absent).
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "../test_support.h"
#include "airbrush/core/error.h"
#include "airbrush/geometry/load_mesh.h"
#include "airbrush/lines/extract_lines.h"

namespace airbrush {
namespace {

namespace fs = std::filesystem;

TEST(SharedMeshes, EveryMeshLoadsWithSoundTopologyAndLines) {
  AIRBRUSH_REQUIRE_SHARED_DATA();
  const auto meshes = test::shared_meshes();
  ASSERT_GE(meshes.size(), 15u);
  for (const fs::path& path : meshes) {
    SCOPED_TRACE(path.string());
    Mesh mesh;
    try {
      mesh = load_mesh(path.string());
    } catch (const Error& e) {
      // An awkward mesh may be refused, but only with a clear one-line error naming it.
      EXPECT_NE(path.string().find("awkward"), std::string::npos) << e.what();
      EXPECT_EQ(e.where(), path.string());
      continue;
    }
    const MeshTopology t = build_topology(mesh);
    EXPECT_GT(t.face_count(), 0u);
    EXPECT_EQ(t.face_count() + t.dropped_faces, mesh.triangles.size());
    for (const auto& n : t.vertex_normals) ASSERT_TRUE(std::isfinite(n.x + n.y + n.z));
    for (const auto& n : t.face_normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-4f);
    if (t.boundary_edges == 0 && t.nonmanifold_edges == 0) {
      // Closed manifold: every edge has two faces, and V - E + F = 2C - 2g is even and at most 2C.
      EXPECT_EQ(2 * t.edge_count(), 3 * t.face_count());
      const long chi = static_cast<long>(t.vertex_count()) - static_cast<long>(t.edge_count()) +
                       static_cast<long>(t.face_count());
      EXPECT_EQ(chi % 2, 0);
      EXPECT_LE(chi, 2 * static_cast<long>(t.component_count));
    }
    const Bounds b = compute_bounds(t.positions);
    const glm::vec3 eye = b.center() + 2.5f * (b.max - b.min) * glm::vec3(0.3f, 0.4f, 1.0f);
    LineParams p;
    p.light = glm::normalize(glm::vec3(-1, 1, 1));
    p.crease_degrees = 30.0f;
    const FeatureLines parallel = extract_lines(t, View::perspective(eye), p);
    p.serial = true;
    EXPECT_EQ(parallel, extract_lines(t, View::perspective(eye), p));
    if (t.boundary_edges == 0 && t.nonmanifold_edges == 0 && t.nonorientable_components == 0) {
      EXPECT_GT(parallel.count(LineKind::contour_warm) + parallel.count(LineKind::contour_cool), 0u);
    }
  }
}

}  // namespace
}  // namespace airbrush
