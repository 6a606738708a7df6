#include "airbrush/geometry/polygonize.h"
#include "airbrush/core/parallel.h"

#include <array>
#include <cmath>

#include <glm/geometric.hpp>

namespace airbrush {
namespace {

// The six tetrahedra of the Kuhn split of a cell share its main diagonal, corner 0 to corner 7. Corners are
// numbered by bits: 1 = +x, 2 = +y, 4 = +z. Neighbouring cells split their shared faces the same way.
constexpr std::array<std::array<int, 4>, 6> kTets = {
    {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}}};

// Marching tetrahedra over a grid of sampled field values: each cell's six tetrahedra in turn, each vertex
// made once on the tetrahedron edge it lies on.
class TetrahedraGrid {
 public:
  TetrahedraGrid(const std::function<float(const glm::vec3&)>& field, const Bounds& box, float cell)
      : box_(box), cell_(cell) {
    const glm::vec3 extent = box.max - box.min;
    nx_ = static_cast<int>(std::ceil(extent.x / cell)) + 1;
    ny_ = static_cast<int>(std::ceil(extent.y / cell)) + 1;
    nz_ = static_cast<int>(std::ceil(extent.z / cell)) + 1;
    values_.resize(static_cast<std::size_t>(nx_) * ny_ * nz_);
    parallel_for(0, nz_, [&](int z) {
      for (int y = 0; y < ny_; ++y)
        for (int x = 0; x < nx_; ++x) {
          float v = field(corner_pos(x, y, z));
          // Keep the surface off the grid corners, so no triangle collapses to a point.
          if (std::abs(v) < 1e-7f) v = 1e-7f;
          values_[corner_id(x, y, z)] = v;
        }
    });
    // Every tetrahedron edge joins a corner to one of its 7 neighbours towards +x, +y, +z, so a vertex on
    // an edge is found at (lower corner, direction) in a flat table: no hashing.
    const std::size_t sx = 1, sy = std::size_t(nx_), sz = std::size_t(nx_) * ny_;
    step_ = {0, sx, sy, sy + sx, sz, sz + sx, sz + sy, sz + sy + sx};
    edge_vertex_.assign(values_.size() * 7, kNoVertex);
  }

  Mesh polygonize() {
    for (int z = 0; z + 1 < nz_; ++z)
      for (int y = 0; y + 1 < ny_; ++y)
        for (int x = 0; x + 1 < nx_; ++x) polygonize_cell(x, y, z);
    return std::move(mesh_);
  }

 private:
  static constexpr std::uint32_t kNoVertex = 0xFFFFFFFFu;

  std::size_t corner_id(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * ny_ + y) * nx_ + x;
  }
  glm::vec3 corner_pos(int x, int y, int z) const { return box_.min + cell_ * glm::vec3(x, y, z); }

  // The vertex where the surface crosses the edge between corners a and b (made on first use).
  std::uint32_t vertex_at(std::size_t a, std::size_t b, glm::vec3 pa, glm::vec3 pb) {
    if (a > b) {
      std::swap(a, b);
      std::swap(pa, pb);
    }
    int dir = 1;
    while (step_[dir] != b - a) ++dir;
    std::uint32_t& slot = edge_vertex_[a * 7 + (dir - 1)];
    if (slot == kNoVertex) {
      slot = static_cast<std::uint32_t>(mesh_.positions.size());
      const float va = values_[a], vb = values_[b];
      const float t = va / (va - vb);
      mesh_.positions.push_back(pa + t * (pb - pa));
    }
    return slot;
  }

  void polygonize_cell(int x, int y, int z) {
    std::size_t ids[8];
    glm::vec3 pos[8];
    bool any_in = false, any_out = false;
    for (int c = 0; c < 8; ++c) {
      const int cx = x + (c & 1), cy = y + ((c >> 1) & 1), cz = z + ((c >> 2) & 1);
      ids[c] = corner_id(cx, cy, cz);
      pos[c] = corner_pos(cx, cy, cz);
      (values_[ids[c]] < 0 ? any_in : any_out) = true;
    }
    if (!any_in || !any_out) return;
    for (const auto& tet : kTets) polygonize_tetrahedron(tet, ids, pos);
  }

  // One or two triangles where the surface cuts the tetrahedron, facing from its inside corners out.
  void polygonize_tetrahedron(const std::array<int, 4>& tet, const std::size_t ids[8],
                              const glm::vec3 pos[8]) {
    int in[4], out[4], n_in = 0, n_out = 0;
    for (int k : tet) (values_[ids[k]] < 0 ? in[n_in++] : out[n_out++]) = k;
    if (n_in == 0 || n_out == 0) return;
    glm::vec3 in_c(0.0f), out_c(0.0f);
    for (int i = 0; i < n_in; ++i) in_c += pos[in[i]] / float(n_in);
    for (int i = 0; i < n_out; ++i) out_c += pos[out[i]] / float(n_out);
    const glm::vec3 outward = out_c - in_c;
    auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      const glm::vec3 n =
          glm::cross(mesh_.positions[b] - mesh_.positions[a], mesh_.positions[c] - mesh_.positions[a]);
      if (glm::dot(n, outward) < 0) std::swap(b, c);
      mesh_.triangles.push_back({a, b, c});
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

  Bounds box_;
  float cell_;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<float> values_;
  std::array<std::size_t, 8> step_{};
  std::vector<std::uint32_t> edge_vertex_;
  Mesh mesh_;
};

}  // namespace

Mesh polygonize(const std::function<float(const glm::vec3&)>& field, const Bounds& box, float cell) {
  return TetrahedraGrid(field, box, cell).polygonize();
}

void relax_onto_surface(Mesh& mesh, const std::function<float(const glm::vec3&)>& field, float cell,
                        int passes) {
  const std::size_t nv = mesh.positions.size();
  // Vertex neighbours as a CSR list (each edge seen from both triangles; duplicates weigh in twice, evenly).
  std::vector<std::uint32_t> start(nv + 1, 0);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) start[t[k] + 1] += 2;
  for (std::size_t i = 0; i < nv; ++i) start[i + 1] += start[i];
  std::vector<std::uint32_t> nbr(start.back());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (const auto& t : mesh.triangles)
      for (int k = 0; k < 3; ++k) {
        nbr[fill[t[k]]++] = t[(k + 1) % 3];
        nbr[fill[t[k]]++] = t[(k + 2) % 3];
      }
  }
  const float h = 0.25f * cell;
  std::vector<glm::vec3> next(nv);
  for (int pass = 0; pass < passes; ++pass) {
    parallel_for(std::size_t{0}, nv, [&](std::size_t v) {
      glm::vec3 sum(0.0f);
      for (std::uint32_t i = start[v]; i < start[v + 1]; ++i) sum += mesh.positions[nbr[i]];
      glm::vec3 p = start[v + 1] > start[v] ? sum / float(start[v + 1] - start[v]) : mesh.positions[v];
      // One Newton step along a gradient from the tetrahedral 4-point stencil.
      const glm::vec3 k0(1, -1, -1), k1(-1, -1, 1), k2(-1, 1, -1), k3(1, 1, 1);
      const float f0 = field(p + h * k0), f1 = field(p + h * k1), f2 = field(p + h * k2),
                  f3 = field(p + h * k3);
      const float f = 0.25f * (f0 + f1 + f2 + f3);
      const glm::vec3 g = (f0 * k0 + f1 * k1 + f2 * k2 + f3 * k3) / (4.0f * h);
      const float g2 = glm::dot(g, g);
      if (g2 > 1e-12f) p -= (f / g2) * g;
      // Never move further than a cell: the mesh must keep its topology.
      const glm::vec3 d = p - mesh.positions[v];
      next[v] = glm::length(d) > cell ? mesh.positions[v] + d * (cell / glm::length(d)) : p;
    });
    mesh.positions.swap(next);
  }
}

}  // namespace airbrush
