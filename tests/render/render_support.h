// Shared by the renderer's tests: one headless context for the test binary, and rendering helpers.
#pragma once

#include <cmath>
#include <memory>

#include "airbrush/geometry/load_mesh.h"
#include "airbrush/render/gl_context.h"
#include "airbrush/render/renderer.h"

namespace airbrush::test {

/// The test binary's context, created on first use and current on the calling thread.
inline HeadlessGl& gl() {
  static std::unique_ptr<HeadlessGl> context = HeadlessGl::create();
  context->make_current();
  return *context;
}

inline std::shared_ptr<const MeshData> mesh_of(const std::string& mesh) {
  return make_mesh_data(build_topology(load_mesh(mesh)), mesh);
}

/// A sheet from x -2 to 2 and y -1 to 1 (nx by 9 vertices) folded along x into a ridge, each side sloping
/// down by `fold` radians (0: flat), seen from above (+z); one topology whatever the fold.
inline std::shared_ptr<const MeshData> folded_sheet(float fold, int nx = 81) {
  Mesh m;
  const int nu = 9;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nu; ++j) {
      const float u = -1.0f + 2.0f * float(j) / float(nu - 1);
      m.positions.push_back({-2.0f + 4.0f * float(i) / float(nx - 1), u, -std::tan(fold) * std::abs(u)});
    }
  for (int i = 0; i + 1 < nx; ++i)
    for (int j = 0; j + 1 < nu; ++j) {
      const auto a = std::uint32_t(i * nu + j), b = a + nu;
      m.triangles.push_back({a, b, b + 1});
      m.triangles.push_back({a, b + 1, a + 1});
    }
  return make_mesh_data(build_topology(m));
}

inline BoundingSphere bounding_sphere(const MeshTopology& t) {
  return airbrush::bounding_sphere(t.positions);
}
inline BoundingSphere bounding_sphere(const MeshData& m) {
  return m.bounds();
}

/// Pixels where two renders differ by more than `threshold` in any channel: the lines, when `b` is `a`
/// rendered without them.
inline std::vector<std::uint8_t> difference_mask(const Image& a, const Image& b, float threshold = 0.02f) {
  std::vector<std::uint8_t> mask(a.pixels.size());
  for (std::size_t i = 0; i < mask.size(); ++i) {
    const glm::vec4 d = glm::abs(a.pixels[i] - b.pixels[i]);
    mask[i] = std::max({d.x, d.y, d.z, d.w}) > threshold;
  }
  return mask;
}

/// Intersection over union of two masks of one size; 0 when both are empty, so that two methods that draw
/// nothing never pass as agreeing.
inline double iou(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  if (a.size() != b.size()) return 0.0;
  std::size_t inter = 0, uni = 0;
  for (std::size_t i = 0; i < a.size(); ++i) inter += a[i] && b[i], uni += a[i] || b[i];
  return uni ? static_cast<double>(inter) / static_cast<double>(uni) : 0.0;
}

/// Rec. 709 luminance of a linear color.
inline float luminance(const glm::vec4& c) {
  return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z;
}

}  // namespace airbrush::test
