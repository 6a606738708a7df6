#include "airbrush/geometry/simplify.h"

#include <meshoptimizer.h>

#include <vector>

namespace airbrush {

Mesh simplified_mesh(const MeshTopology& t, std::size_t target_faces) {
  Mesh out;
  out.source = "simplified";
  auto unchanged = [&] {
    out.positions = t.positions;
    out.triangles = t.triangles;
    return out;
  };
  const std::size_t faces = t.face_count();
  if (faces <= target_faces || faces == 0) return unchanged();
  const unsigned* indices = &t.triangles[0].x;
  const float* xyz = &t.positions[0].x;
  const std::size_t target_indices = 3 * std::max<std::size_t>(target_faces, 1);
  std::vector<unsigned> kept(3 * faces);
  // An error of 1% of the mesh's extent keeps the silhouette; a noisy scan may stop well above the target.
  std::size_t count = meshopt_simplify(kept.data(), indices, 3 * faces, xyz, t.vertex_count(),
                                       sizeof(glm::vec3), target_indices, 0.01f, 0, nullptr);
  if (count > target_indices + target_indices / 2)
    count = meshopt_simplifySloppy(kept.data(), indices, 3 * faces, xyz, t.vertex_count(), sizeof(glm::vec3),
                                   target_indices, 0.05f, nullptr);
  if (count == 0) return unchanged();  // nothing left at that size: keep the mesh rather than draw nothing
  kept.resize(count);
  // Only the vertices the kept triangles use, in order of first use.
  std::vector<unsigned> remap(t.vertex_count(), ~0u);
  out.triangles.reserve(count / 3);
  for (std::size_t i = 0; i < count; i += 3) {
    glm::uvec3 tri;
    for (int k = 0; k < 3; ++k) {
      unsigned& r = remap[kept[i + k]];
      if (r == ~0u) {
        r = static_cast<unsigned>(out.positions.size());
        out.positions.push_back(t.positions[kept[i + k]]);
      }
      tri[k] = r;
    }
    out.triangles.push_back(tri);
  }
  return out;
}

}  // namespace airbrush
