// TriangleBvh: its searches find exactly the pairs of triangles whose boxes overlap, as checking every pair
// does, whatever the subtrees the work is split into.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "airbrush/geometry/topology.h"
#include "airbrush/geometry/triangle_bvh.h"

namespace airbrush {
namespace {

// `count` small triangles scattered in a box, some of them clustered, as two parts.
MeshTopology scattered_triangles(int count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> at(-1.0f, 1.0f), size(0.01f, 0.2f);
  Mesh mesh;
  for (int i = 0; i < count; ++i) {
    const glm::vec3 c = i % 3 == 0 ? glm::vec3(0.1f * at(rng), 0.1f * at(rng), 0.1f * at(rng))
                                   : glm::vec3(at(rng), at(rng), at(rng));
    const float s = size(rng);
    const auto v = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.push_back(c + s * glm::vec3(at(rng), at(rng), at(rng)));
    mesh.positions.push_back(c + s * glm::vec3(at(rng), at(rng), at(rng)));
    mesh.positions.push_back(c + s * glm::vec3(at(rng), at(rng), at(rng)));
    mesh.triangles.push_back({v, v + 1, v + 2});
  }
  const auto half = static_cast<std::uint32_t>(count / 2);
  mesh.parts = {{"a", "", 0, half}, {"b", "", half, static_cast<std::uint32_t>(count) - half}};
  return build_topology(mesh);
}

std::vector<std::uint32_t> faces_of(const MeshPart& p) {
  std::vector<std::uint32_t> faces(p.face_count);
  for (std::uint32_t i = 0; i < p.face_count; ++i) faces[i] = p.first_face + i;
  return faces;
}

TEST(TriangleBvh, FindsExactlyThePairsWhoseBoxesOverlap) {
  for (const std::uint32_t seed : {1u, 2u, 3u}) {
    const MeshTopology t = scattered_triangles(900, seed);
    ASSERT_EQ(t.parts.size(), 2u);
    const MeshPart &a = t.parts[0], &b = t.parts[1];
    const TriangleBvh ta(t, faces_of(a)), tb(t, faces_of(b));
    std::set<std::pair<std::uint32_t, std::uint32_t>> across, within, expect_across, expect_within;
    for (std::uint32_t f = a.first_face; f < a.end_face(); ++f) {
      for (std::uint32_t g = b.first_face; g < b.end_face(); ++g)
        if (TriangleBvh::box_of(t, f).overlaps(TriangleBvh::box_of(t, g))) expect_across.insert({f, g});
      for (std::uint32_t g = f + 1; g < a.end_face(); ++g)
        if (TriangleBvh::box_of(t, f).overlaps(TriangleBvh::box_of(t, g))) expect_within.insert({f, g});
    }
    ASSERT_GT(expect_across.size(), 100u) << "the case tests something";
    // Split a few levels down, as the intersection search splits its work: the same pairs, each once.
    std::size_t visits = 0;
    for (const std::uint32_t node : ta.nodes_at_depth(3))
      ta.overlapping_pairs(node, tb, [&](std::uint32_t f, std::uint32_t g) {
        across.insert({f, g}), ++visits;
      });
    EXPECT_EQ(across, expect_across) << seed;
    EXPECT_EQ(visits, expect_across.size()) << "no pair twice";
    visits = 0;
    ta.overlapping_pairs_within([&](std::uint32_t f, std::uint32_t g) {
      within.insert({std::min(f, g), std::max(f, g)}), ++visits;
    });
    EXPECT_EQ(within, expect_within) << seed;
    EXPECT_EQ(visits, expect_within.size()) << "no pair twice, no triangle with itself";
    // One box against the tree.
    const Box probe{glm::vec3(-0.2f), glm::vec3(0.3f)};
    std::set<std::uint32_t> hit, expect_hit;
    ta.overlapping(probe, [&](std::uint32_t f) { hit.insert(f); });
    for (std::uint32_t f = a.first_face; f < a.end_face(); ++f)
      if (TriangleBvh::box_of(t, f).overlaps(probe)) expect_hit.insert(f);
    EXPECT_EQ(hit, expect_hit);
  }
}

TEST(TriangleBvh, AnEmptyTreeAndTrianglesAllAtOnePointFindWhatTheyShould) {
  const MeshTopology t = scattered_triangles(40, 7);
  const TriangleBvh empty(t, {}), some(t, faces_of(t.parts[0]));
  int visits = 0;
  empty.overlapping_pairs(0, some, [&](std::uint32_t, std::uint32_t) { ++visits; });
  some.overlapping_pairs(0, empty, [&](std::uint32_t, std::uint32_t) { ++visits; });
  empty.overlapping_pairs_within([&](std::uint32_t, std::uint32_t) { ++visits; });
  EXPECT_EQ(visits, 0);
  EXPECT_TRUE(empty.nodes_at_depth(4).empty());
  // Many copies of one face: every code alike, so every split is at the middle and the depth stays low.
  const TriangleBvh same(t, std::vector<std::uint32_t>(5000, 3));
  std::size_t pairs = 0;
  same.overlapping_pairs_within([&](std::uint32_t, std::uint32_t) { ++pairs; });
  EXPECT_EQ(pairs, 5000u * 4999u / 2);
}

}  // namespace
}  // namespace airbrush
