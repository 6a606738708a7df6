#include "airbrush/geometry/polygonize.h"

#include <tbb/parallel_for.h>

#include <array>
#include <cmath>
#include <unordered_map>

#include <glm/geometric.hpp>

namespace airbrush {
namespace {

// The six tetrahedra of the Kuhn split of a cell share its main diagonal, corner 0 to corner 7. Corners are
// numbered by bits: 1 = +x, 2 = +y, 4 = +z. Neighbouring cells split their shared faces the same way.
constexpr std::array<std::array<int, 4>, 6> kTets = {
    {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}}};

}  // namespace

Mesh polygonize(const std::function<float(const glm::vec3&)>& field, const Bounds& box, float cell) {
  const glm::vec3 extent = box.max - box.min;
  const int nx = static_cast<int>(std::ceil(extent.x / cell)) + 1;
  const int ny = static_cast<int>(std::ceil(extent.y / cell)) + 1;
  const int nz = static_cast<int>(std::ceil(extent.z / cell)) + 1;
  auto corner_id = [&](int x, int y, int z) { return (static_cast<std::size_t>(z) * ny + y) * nx + x; };
  auto corner_pos = [&](int x, int y, int z) { return box.min + cell * glm::vec3(x, y, z); };

  std::vector<float> values(static_cast<std::size_t>(nx) * ny * nz);
  tbb::parallel_for(0, nz, [&](int z) {
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        float v = field(corner_pos(x, y, z));
        // Keep the surface off the grid corners, so no triangle collapses to a point.
        if (std::abs(v) < 1e-7f) v = 1e-7f;
        values[corner_id(x, y, z)] = v;
      }
  });

  Mesh mesh;
  std::unordered_map<std::uint64_t, std::uint32_t> edge_vertex;
  auto vertex_at = [&](std::size_t a, std::size_t b, glm::vec3 pa, glm::vec3 pb) -> std::uint32_t {
    if (a > b) {
      std::swap(a, b);
      std::swap(pa, pb);
    }
    const std::uint64_t key = (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint64_t>(b);
    auto [it, inserted] = edge_vertex.try_emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
    if (inserted) {
      const float va = values[a], vb = values[b];
      const float t = va / (va - vb);
      mesh.positions.push_back(pa + t * (pb - pa));
    }
    return it->second;
  };

  for (int z = 0; z + 1 < nz; ++z)
    for (int y = 0; y + 1 < ny; ++y)
      for (int x = 0; x + 1 < nx; ++x) {
        std::size_t ids[8];
        glm::vec3 pos[8];
        bool any_in = false, any_out = false;
        for (int c = 0; c < 8; ++c) {
          const int cx = x + (c & 1), cy = y + ((c >> 1) & 1), cz = z + ((c >> 2) & 1);
          ids[c] = corner_id(cx, cy, cz);
          pos[c] = corner_pos(cx, cy, cz);
          (values[ids[c]] < 0 ? any_in : any_out) = true;
        }
        if (!any_in || !any_out) continue;
        for (const auto& tet : kTets) {
          int in[4], out[4], n_in = 0, n_out = 0;
          for (int k : tet) (values[ids[k]] < 0 ? in[n_in++] : out[n_out++]) = k;
          if (n_in == 0 || n_out == 0) continue;
          glm::vec3 in_c(0.0f), out_c(0.0f);
          for (int i = 0; i < n_in; ++i) in_c += pos[in[i]] / float(n_in);
          for (int i = 0; i < n_out; ++i) out_c += pos[out[i]] / float(n_out);
          const glm::vec3 outward = out_c - in_c;
          auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
            const glm::vec3 n =
                glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
            if (glm::dot(n, outward) < 0) std::swap(b, c);
            mesh.triangles.push_back({a, b, c});
          };
          auto v = [&](int a, int b) { return vertex_at(ids[a], ids[b], pos[a], pos[b]); };
          if (n_in == 1) {
            emit(v(in[0], out[0]), v(in[0], out[1]), v(in[0], out[2]));
          } else if (n_in == 3) {
            emit(v(in[0], out[0]), v(in[1], out[0]), v(in[2], out[0]));
          } else {
            const std::uint32_t q0 = v(in[0], out[0]), q1 = v(in[0], out[1]), q2 = v(in[1], out[1]),
                                q3 = v(in[1], out[0]);
            emit(q0, q1, q2);
            emit(q0, q2, q3);
          }
        }
      }
  return mesh;
}

}  // namespace airbrush
