#include "airbrush/shading/blur_on_sphere.h"

#include "airbrush/image/blur.h"

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

namespace airbrush {
namespace {

// A regular grid of (color * weight, weight) samples over a box around the visible hemisphere.
struct Grid {
  int nx, ny, nz;
  glm::vec3 origin;
  float h;
  std::vector<glm::vec4> v;
  std::size_t index(int x, int y, int z) const { return (std::size_t(z) * ny + y) * nx + x; }
};

void blur_axis(Grid& g, int axis, const std::vector<float>& kernel) {
  const int radius = static_cast<int>(kernel.size() / 2);
  const int n[3] = {g.nx, g.ny, g.nz};
  const int len = n[axis];
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  tbb::parallel_for(0, n[a2], [&](int j2) {
    std::vector<glm::vec4> line(len);
    for (int j1 = 0; j1 < n[a1]; ++j1) {
      int c[3];
      c[a1] = j1, c[a2] = j2;
      for (int i = 0; i < len; ++i) {
        c[axis] = i;
        line[i] = g.v[g.index(c[0], c[1], c[2])];
      }
      for (int i = 0; i < len; ++i) {
        glm::vec4 acc(0.0f);
        const int lo = std::max(0, i - radius), hi = std::min(len - 1, i + radius);
        for (int k = lo; k <= hi; ++k) acc += kernel[k - i + radius] * line[k];
        c[axis] = i;
        g.v[g.index(c[0], c[1], c[2])] = acc;
      }
    }
  });
}

}  // namespace

void blur_on_sphere(SphereMap& map, float sigma_degrees) {
  if (!(sigma_degrees > 0.0f)) return;
  const float sigma = sigma_degrees * std::numbers::pi_v<float> / 180.0f;
  const float h = std::max(0.5f * sigma, 2.0f / 160.0f);
  const float margin = 3.0f * sigma + 2.0f * h;
  Grid g;
  g.h = h;
  g.origin = {-1.0f - margin, -1.0f - margin, -margin};
  g.nx = g.ny = static_cast<int>(std::ceil((2.0f + 2.0f * margin) / h)) + 2;
  g.nz = static_cast<int>(std::ceil((1.0f + 2.0f * margin) / h)) + 2;
  g.v.assign(std::size_t(g.nx) * g.ny * g.nz, glm::vec4(0.0f));

  const DiskLayout& disk = disk_layout(map.size(), map.parameterization);
  const std::size_t count = disk.inside.size();
  auto corner = [&](const glm::vec3& n, int& x0, int& y0, int& z0, glm::vec3& t) {
    const glm::vec3 f = (n - g.origin) / h;
    x0 = static_cast<int>(f.x), y0 = static_cast<int>(f.y), z0 = static_cast<int>(f.z);
    t = f - glm::vec3(x0, y0, z0);
  };
  // Splat, each thread into its own grid (neighbouring texels share voxels), then add the grids up.
  tbb::combinable<std::vector<glm::vec4>> partial(
      [&] { return std::vector<glm::vec4>(g.v.size(), glm::vec4(0.0f)); });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 4096),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      std::vector<glm::vec4>& v = partial.local();
                      for (std::size_t i = range.begin(); i != range.end(); ++i) {
                        const glm::vec4 c = map.image.pixels[disk.inside[i]];
                        const float w = disk.solid_angle[i] * c.w;
                        const glm::vec4 s(glm::vec3(c) * w, w);
                        int x0, y0, z0;
                        glm::vec3 t;
                        corner(disk.normal[i], x0, y0, z0, t);
                        for (int k = 0; k < 8; ++k) {
                          const int dx = k & 1, dy = (k >> 1) & 1, dz = k >> 2;
                          const float kw = (dx ? t.x : 1 - t.x) * (dy ? t.y : 1 - t.y) * (dz ? t.z : 1 - t.z);
                          v[g.index(x0 + dx, y0 + dy, z0 + dz)] += kw * s;
                        }
                      }
                    });
  partial.combine_each([&](const std::vector<glm::vec4>& v) {
    for (std::size_t i = 0; i < v.size(); ++i) g.v[i] += v[i];
  });

  // Two trilinear steps add a variance of h^2/6 each; the grid kernel makes up the rest of sigma^2.
  const float grid_sigma = std::sqrt(std::max(sigma * sigma - h * h / 3.0f, 0.0f)) / h;
  if (grid_sigma > 0.05f) {
    const std::vector<float> kernel = gaussian_kernel(grid_sigma);
    for (int axis = 0; axis < 3; ++axis) blur_axis(g, axis, kernel);
  }

  tbb::parallel_for(std::size_t{0}, count, [&](std::size_t i) {
    int x0, y0, z0;
    glm::vec3 t;
    corner(disk.normal[i], x0, y0, z0, t);
    glm::vec4 acc(0.0f);
    for (int k = 0; k < 8; ++k) {
      const int dx = k & 1, dy = (k >> 1) & 1, dz = k >> 2;
      const float kw = (dx ? t.x : 1 - t.x) * (dy ? t.y : 1 - t.y) * (dz ? t.z : 1 - t.z);
      acc += kw * g.v[g.index(x0 + dx, y0 + dy, z0 + dz)];
    }
    glm::vec4& out = map.image.pixels[disk.inside[i]];
    if (acc.w > 0.0f) out = glm::vec4(glm::vec3(acc) / acc.w, out.w);
  });
  finish_disk(map);
}

}  // namespace airbrush
