// Curvature estimation against analytic shapes.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "airbrush/geometry/curvature.h"
#include "airbrush/geometry/procedural.h"

namespace airbrush {
namespace {

TEST(Curvature, ASphereCurvesByOneOverItsRadiusEverywhereAndEvenly) {
  Mesh m = make_sphere(96);
  for (glm::vec3& p : m.positions) p *= 2.0f;
  const MeshTopology t = build_topology(m);
  const MeshCurvature c = estimate_curvature(t);
  ASSERT_EQ(c.vertex_count(), t.vertex_count());
  double worst = 0.0, worst_d = 0.0, mean_d = 0.0;
  for (std::size_t i = 0; i < c.vertex_count(); ++i) {
    worst = std::max({worst, std::abs(c.k1[i] - 0.5), std::abs(c.k2[i] - 0.5)});
    worst_d = std::max(worst_d, double(glm::length(c.dcurv[i])));
    mean_d += glm::length(c.dcurv[i]) / double(c.vertex_count());
    EXPECT_NEAR(glm::dot(c.dir1[i], t.vertex_normals[i]), 0.0f, 1e-4f);
    EXPECT_NEAR(glm::dot(c.dir1[i], c.dir2[i]), 0.0f, 1e-4f);
  }
  EXPECT_LT(worst, 0.5 * 0.02) << "k deviates from 1/r by up to " << worst;
  // A sphere's curvature does not change: its derivative is noise, small against 1 / r^2 = 0.25 (worst at
  // the poles of the latitude-longitude mesh).
  EXPECT_LT(mean_d, 0.005);
  EXPECT_LT(worst_d, 0.05);
}

TEST(Curvature, ATorusHasItsAnalyticCurvaturesAndDerivative) {
  const float R = 1.0f, r = 0.35f;
  const MeshTopology t = build_topology(make_torus(R, r, 256, 128));
  const MeshCurvature c = estimate_curvature(t);
  int outer = 0, inner = 0, top = 0;
  for (std::size_t i = 0; i < t.vertex_count(); ++i) {
    const glm::vec3 p = t.positions[i];
    const float rho = std::hypot(p.x, p.z);
    if (std::abs(p.y) < 1e-4f && rho > R) {  // outer equator: 1/r round the tube, 1/(R + r) round the ring
      ++outer;
      EXPECT_NEAR(c.k1[i], 1.0f / r, 0.03f / r);
      EXPECT_NEAR(c.k2[i], 1.0f / (R + r), 0.03f);
    } else if (std::abs(p.y) < 1e-4f && rho < R) {  // inner equator: a saddle
      ++inner;
      EXPECT_NEAR(c.k1[i], 1.0f / r, 0.03f / r);
      EXPECT_NEAR(c.k2[i], -1.0f / (R - r), 0.05f);
    } else if (std::abs(p.y - r) <
               1e-4f) {  // the top: the ring's curvature changes at -1/(r R) along the tube
      ++top;
      EXPECT_NEAR(c.k2[i], 0.0f, 0.03f);
      EXPECT_NEAR(std::abs(c.dcurv[i].z), 1.0f / (r * R), 0.1f / (r * R));
    }
  }
  EXPECT_GT(outer, 100);
  EXPECT_GT(inner, 100);
  EXPECT_GT(top, 100);
  EXPECT_GT(c.memory_bytes(), 40u * t.vertex_count());
}

}  // namespace
}  // namespace airbrush
