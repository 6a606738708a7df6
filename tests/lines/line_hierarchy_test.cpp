// The hierarchy against brute force, edge for edge and segment for segment, on built-in and shared meshes
// from many views, after a refit of a deformed mesh, and on every thread count.
#include <gtest/gtest.h>

#include <random>

#include <glm/geometric.hpp>

#include "../test_support.h"
#include "airbrush/core/error.h"
#include "airbrush/geometry/load_mesh.h"
#include "airbrush/geometry/procedural.h"
#include "airbrush/lines/line_hierarchy.h"

namespace airbrush {
namespace {

/// Views of every kind around a mesh: random eyes on and inside its bounding sphere, far and near,
/// axis-aligned and random orthographic views, and grazing eyes that lie on face planes.
std::vector<View> views_of(const MeshTopology& t, int random_count, std::uint32_t seed) {
  const Bounds b = compute_bounds(t.positions);
  const glm::vec3 c = b.center();
  const float r = std::max(0.5f * glm::length(b.max - b.min), 1e-6f);
  std::mt19937 rng(seed);
  std::normal_distribution<float> gauss;
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  auto direction = [&] {
    glm::vec3 d(gauss(rng), gauss(rng), gauss(rng));
    return glm::length(d) > 1e-6f ? glm::normalize(d) : glm::vec3(0, 0, 1);
  };
  std::vector<View> views;
  for (const glm::vec3 axis : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)})
    for (const float s : {1.0f, -1.0f}) {
      views.push_back(View::ortho(s * axis));
      views.push_back(View::perspective(c + 3.0f * r * s * axis));
    }
  for (int i = 0; i < random_count; ++i) {
    views.push_back(View::perspective(c + r * direction()));                         // on the bounding sphere
    views.push_back(View::perspective(c + r * std::cbrt(unit(rng)) * direction()));  // inside it
    views.push_back(View::perspective(c + r * (1.5f + 20.0f * unit(rng)) * direction()));
    views.push_back(View::ortho(direction()));
  }
  views.push_back(View::perspective(c + 1e6f * r * direction()));  // very far
  // Grazing: the eye on the plane of a face, a little way along the face.
  for (int i = 0; i < 4 && t.face_count() > 0; ++i) {
    const std::size_t f = rng() % t.face_count();
    const glm::uvec3 tri = t.triangles[f];
    const glm::vec3 p = (t.positions[tri.x] + t.positions[tri.y] + t.positions[tri.z]) / 3.0f;
    const glm::vec3 along = t.positions[tri.y] - t.positions[tri.x];
    views.push_back(View::perspective(p + along * (1.0f + 5.0f * unit(rng))));
    views.push_back(View::ortho(glm::cross(t.face_normals[f], glm::vec3(0.3f, 0.8f, 0.5f))));
  }
  return views;
}

/// Expects the hierarchy's lines and contours to equal brute force's for every view; returns the largest
/// fraction of faces visited.
double expect_same_as_brute_force(const MeshTopology& t, const LineHierarchy& h,
                                  const std::vector<View>& views, float crease_degrees = 40.0f) {
  LineParams params;
  params.crease_degrees = crease_degrees;
  FeatureLines brute, fast;
  LineScratch brute_scratch;
  HierarchyScratch scratch;
  std::vector<ContourSegment> brute_contour, fast_contour;
  ContourScratch contour_scratch;
  double most = 0.0;
  for (std::size_t i = 0; i < views.size(); ++i) {
    const View& v = views[i];
    SCOPED_TRACE("view " + std::to_string(i) + (v.orthographic ? " ortho" : " perspective"));
    params.light = glm::normalize(glm::vec3(std::sin(i * 1.7f), 0.6f, std::cos(i * 0.9f)));
    extract_lines(t, v, params, brute, brute_scratch);
    SearchStats stats;
    h.extract(t, v, params, fast, scratch, &stats);
    for (std::size_t k = 0; k < kLineKindCount; ++k)
      EXPECT_EQ(fast.edges[k], brute.edges[k]) << line_kind_name(static_cast<LineKind>(k));
    extract_contours(t, v, brute_contour, contour_scratch);
    h.extract_contours(t, v, fast_contour, scratch, false, &stats);
    EXPECT_EQ(fast_contour.size(), brute_contour.size());
    EXPECT_TRUE(fast_contour == brute_contour);
    EXPECT_GE(stats.faces_visited, 0.0);
    EXPECT_LE(stats.faces_visited, 1.0);
    most = std::max({most, stats.faces_visited, stats.contour_faces_visited});
  }
  return most;
}

TEST(LineHierarchy, EqualsBruteForceOnBuiltinShapes) {
  for (const char* spec : {"builtin:cube", "builtin:sphere:48", "builtin:torus:40", "builtin:head:48"}) {
    SCOPED_TRACE(spec);
    const MeshTopology t = build_topology(make_builtin(spec));
    const LineHierarchy h(t, true);
    expect_same_as_brute_force(t, h, views_of(t, 8, 7));
  }
}

TEST(LineHierarchy, SkipsMostOfASmoothMesh) {
  const MeshTopology t = build_topology(make_builtin("builtin:sphere:200"));
  LineHierarchy built(t, true), refitted(t, true);
  refitted.refit(t);  // merged bounds: a little looser, still tight on a smooth mesh
  for (const LineHierarchy* hp : {&built, &refitted}) {
    const LineHierarchy& h = *hp;
    LineParams params;
    HierarchyScratch scratch;
    FeatureLines lines;
    std::vector<ContourSegment> contour;
    SearchStats stats;
    for (const View& v : {View::perspective({0.3f, 0.5f, 4.0f}), View::ortho({1, -1, -1})}) {
      h.extract(t, v, params, lines, scratch, &stats);
      h.extract_contours(t, v, contour, scratch, false, &stats);
      EXPECT_LT(stats.faces_visited, 0.1) << "the silhouette ring is a small part of the sphere";
      EXPECT_LT(stats.contour_faces_visited, 0.1);
      EXPECT_GT(stats.faces_visited, 0.0);
      EXPECT_GT(lines.count(LineKind::contour_warm) + lines.count(LineKind::contour_cool), 0u);
      EXPECT_GT(contour.size(), 0u);
    }
    // The trees at most 16 bytes a face; the faces' adjacency, for chaining the contour, 12 more.
    EXPECT_LE(h.memory_bytes() - h.face_adjacency().memory_bytes(), 16 * t.face_count());
    EXPECT_EQ(h.face_adjacency().memory_bytes(), 12 * t.face_count());
  }
}

TEST(LineHierarchy, UsesBruteForceWhereItWouldSkipLittle) {
  // A sphere whose vertices are jittered: its normals vary too much within any small patch to skip much.
  Mesh noisy = make_builtin("builtin:sphere:120");
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> jitter(-1.0f, 1.0f);
  for (glm::vec3& p : noisy.positions) p *= 1.0f + 0.02f * jitter(rng);
  const MeshTopology rough = build_topology(noisy);
  const LineHierarchy auto_rough(rough);
  EXPECT_GT(auto_rough.probe_faces_visited(), LineHierarchy::kWorthwhile);
  const MeshTopology smooth = build_topology(make_builtin("builtin:sphere:120"));
  const LineHierarchy auto_smooth(smooth);
  EXPECT_LT(auto_smooth.probe_faces_visited(), LineHierarchy::kWorthwhile);
  EXPECT_LT(auto_smooth.probe_contour_faces_visited(), LineHierarchy::kWorthwhile);

  HierarchyScratch scratch;
  FeatureLines lines;
  std::vector<ContourSegment> contour;
  SearchStats stats;
  const View view = View::perspective({0.2f, 0.4f, 3.0f});
  auto_rough.extract(rough, view, {}, lines, scratch, &stats);
  auto_rough.extract_contours(rough, view, contour, scratch, false, &stats);
  EXPECT_TRUE(stats.brute_force && stats.contour_brute_force);
  EXPECT_EQ(stats.faces_visited, 1.0);
  EXPECT_EQ(lines, extract_lines(rough, view, {}));
  auto_smooth.extract(smooth, view, {}, lines, scratch, &stats);
  auto_smooth.extract_contours(smooth, view, contour, scratch, false, &stats);
  EXPECT_FALSE(stats.brute_force || stats.contour_brute_force);
  EXPECT_LT(stats.faces_visited, 0.2);
  // Forced, the hierarchy still gives brute force's lines on the rough sphere; and so does it unforced, where
  // the contour's g is found at every vertex first and the tree spares only the face pass.
  expect_same_as_brute_force(rough, LineHierarchy(rough, true), views_of(rough, 4, 2));
  expect_same_as_brute_force(rough, auto_rough, views_of(rough, 4, 2));
}

TEST(LineHierarchy, SameOnEveryThreadCount) {
  const MeshTopology t = build_topology(make_builtin("builtin:torus:64"));
  const LineHierarchy h(t, true);
  LineParams params;
  params.crease_degrees = 10.0f;
  HierarchyScratch scratch;
  FeatureLines parallel, serial;
  std::vector<ContourSegment> cp, cs;
  for (const View& v : views_of(t, 3, 11)) {
    params.serial = false;
    h.extract(t, v, params, parallel, scratch);
    h.extract_contours(t, v, cp, scratch, false);
    params.serial = true;
    h.extract(t, v, params, serial, scratch);
    h.extract_contours(t, v, cs, scratch, true);
    EXPECT_EQ(parallel, serial);
    EXPECT_TRUE(cp == cs);
  }
}

TEST(LineHierarchy, RefitFollowsADeformedMesh) {
  MeshTopology t = build_topology(make_builtin("builtin:head:40"));
  LineHierarchy h(t, true);
  const std::vector<View> views = views_of(t, 6, 3);
  // Bend and bulge the head: positions move, so normals, offsets, creases and contours all change.
  for (glm::vec3& p : t.positions) {
    const float a = 0.6f * p.y;
    p = glm::vec3(p.x * std::cos(a) - p.z * std::sin(a), p.y * 1.2f, p.x * std::sin(a) + p.z * std::cos(a)) +
        0.05f * glm::vec3(std::sin(9.0f * p.y), std::cos(7.0f * p.x), std::sin(5.0f * p.z));
  }
  update_geometry(t);
  // Without a refit the old bounds skip clusters that now hold lines: the check below can fail.
  LineParams params;
  params.crease_degrees = 40.0f;
  HierarchyScratch scratch;
  FeatureLines stale, brute;
  int differing = 0;
  for (const View& v : views) {
    h.extract(t, v, params, stale, scratch);
    differing += stale != extract_lines(t, v, params);
  }
  EXPECT_GT(differing, 0) << "the deformation is large enough to matter";
  h.refit(t);
  expect_same_as_brute_force(t, h, views);
}

TEST(LineHierarchy, CreaseCandidatesFollowTheThreshold) {
  const MeshTopology t = build_topology(make_builtin("builtin:torus:24"));
  const LineHierarchy h(t, true);
  HierarchyScratch scratch;  // one scratch across thresholds: its candidates must be refreshed
  for (const float degrees : {0.0f, 5.0f, 15.0f, 60.0f, 180.0f, 15.0f}) {
    SCOPED_TRACE(degrees);
    LineParams params;
    params.crease_degrees = degrees;
    FeatureLines fast;
    h.extract(t, View::perspective({0.5f, 2.0f, 3.0f}), params, fast, scratch);
    EXPECT_EQ(fast, extract_lines(t, View::perspective({0.5f, 2.0f, 3.0f}), params));
  }
}

TEST(LineHierarchy, EqualsBruteForceOnEverySharedMesh) {
  AIRBRUSH_REQUIRE_SHARED_DATA();
  for (const auto& path : test::shared_meshes()) {
    SCOPED_TRACE(path.string());
    Mesh mesh;
    try {
      mesh = load_mesh(path.string());
    } catch (const Error&) {
      continue;  // an awkward mesh that is refused (tested elsewhere)
    }
    const MeshTopology t = build_topology(mesh);
    if (t.face_count() == 0) continue;
    const LineHierarchy h(t, true);
    EXPECT_LE(h.memory_bytes() - h.face_adjacency().memory_bytes(), 16 * t.face_count() + 4096);
    const bool large = t.face_count() > 200000;
    expect_same_as_brute_force(t, h, views_of(t, large ? 3 : 6, 5), 30.0f);
  }
}

}  // namespace
}  // namespace airbrush
