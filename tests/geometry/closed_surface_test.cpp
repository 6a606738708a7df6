// Which surfaces may have their back faces culled: closed, consistently wound, turned outwards.
#include <gtest/gtest.h>

#include <utility>

#include "airbrush/geometry/closed_surface.h"
#include "airbrush/geometry/procedural.h"

namespace airbrush {
namespace {

Mesh flipped(Mesh m) {
  for (glm::uvec3& t : m.triangles) std::swap(t.y, t.z);
  return m;
}

// Two meshes side by side as one.
Mesh both(const Mesh& a, Mesh b, float offset) {
  Mesh m = a;
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  for (glm::vec3 p : b.positions) m.positions.push_back(p + glm::vec3(offset, 0.0f, 0.0f));
  for (glm::uvec3 t : b.triangles) m.triangles.push_back(t + base);
  return m;
}

TEST(ClosedSurface, ClosedOutwardShapesAreAndOthersAreNot) {
  EXPECT_TRUE(is_closed_and_outward(build_topology(make_sphere(24))));
  EXPECT_TRUE(is_closed_and_outward(build_topology(make_cube())));
  EXPECT_TRUE(is_closed_and_outward(build_topology(make_torus())));
  EXPECT_TRUE(is_closed_and_outward(build_topology(both(make_sphere(16), make_cube(), 3.0f))));
  // Open: a face gone.
  Mesh open = make_sphere(24);
  open.triangles.pop_back();
  EXPECT_FALSE(is_closed_and_outward(build_topology(open)));
  // Turned inwards, kept so: the inside faces the viewer.
  TopologyOptions keep;
  keep.keep_orientation = true;
  EXPECT_FALSE(is_closed_and_outward(build_topology(flipped(make_sphere(24)), keep)));
  EXPECT_FALSE(
      is_closed_and_outward(build_topology(both(make_sphere(16), flipped(make_cube()), 3.0f), keep)));
  // The topology turns a closed component outwards when it may.
  EXPECT_TRUE(is_closed_and_outward(build_topology(flipped(make_sphere(24)))));
  // Inconsistent winding kept as loaded.
  Mesh mixed = make_sphere(24);
  std::swap(mixed.triangles[3].y, mixed.triangles[3].z);
  EXPECT_FALSE(is_closed_and_outward(build_topology(mixed, keep)));
  EXPECT_FALSE(is_closed_and_outward(MeshTopology{}));
}

}  // namespace
}  // namespace airbrush
