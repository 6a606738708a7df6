// The colors and texture coordinates mesh files bring: PLY and OBJ vertex colors (sRGB), glTF's COLOR_0
// (linear) and TEXCOORD_0, kept per face corner through welding, reordering and re-orienting.
#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.h"
#include "airbrush/geometry/load_mesh.h"
#include "airbrush/geometry/topology.h"

namespace airbrush {
namespace {

float srgb(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

TEST(MeshColors, ObjVertexColorsAreReadAsSrgb) {
  const auto dir = test::output_dir("mesh_colors");
  test::write_file(dir / "tri.obj", "v 0 0 0 1 0 0\nv 1 0 0 0 0.5 0\nv 0 1 0\nf 1 2 3\n");
  const Mesh mesh = load_mesh((dir / "tri.obj").string());
  ASSERT_EQ(mesh.colors.size(), 3u);
  EXPECT_FLOAT_EQ(mesh.colors[0].r, 1.0f);
  EXPECT_NEAR(mesh.colors[1].g, srgb(0.5f), 1e-6f);
  EXPECT_EQ(mesh.colors[2], glm::vec4(1.0f)) << "a vertex without a color is white";
  test::write_file(dir / "plain.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_TRUE(load_mesh((dir / "plain.obj").string()).colors.empty());
}

TEST(MeshColors, CornersKeepTheirColorsThroughWeldingAndReorientation) {
  // Two triangles sharing an edge, the second wound the wrong way (build_topology flips it), its vertices
  // duplicated at the shared positions with colors of their own: a seam.
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  mesh.triangles = {{0, 1, 2}, {3, 4, 5}};
  mesh.colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 0, 1}, {0, 1, 1, 1}, {1, 0, 1, 1}};
  mesh.uvs = {{0, 0}, {1, 0}, {0, 1}, {0.5f, 0}, {0, 0.5f}, {1, 1}};
  const MeshTopology t = build_topology(mesh);
  ASSERT_EQ(t.vertex_count(), 4u) << "welded";
  ASSERT_EQ(t.corner_colors.size(), 6u);
  for (std::size_t f = 0; f < t.face_count(); ++f)
    for (int k = 0; k < 3; ++k) {
      // The corner's own source vertex: the one of its source face at its position.
      const glm::uvec3 src = mesh.triangles[t.source_face[f]];
      int j = 0;
      while (mesh.positions[src[j]] != t.positions[t.triangles[f][k]]) ++j;
      EXPECT_EQ(t.corner_colors[3 * f + k], mesh.colors[src[j]]) << "face " << f << " corner " << k;
      EXPECT_EQ(t.corner_uvs[3 * f + k], mesh.uvs[src[j]]);
    }
}

}  // namespace
}  // namespace airbrush
