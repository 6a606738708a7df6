// glTF animations played on the CPU: a skinned strip bending at its middle joint, a morph target weighed in
// over time, and the errors of files without one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "../test_support.h"
#include "airbrush/core/error.h"
#include "airbrush/geometry/load_mesh.h"
#include "airbrush/geometry/mesh_animation.h"
#include "animated_gltf.h"

namespace airbrush {
namespace {

using test::morphing_quad;
using test::skinned_strip;

void expect_near(const glm::vec3& a, const glm::vec3& b, const std::string& what) {
  EXPECT_LT(glm::length(a - b), 1e-4f) << what << ": (" << a.x << ", " << a.y << ", " << a.z << ") against ("
                                       << b.x << ", " << b.y << ", " << b.z << ")";
}

TEST(MeshAnimation, ASkinnedStripBendsAtItsJointByLinearBlendSkinning) {
  const auto path = skinned_strip(test::output_dir("mesh_animation_skin"));
  const MeshAnimation a = MeshAnimation::load(path.string());
  EXPECT_EQ(a.name(), "bend");
  EXPECT_NEAR(a.duration_seconds(), 1.0, 1e-6);
  EXPECT_EQ(a.frame_count(24), 25);
  const Mesh rest = load_mesh(path.string());
  const Mesh start = a.pose(0.0);
  ASSERT_EQ(start.positions.size(), rest.positions.size());
  EXPECT_EQ(start.triangles, rest.triangles) << "one topology, frame after frame";
  for (std::size_t v = 0; v < rest.positions.size(); ++v)
    expect_near(start.positions[v], rest.positions[v], "t 0, vertex " + std::to_string(v));
  // At 1 s the elbow has turned 90 degrees about z: the top row about (0, 1), the middle half way.
  const Mesh bent = a.pose(1.0);
  for (std::size_t v = 0; v < rest.positions.size(); ++v) {
    const glm::vec3 p = rest.positions[v];
    glm::vec3 expected = p;
    if (p.y == 2.0f) expected = {-1.0f, 1.0f + p.x, 0.0f};
    if (p.y == 1.0f) expected = {0.5f * p.x, 1.0f + 0.5f * p.x, 0.0f};
    expect_near(bent.positions[v], expected, "t 1, vertex " + std::to_string(v));
  }
  // Half way, 45 degrees (the rotation slerped); past the end, the end.
  const Mesh half = a.pose(0.5);
  for (std::size_t v = 0; v < rest.positions.size(); ++v)
    if (rest.positions[v].y == 2.0f) {
      const float x = rest.positions[v].x, c = std::sqrt(0.5f);
      expect_near(half.positions[v], {x * c - c, 1.0f + x * c + c, 0.0f}, "t 0.5");
    }
  for (std::size_t v = 0; v < rest.positions.size(); ++v)
    expect_near(a.pose(7.0).positions[v], bent.positions[v], "clamped to the end");
}

TEST(MeshAnimation, AMorphTargetIsWeighedInOverTime) {
  const auto path = morphing_quad(test::output_dir("mesh_animation_morph"));
  const MeshAnimation a = MeshAnimation::load(path.string());
  EXPECT_NEAR(a.duration_seconds(), 2.0, 1e-6);
  for (const double t : {0.0, 0.5, 2.0}) {
    const Mesh m = a.pose(t);
    for (const glm::vec3& p : m.positions) EXPECT_NEAR(p.z, t / 2.0, 1e-5) << "t " << t;
  }
}

TEST(MeshAnimation, AFileWithoutOneIsAnErrorNamingIt) {
  const auto dir = test::output_dir("mesh_animation_none");
  std::ofstream(dir / "still.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  for (const auto& [file, says] : {std::pair{dir / "still.obj", "glTF or GLB files only"}}) {
    try {
      MeshAnimation::load(file.string());
      ADD_FAILURE() << file;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  }
  // A glTF with no animation.
  const auto strip = skinned_strip(dir);
  nlohmann::json j = nlohmann::json::parse(std::ifstream(strip));
  j.erase("animations");
  std::ofstream(dir / "static.gltf") << j.dump();
  try {
    MeshAnimation::load((dir / "static.gltf").string());
    ADD_FAILURE() << "no animation";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("holds no animation"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace airbrush
