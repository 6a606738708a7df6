// Shared by the renderer's tests: one headless context for the test binary, and rendering helpers.
#pragma once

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

}  // namespace airbrush::test
