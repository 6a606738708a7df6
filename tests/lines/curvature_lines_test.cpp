// Suggestive contours and curvature ridges on shapes where they are known.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "airbrush/geometry/procedural.h"
#include "airbrush/lines/curvature_lines.h"

namespace airbrush {
namespace {

// The unit sphere with a Gaussian bump (height 0.5, width 0.25 rad) towards `axis`.
Mesh bumpy_sphere(const glm::vec3& axis) {
  Mesh m = make_sphere(160);
  for (glm::vec3& p : m.positions) {
    const float a = std::acos(std::clamp(glm::dot(glm::normalize(p), axis), -1.0f, 1.0f));
    p *= 1.0f + 0.5f * std::exp(-a * a / (2.0f * 0.25f * 0.25f));
  }
  return m;
}

TEST(SuggestiveContours, NoneOnASphereAndARingAtTheBaseOfABump) {
  const MeshTopology sphere = build_topology(make_sphere(96));
  std::vector<FadedSegment> out;
  for (const View& v : {View::ortho({0, 0, -1}), View::perspective({0.3f, 0.2f, 4.0f})}) {
    extract_suggestive_contours(sphere, estimate_curvature(sphere), v, 0.0f, 1.0f, out);
    EXPECT_TRUE(out.empty()) << out.size();
  }
  // Seen from the side (the bump at 45 degrees to the view), the suggestive contour lies on the bump's
  // concave base, between 0.3 and 0.9 rad from its axis.
  const glm::vec3 axis = glm::normalize(glm::vec3(1, 0, 1));
  const MeshTopology bumpy = build_topology(bumpy_sphere(axis));
  extract_suggestive_contours(bumpy, estimate_curvature(bumpy), View::ortho({0, 0, -1}), 20.0f, 1.5f, out);
  ASSERT_GT(out.size(), 10u);
  for (const FadedSegment& s : out)
    for (const ContourPoint& p : {s.segment.from, s.segment.to}) {
      const float a = std::acos(glm::dot(glm::normalize(contour_position(bumpy, p)), axis));
      EXPECT_GT(a, 0.3f);
      EXPECT_LT(a, 0.9f);
      EXPECT_GE(s.strength_from, 20.0f);
    }
}

// The sign that makes a zero of the radial curvature a suggestive contour, checked without the strength
// formula: across each segment's face, the radial curvature (from the vertices' principal curvatures and
// directions alone, linear over the face) grows along the view direction projected onto the face.
TEST(SuggestiveContours, TheRadialCurvatureGrowsTowardsTheViewerAcrossEverySegment) {
  const MeshTopology t = build_topology(bumpy_sphere(glm::normalize(glm::vec3(1, 0, 1))));
  const MeshCurvature c = estimate_curvature(t);
  const glm::vec3 v(0, 0, 1);  // towards the viewer of View::ortho({0, 0, -1})
  std::vector<FadedSegment> out;
  extract_suggestive_contours(t, c, View::ortho({0, 0, -1}), 5.0f, 1.5f, out);
  ASSERT_GT(out.size(), 10u);
  const auto radial = [&](std::uint32_t i) {
    const glm::vec3 n = t.vertex_normals[i], w = v - glm::dot(n, v) * n;
    const float u1 = glm::dot(w, c.dir1[i]), u2 = glm::dot(w, c.dir2[i]);
    return (c.k1[i] * u1 * u1 + c.k2[i] * u2 * u2) / std::max(u1 * u1 + u2 * u2, 1e-12f);
  };
  std::size_t growing = 0;
  for (const FadedSegment& s : out) {
    const glm::uvec3 tri = t.triangles[s.segment.face];
    const glm::vec3 p0 = t.positions[tri.x], e1 = t.positions[tri.y] - p0, e2 = t.positions[tri.z] - p0;
    const float k0 = radial(tri.x), d1 = radial(tri.y) - k0, d2 = radial(tri.z) - k0;
    // The gradient of the linear function with these differences along e1 and e2, in the face's plane.
    const glm::vec3 n = glm::cross(e1, e2);
    const glm::vec3 gradient = (d1 * glm::cross(e2, n) + d2 * glm::cross(n, e1)) / glm::dot(n, n);
    const glm::vec3 nf = glm::normalize(n), w = v - glm::dot(nf, v) * nf;
    growing += glm::dot(gradient, w) > 0.0f;
  }
  EXPECT_GE(double(growing), 0.9 * double(out.size())) << growing << " of " << out.size();
}

TEST(CurvatureLines, AnEllipsoidsRidgeIsItsSharpestPrincipalSection) {
  // Semi-axes 2, 0.5, 1: the larger curvature peaks across the thin (y) direction, along the ellipse y = 0.
  Mesh m = make_sphere(160);
  for (glm::vec3& p : m.positions) p *= glm::vec3(2.0f, 0.5f, 1.0f);
  const MeshTopology t = build_topology(m);
  const MeshCurvature c = estimate_curvature(t);
  std::vector<FadedSegment> ridges;
  extract_curvature_lines(t, c, View::ortho(glm::normalize(glm::vec3(0.3f, -0.4f, -1.0f))), true, 2.0f, 2.0f,
                          ridges);
  ASSERT_GT(ridges.size(), 100u);
  std::size_t near_plane = 0;
  for (const FadedSegment& s : ridges) near_plane += std::abs(contour_position(t, s.segment.from).y) < 0.05f;
  EXPECT_GE(double(near_plane), 0.95 * double(ridges.size()));
  // Valleys: an ellipsoid is convex, so none.
  std::vector<FadedSegment> valleys;
  extract_curvature_lines(t, c, View::ortho({0, 0, -1}), false, 0.5f, 2.0f, valleys);
  EXPECT_TRUE(valleys.empty());
}

}  // namespace
}  // namespace airbrush
