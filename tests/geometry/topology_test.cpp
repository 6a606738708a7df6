// MeshTopology on constructed meshes: welding, dropping, edge kinds, components and orientation; and the
// faces' adjacency built from it.
#include <gtest/gtest.h>

#include <algorithm>

#include <glm/geometric.hpp>

#include "airbrush/geometry/face_adjacency.h"
#include "airbrush/geometry/procedural.h"
#include "airbrush/geometry/topology.h"

namespace airbrush {
namespace {

long euler(const MeshTopology& t) {
  return static_cast<long>(t.vertex_count()) - static_cast<long>(t.edge_count()) +
         static_cast<long>(t.face_count());
}

TEST(Topology, CubeEdgesAnglesAndConvexity) {
  const MeshTopology t = build_topology(make_cube());
  EXPECT_EQ(t.vertex_count(), 8u);
  EXPECT_EQ(t.edge_count(), 18u);
  EXPECT_EQ(euler(t), 2);
  int right_angles = 0, flat = 0;
  for (std::size_t e = 0; e < t.edge_count(); ++e) {
    if (std::abs(t.edge_cos_angle[e]) < 1e-6f) {
      ++right_angles;
      EXPECT_TRUE(t.edge_convex[e]) << "every cube edge is convex";
    }
    if (t.edge_cos_angle[e] > 0.999999f) ++flat;
  }
  EXPECT_EQ(right_angles, 12);
  EXPECT_EQ(flat, 6);
}

TEST(Topology, WeldsUvSeamsByExactPosition) {
  // Two triangles of a quad, each with its own copies of the shared corners (as an uv seam would have).
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}, {3, 4, 5}};
  const MeshTopology t = build_topology(m);
  EXPECT_EQ(t.vertex_count(), 4u);
  EXPECT_EQ(t.edge_count(), 5u);
  EXPECT_EQ(t.boundary_edges, 4u);
}

TEST(Topology, NegativeZeroWeldsWithZero) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-0.0f, 0, 0}, {0, -1, 0}};
  m.triangles = {{0, 1, 2}, {3, 4, 1}};
  EXPECT_EQ(build_topology(m).vertex_count(), 4u);
}

TEST(Topology, DropsRepeatedIndexAndZeroAreaFaces) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}, {0, 0, 0}};
  m.triangles = {{0, 1, 2}, {0, 0, 1}, {0, 1, 3}, {4, 0, 1}};  // repeat, collinear, repeat after welding
  const MeshTopology t = build_topology(m);
  EXPECT_EQ(t.face_count(), 1u);
  EXPECT_EQ(t.dropped_faces, 3u);
}

TEST(Topology, SourceIndicesMapEveryFaceAndVertexBackThroughWeldingDroppingAndReordering) {
  for (const char* spec : {"builtin:torus:12", "builtin:sphere:130"}) {  // in order, and Morton-sorted
    Mesh mesh = make_builtin(spec);
    mesh.triangles.push_back({0, 0, 1});  // dropped: not mapped
    const std::size_t seam = mesh.positions.size();
    mesh.positions.push_back(mesh.positions[mesh.triangles[0].x]);  // a second vertex at a position
    mesh.triangles[0].x = static_cast<std::uint32_t>(seam);
    const MeshTopology t = build_topology(mesh);
    ASSERT_EQ(t.source_face.size(), t.face_count()) << spec;
    ASSERT_EQ(t.source_vertex.size(), t.vertex_count()) << spec;
    std::vector<int> seen(mesh.triangles.size(), 0);
    for (std::size_t f = 0; f < t.face_count(); ++f) {
      const glm::uvec3 src = mesh.triangles[t.source_face[f]];
      ++seen[t.source_face[f]];
      for (int k = 0; k < 3; ++k) {  // the same corners, in some order (orientation may turn a face)
        const glm::vec3 p = t.positions[t.triangles[f][k]];
        EXPECT_TRUE(p == mesh.positions[src.x] || p == mesh.positions[src.y] || p == mesh.positions[src.z]);
      }
    }
    EXPECT_EQ(seen.back(), 0) << "the dropped face maps nowhere";
    EXPECT_EQ(std::count(seen.begin(), seen.end() - 1, 1), static_cast<long>(mesh.triangles.size() - 1));
    for (std::size_t v = 0; v < t.vertex_count(); ++v)
      EXPECT_EQ(t.positions[v], mesh.positions[t.source_vertex[v]]);
    EXPECT_EQ(std::count(t.source_vertex.begin(), t.source_vertex.end(), std::uint32_t(seam)), 0)
        << "the lowest source vertex at a position stands for it";
  }
}

TEST(Topology, BoundaryAndNonManifoldCounts) {
  // Three triangles fanned around the edge (0,1): one non-manifold edge, six boundary edges.
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0.5f, 1, 0}, {0.5f, -1, 0}, {0.5f, 0, 1}};
  m.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  const MeshTopology t = build_topology(m);
  EXPECT_EQ(t.edge_count(), 7u);
  EXPECT_EQ(t.nonmanifold_edges, 1u);
  EXPECT_EQ(t.boundary_edges, 6u);
  EXPECT_EQ(t.component_count, 1u);
  EXPECT_EQ(t.closed_component_count, 0u);
}

TEST(Topology, ComponentsAreCounted) {
  Mesh a = make_cube(), b = make_sphere(6);
  const auto base = static_cast<std::uint32_t>(a.positions.size());
  for (auto p : b.positions) a.positions.push_back(p + glm::vec3(5, 0, 0));
  for (auto t : b.triangles) a.triangles.push_back(t + glm::uvec3(base));
  const MeshTopology t = build_topology(a);
  EXPECT_EQ(t.component_count, 2u);
  EXPECT_EQ(t.closed_component_count, 2u);
  EXPECT_EQ(euler(t), 4);
}

TEST(Topology, InconsistentOrientationIsDetectedAndRepaired) {
  Mesh m = make_sphere(12);
  for (std::size_t f = 0; f < m.triangles.size(); f += 3) std::swap(m.triangles[f].y, m.triangles[f].z);
  const std::size_t broken = (m.triangles.size() + 2) / 3;

  const MeshTopology kept = build_topology(m, {.keep_orientation = true});
  EXPECT_GT(kept.inconsistent_edges, 0u);
  EXPECT_EQ(kept.flipped_faces, 0u);

  const MeshTopology fixed = build_topology(m);
  EXPECT_EQ(fixed.flipped_faces, broken);
  EXPECT_EQ(fixed.nonorientable_components, 0u);
  for (std::size_t f = 0; f < fixed.face_count(); ++f) {
    const glm::vec3 c = (fixed.positions[fixed.triangles[f].x] + fixed.positions[fixed.triangles[f].y] +
                         fixed.positions[fixed.triangles[f].z]) /
                        3.0f;
    ASSERT_GT(glm::dot(fixed.face_normals[f], c), 0.0f) << "face " << f << " points inwards";
  }
}

TEST(Topology, InsideOutClosedMeshIsTurnedOutwards) {
  Mesh m = make_cube();
  for (auto& t : m.triangles) std::swap(t.y, t.z);
  const MeshTopology t = build_topology(m);
  EXPECT_EQ(t.flipped_faces, 12u);
  EXPECT_EQ(t.face_normals[0], glm::vec3(-1, 0, 0));
}

TEST(Topology, MobiusStripIsNonOrientable) {
  Mesh m;
  const int n = 12;
  for (int i = 0; i < n; ++i) {
    const float u = 2.0f * 3.14159265f * i / n;
    for (int s : {-1, 1}) {
      const float w = 0.3f * s;
      m.positions.push_back({(1 + w * std::cos(u / 2)) * std::cos(u), (1 + w * std::cos(u / 2)) * std::sin(u),
                             w * std::sin(u / 2)});
    }
  }
  for (int i = 0; i < n; ++i) {
    std::uint32_t a = 2 * i, b = 2 * i + 1, c = 2 * ((i + 1) % n), d = c + 1;
    if (i == n - 1) std::swap(c, d);  // the half twist
    m.triangles.push_back({a, c, d});
    m.triangles.push_back({a, d, b});
  }
  const MeshTopology t = build_topology(m);
  EXPECT_EQ(t.nonorientable_components, 1u);
  EXPECT_EQ(t.component_count, 1u);
}

TEST(FaceAdjacency, EdgeOfTriangleFindsEitherOrderAndTheFirstOfRepeats) {
  const glm::uvec3 tri(7, 3, 9);
  EXPECT_EQ(edge_of_triangle(tri, {7, 3}), 0);
  EXPECT_EQ(edge_of_triangle(tri, {3, 7}), 0);
  EXPECT_EQ(edge_of_triangle(tri, {3, 9}), 1);
  EXPECT_EQ(edge_of_triangle(tri, {9, 3}), 1);
  EXPECT_EQ(edge_of_triangle(tri, {9, 7}), 2);
  EXPECT_EQ(edge_of_triangle(tri, {7, 9}), 2);
  EXPECT_EQ(edge_of_triangle(tri, {7, 8}), 3);
  EXPECT_EQ(edge_of_triangle(tri, {7, 7}), 3);
  EXPECT_EQ(edge_of_triangle(glm::uvec3(4, 4, 5), {4, 5}),
            1);  // a repeated corner: the first edge that joins
  EXPECT_EQ(edge_of_triangle(glm::uvec3(4, 5, 4), {4, 5}), 0);
}

TEST(FaceAdjacency, EachFaceIsItsNeighboursNeighbourAcrossTheSameEdge) {
  const MeshTopology t = build_topology(make_torus(1.0f, 0.4f, 24, 12));
  const FaceAdjacency a = face_adjacency(t);
  ASSERT_EQ(a.across.size(), 3 * t.face_count());
  for (std::uint32_t f = 0; f < t.face_count(); ++f)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t g = a.across[3 * f + k];
      ASSERT_LT(g, t.face_count());  // a closed manifold torus: every edge has a face across
      const glm::uvec2 edge(t.triangles[f][k], t.triangles[f][(k + 1) % 3]);
      const int back = edge_of_triangle(t.triangles[g], edge);
      ASSERT_LT(back, 3);
      EXPECT_EQ(a.across[3 * g + back], f);
    }
}

}  // namespace
}  // namespace airbrush
