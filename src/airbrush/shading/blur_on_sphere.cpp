#include "airbrush/shading/blur_on_sphere.h"
#include "airbrush/core/parallel.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>

#include <glm/vec4.hpp>

#include "airbrush/core/float4.h"
#include "airbrush/core/thread_scratch.h"
#include "airbrush/image/blur.h"

namespace airbrush {
namespace {

// A regular grid of (color * weight, weight) samples over a box around the visible hemisphere.
struct Grid {
  int n[3] = {0, 0, 0};
  glm::vec3 origin{0.0f};
  float h = 1.0f;
  std::size_t stride[3] = {0, 0, 0};
  glm::vec4* v = nullptr;

  float coord(int axis, int i) const { return origin[axis] + h * i; }
  std::size_t index(int x, int y, int z) const { return x + y * stride[1] + z * stride[2]; }
  /// The voxel below-left-behind a unit normal, and the trilinear weights towards the next ones.
  void corner(const glm::vec3& normal, int c[3], float4& t) const {
    const glm::vec3 f = (normal - origin) / h;
    for (int a = 0; a < 3; ++a) c[a] = static_cast<int>(f[a]), t[a] = f[a] - c[a];
    t[3] = 0.0f;
  }
};

// The voxels of one grid line whose centres lie within `width` of the unit sphere, as at most two runs of
// indices (the line may pass through the hollow inside). `rho2` is the squared distance of the line from
// the sphere's diameter along it. Runs are widened by a voxel against rounding and clamped to the grid.
struct Runs {
  int count = 0;
  int lo[2] = {0, 0}, hi[2] = {0, 0};
};
Runs band_runs(float origin, float h, int len, float rho2, float width) {
  Runs runs;
  const float outer = (1.0f + width) * (1.0f + width) - rho2;
  if (outer < 0.0f) return runs;
  const float b = std::sqrt(outer);
  const float a = width < 1.0f ? std::sqrt(std::max(0.0f, (1.0f - width) * (1.0f - width) - rho2)) : 0.0f;
  const auto add = [&](float c0, float c1) {
    const int lo = std::max(0, static_cast<int>(std::floor((c0 - origin) / h)) - 1);
    const int hi = std::min(len - 1, static_cast<int>(std::ceil((c1 - origin) / h)) + 1);
    if (lo > hi) return;
    if (runs.count > 0 && lo <= runs.hi[runs.count - 1] + 1) {
      runs.hi[runs.count - 1] = std::max(hi, runs.hi[runs.count - 1]);
      return;
    }
    runs.lo[runs.count] = lo, runs.hi[runs.count] = hi, ++runs.count;
  };
  if (a <= 0.0f) {
    add(-b, b);
  } else {
    add(-b, -a);
    add(a, b);
  }
  return runs;
}

// Calls fn(runs, rho2, base, stride) for every grid line along `axis` (its voxels are base + i * stride), in
// parallel over the slowest of the other two axes, the other one innermost so that neighbouring lines share
// cache lines. `width` is in units of the sphere's radius.
template <class Fn>
void for_each_band_line(const Grid& g, int axis, float width, Fn&& fn) {
  const int inner = axis == 0 ? 1 : 0, outer = axis == 2 ? 1 : 2;
  parallel_for(0, g.n[outer], [&](int jo) {
    const float co = g.coord(outer, jo);
    for (int ji = 0; ji < g.n[inner]; ++ji) {
      const float ci = g.coord(inner, ji);
      const Runs runs = band_runs(g.origin[axis], g.h, g.n[axis], co * co + ci * ci, width);
      if (runs.count == 0) continue;
      fn(runs, co * co + ci * ci, jo * g.stride[outer] + ji * g.stride[inner], g.stride[axis]);
    }
  });
}

// Blurs the grid along `axis` at the voxels within `width` of the sphere, reading up to `radius` voxels
// beyond them (the grid counts as zero outside). With `input_width` > 0, only voxels within that distance
// of the sphere are read, and the others count as zero.
void blur_axis(const Grid& g, int axis, float width, float input_width, const std::vector<float>& kernel) {
  const int radius = static_cast<int>(kernel.size() / 2), taps = 2 * radius + 1;
  for_each_band_line(g, axis, width, [&](const Runs& runs, float rho2, std::size_t base, std::size_t stride) {
    const Runs input =
        input_width > 0.0f ? band_runs(g.origin[axis], g.h, g.n[axis], rho2, input_width) : Runs{};
    // The run's input, with `radius` zeros on either side: output i reads line[i - in_lo + m], m < taps.
    thread_local std::vector<float4> line;
    line.resize(std::size_t(g.n[axis]) + 2 * radius + 4);
    for (int r = 0; r < runs.count; ++r) {
      const int in_lo = std::max(0, runs.lo[r] - radius),
                in_hi = std::min(g.n[axis] - 1, runs.hi[r] + radius);
      const int in_count = in_hi - in_lo + 1;
      if (input_width > 0.0f) {
        std::fill(line.begin(), line.begin() + 2 * radius + in_count + 4, float4{});
        for (int q = 0; q < input.count; ++q)
          for (int i = std::max(in_lo, input.lo[q]); i <= std::min(in_hi, input.hi[q]); ++i)
            line[radius + i - in_lo] = load4(g.v[base + i * stride]);
      } else {
        std::fill(line.begin(), line.begin() + radius, float4{});
        for (int i = 0; i < in_count; ++i) line[radius + i] = load4(g.v[base + (in_lo + i) * stride]);
        std::fill(line.begin() + radius + in_count, line.begin() + 2 * radius + in_count + 4, float4{});
      }
      // Four outputs at a time: four independent sums, and each input read once for all four.
      for (int i = runs.lo[r]; i <= runs.hi[r]; i += 4) {
        const float4* in = &line[i - in_lo];
        float4 a0{}, a1{}, a2{}, a3{};
        for (int m = 0; m < taps; ++m) {
          const float w = kernel[m];
          a0 += w * in[m], a1 += w * in[m + 1], a2 += w * in[m + 2], a3 += w * in[m + 3];
        }
        const float4 out[4] = {a0, a1, a2, a3};
        for (int k = 0; k < 4 && i + k <= runs.hi[r]; ++k) store4(g.v[base + (i + k) * stride], out[k]);
      }
    }
  });
}

// What blurs of one map size, parameterization and sigma share, kept for the next blur on this thread: the
// grid's storage, and the disk texels ordered by the grid layer (z) of their corner for the splat.
struct Workspace {
  std::vector<glm::vec4> voxels;
  const DiskLayout* disk = nullptr;
  float sigma = 0.0f;
  std::vector<std::uint32_t> order;        // disk texel numbers (into DiskLayout's arrays), layer by layer
  std::vector<std::uint32_t> layer_start;  // per layer, into order; then order.size()
  std::vector<std::uint32_t> cell;         // per entry of order: the voxel below-left-behind its normal
  std::vector<float4> weight;              // per entry of order: the trilinear weights towards the next ones
};

// Orders the disk texels by the grid layer of their voxel, and notes each one's voxel and weights.
void plan_splat(const Grid& g, const DiskLayout& disk, Workspace& ws) {
  const std::size_t count = disk.inside.size();
  std::vector<std::uint32_t> layer(count);
  parallel_for(std::size_t{0}, count, [&](std::size_t i) {
    int c[3];
    float4 t;
    g.corner(disk.normal[i], c, t);
    layer[i] = std::uint32_t(c[2]);
  });
  ws.layer_start.assign(std::size_t(g.n[2]) + 1, 0);
  for (std::uint32_t l : layer) ++ws.layer_start[l + 1];
  for (std::size_t l = 1; l < ws.layer_start.size(); ++l) ws.layer_start[l] += ws.layer_start[l - 1];
  ws.order.resize(count);
  std::vector<std::uint32_t> next(ws.layer_start.begin(), ws.layer_start.end() - 1);
  for (std::size_t i = 0; i < count; ++i) ws.order[next[layer[i]]++] = std::uint32_t(i);
  ws.cell.resize(count);
  ws.weight.resize(count);
  parallel_for(std::size_t{0}, count, [&](std::size_t k) {
    int c[3];
    g.corner(disk.normal[ws.order[k]], c, ws.weight[k]);
    ws.cell[k] = std::uint32_t(g.index(c[0], c[1], c[2]));
  });
}

// The eight trilinear weights of t, in the order (x, y, z) = (0,0,0), (1,0,0), (0,1,0), ... (1,1,1).
void trilinear_weights(const float4& t, float w[8]) {
  const float yz[4] = {(1.0f - t[1]) * (1.0f - t[2]), t[1] * (1.0f - t[2]), (1.0f - t[1]) * t[2],
                       t[1] * t[2]};
  for (int k = 0; k < 4; ++k) w[2 * k] = yz[k] * (1.0f - t[0]), w[2 * k + 1] = yz[k] * t[0];
}

// The eight voxels of a cell, as offsets from its first, in trilinear_weights' order.
std::array<std::size_t, 8> corner_offsets(const Grid& g) {
  std::array<std::size_t, 8> offset;
  for (int k = 0; k < 8; ++k) offset[k] = (k & 1) + ((k >> 1) & 1) * g.stride[1] + (k >> 2) * g.stride[2];
  return offset;
}

// The splat: each texel adds color times solid angle, and the weight, into the eight voxels around its
// normal. Texels go layer by layer, the even layers in parallel and then the odd ones: a texel writes its
// layer and the next, so no two tasks touch a voxel, and each voxel adds its texels in one order on any
// number of threads.
void splat(Grid& g, const DiskLayout& disk, const Workspace& ws, const SphereMap& map) {
  const std::array<std::size_t, 8> corner_offset = corner_offsets(g);
  for (int parity = 0; parity < 2; ++parity)
    parallel_for(0, (g.n[2] - parity + 1) / 2, [&](int half) {
      // Neighbouring texels mostly share a cell: a run of them adds up in registers before the cell's
      // voxels are read and written once.
      const int layer = 2 * half + parity;
      std::uint32_t run_cell = ~0u;
      float4 acc[8] = {};
      const auto flush = [&] {
        if (run_cell == ~0u) return;
        for (int c = 0; c < 8; ++c) add4(g.v[run_cell + corner_offset[c]], acc[c]);
      };
      for (std::uint32_t k = ws.layer_start[layer]; k < ws.layer_start[layer + 1]; ++k) {
        if (ws.cell[k] != run_cell) {
          flush();
          run_cell = ws.cell[k];
          for (float4& a : acc) a = float4{};
        }
        const std::uint32_t i = ws.order[k];
        const glm::vec4 c = map.image.pixels[disk.inside[i]];
        const float w = disk.solid_angle[i] * c.w;
        const float4 s = {c.x * w, c.y * w, c.z * w, w};
        float tw[8];
        trilinear_weights(ws.weight[k], tw);
        for (int c8 = 0; c8 < 8; ++c8) acc[c8] += tw[c8] * s;
      }
      flush();
    });
}

// Read back: each texel takes the normalised trilinear blend of its cell's voxels.
void read_back(const Grid& g, const DiskLayout& disk, const Workspace& ws, SphereMap& map) {
  const std::array<std::size_t, 8> corner_offset = corner_offsets(g);
  parallel_for_ranges(std::size_t{0}, disk.inside.size(), 4096, [&](std::size_t first, std::size_t last) {
    for (std::size_t k = first; k != last; ++k) {
      const glm::vec4* cell = g.v + ws.cell[k];
      float tw[8];
      trilinear_weights(ws.weight[k], tw);
      float4 part[4];
      for (int c = 0; c < 4; ++c)
        part[c] = tw[2 * c] * load4(cell[corner_offset[2 * c]]) +
                  tw[2 * c + 1] * load4(cell[corner_offset[2 * c + 1]]);
      const float4 acc = (part[0] + part[1]) + (part[2] + part[3]);
      glm::vec4& out = map.image.pixels[disk.inside[ws.order[k]]];
      if (acc[3] > 0.0f) out = glm::vec4(acc[0] / acc[3], acc[1] / acc[3], acc[2] / acc[3], out.w);
    }
  });
}

}  // namespace

void blur_on_sphere(SphereMap& map, float sigma_degrees) {
  if (!(sigma_degrees > 0.0f)) return;
  const float sigma = sigma_degrees * std::numbers::pi_v<float> / 180.0f;
  const float h = std::max(0.5f * sigma + 0.01f, 0.02f);
  const float margin = 3.0f * sigma + 2.0f * h;
  Grid g;
  g.h = h;
  g.origin = {-1.0f - margin, -1.0f - margin, -margin};
  g.n[0] = g.n[1] = static_cast<int>(std::ceil((2.0f + 2.0f * margin) / h)) + 2;
  g.n[2] = static_cast<int>(std::ceil((1.0f + 2.0f * margin) / h)) + 2;
  g.stride[0] = 1, g.stride[1] = std::size_t(g.n[0]), g.stride[2] = std::size_t(g.n[0]) * g.n[1];
  ThreadScratch<Workspace> scratch;
  Workspace& ws = scratch.get();
  ws.voxels.resize(g.stride[2] * g.n[2]);
  g.v = ws.voxels.data();

  // Two trilinear steps add a variance of h^2/6 each; the grid kernel makes up the rest of sigma^2.
  const float grid_sigma = std::sqrt(std::max(sigma * sigma - h * h / 3.0f, 0.0f)) / h;
  const std::vector<float> kernel =
      grid_sigma > 0.05f ? gaussian_kernel(grid_sigma) : std::vector<float>{1.0f};
  const int radius = static_cast<int>(kernel.size() / 2);
  // Only voxels near the sphere matter. The splat writes, and the read-back reads, those within sqrt(3) h of
  // it. The z blur reads `radius` voxels beyond them (and a band's runs may reach a voxel further), so the y
  // blur must produce a wider band, and the x blur a wider one still.
  const float width_z = std::sqrt(3.0f) * h;
  const float width_y = width_z + (radius + 1) * h, width_x = width_y + (radius + 1) * h;

  // Clear the splat's band (the x blur reads nothing else), then splat.
  for_each_band_line(g, 0, width_z, [&](const Runs& runs, float, std::size_t base, std::size_t) {
    for (int r = 0; r < runs.count; ++r)
      std::fill(g.v + base + runs.lo[r], g.v + base + runs.hi[r] + 1, glm::vec4(0.0f));
  });
  const DiskLayout& disk = disk_layout(map.size(), map.parameterization);
  if (ws.disk != &disk || ws.sigma != sigma) {
    plan_splat(g, disk, ws);
    ws.disk = &disk, ws.sigma = sigma;
  }
  splat(g, disk, ws, map);
  if (radius > 0) {
    blur_axis(g, 0, width_x, width_z, kernel);
    blur_axis(g, 1, width_y, 0.0f, kernel);
    blur_axis(g, 2, width_z, 0.0f, kernel);
  }

  read_back(g, disk, ws, map);
  finish_disk(map);
}

}  // namespace airbrush
