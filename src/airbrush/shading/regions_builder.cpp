#include "airbrush/shading/regions_builder.h"
#include "airbrush/core/parallel.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "airbrush/core/float4.h"

namespace airbrush {
namespace {

// Samples per chunk: the samples of a chunk are computed, then splatted, while they are still in cache.
constexpr std::size_t kChunkSamples = std::size_t(1) << 17;
// Pixels whose centres lie on an edge are inside; stepping along a row may take their barycentric coordinate
// a rounding error below zero.
constexpr float kOnEdge = 1e-6f;
// A sample's y for an art pixel that turned out to lie outside its triangle.
constexpr float kNoSample = -1e30f;

}  // namespace

void RegionsBuilder::compute_spans(const Image& art) {
  spans_.clear();
  std::size_t total = 0;
  for (std::size_t ri = 0; ri < setups_.size(); ++ri) {
    const Setup& s = setups_[ri];
    if (s.degenerate()) continue;
    const auto [xmin, xmax] = std::minmax({s.a.x, s.b.x, s.c.x});
    const auto [ymin, ymax] = std::minmax({s.a.y, s.b.y, s.c.y});
    const int bx0 = std::max(0, static_cast<int>(std::floor(xmin)));
    const int bx1 = std::min(art.width - 1, static_cast<int>(std::ceil(xmax)));
    const int by0 = std::max(0, static_cast<int>(std::floor(ymin)));
    const int by1 = std::min(art.height - 1, static_cast<int>(std::ceil(ymax)));
    for (int y = by0; y <= by1; ++y) {
      // Where each barycentric coordinate is >= 0 along the row, widened by a pixel against rounding; the
      // exact test is made per pixel when the samples are computed.
      const glm::vec3 w0 = s.at(bx0, y);
      int lo = bx0, hi = bx1;
      for (int k = 0; k < 3 && lo <= hi; ++k) {
        const float d = s.dwdx[k];
        if (d > 0.0f)
          lo = std::max(lo, static_cast<int>(std::ceil(bx0 - w0[k] / d)) - 1);
        else if (d < 0.0f)
          hi = std::min(hi, static_cast<int>(std::floor(bx0 - w0[k] / d)) + 1);
        else if (w0[k] < 0.0f)
          hi = lo - 1;
      }
      if (lo > hi) continue;
      spans_.push_back({ri, y, lo, hi, total});
      total += std::size_t(hi - lo + 1);
    }
  }
}

void RegionsBuilder::compute_samples(const Image& art, const Span& span, int size, Parameterization p,
                                     Sample* out) const {
  // Four pixels at a time, one in each lane.
  const Setup& s = setups_[span.region];
  const float4 lane = {0.0f, 1.0f, 2.0f, 3.0f};
  const glm::vec3 w0 = s.at(span.x0, span.y);
  const glm::vec4* row = &art.pixels[std::size_t(span.y) * art.width];
  const auto& t = s.target;
  const bool ortho = p == Parameterization::orthographic;
  for (int x = span.x0; x <= span.x1; x += 4, out += 4) {
    const float4 i = float(x - span.x0) + lane;
    const float4 wx = w0.x + i * s.dwdx.x, wy = w0.y + i * s.dwdx.y, wz = w0.z + i * s.dwdx.z;
    float4 nx = wx * t[0].x + wy * t[1].x + wz * t[2].x;
    float4 ny = wx * t[0].y + wy * t[1].y + wz * t[2].y;
    float4 nz;
    if (s.spherical) {
      nz = wx * t[0].z + wy * t[1].z + wz * t[2].z;
      float4 len = nx * nx + ny * ny + nz * nz;
      for (int k = 0; k < 4; ++k) len[k] = std::sqrt(len[k]);
      const float4 inv = 1.0f / len;
      nx *= inv, ny *= inv, nz *= inv;
    } else {
      nz = 1.0f - nx * nx - ny * ny;
      for (int k = 0; k < 4; ++k) nz[k] = std::sqrt(std::max(0.0f, nz[k]));
    }
    const float4 u = (0.5f * size) * (nx + 1.0f), v = (0.5f * size) * (1.0f - ny);
    for (int k = 0, n = std::min(4, span.x1 - x + 1); k < n; ++k) {
      if (wx[k] < -kOnEdge || wy[k] < -kOnEdge || wz[k] < -kOnEdge) {
        out[k].y = kNoSample;
        continue;
      }
      const glm::vec2 uv = ortho && nz[k] >= 0.0f ? glm::vec2(u[k], v[k])
                                                  : to_uv(p, glm::vec3(nx[k], ny[k], nz[k])) * float(size);
      out[k] = {uv.x, uv.y, glm::vec3(row[x + k])};
    }
  }
}

void RegionsBuilder::balance_bands(std::size_t count, int size, int bands) {
  // Every 8th sample is enough to balance by, and the bands do not change the result.
  constexpr std::size_t kStride = 8;
  row_counts_.assign(std::size_t(size) + 1, 0);
  for (std::size_t i = 0; i < count; i += kStride) {
    const float y = samples_[i].y;
    if (y >= 0.0f && y <= float(size)) ++row_counts_[static_cast<std::size_t>(y)];
  }
  band_starts_.assign(1, 0);
  const std::size_t per_band = std::max<std::size_t>(1, count / kStride / bands);
  for (std::size_t y = 0, seen = 0, next = per_band; y < std::size_t(size); ++y) {
    seen += row_counts_[y];
    if (seen >= next && int(band_starts_.size()) < bands)
      band_starts_.push_back(int(y) + 1), next += per_band;
  }
  band_starts_.push_back(size);
}

void RegionsBuilder::splat_band(std::size_t count, int row_lo, int row_hi) {
  const int size = grid_.width;
  const float y_lo = row_lo - 0.5f, y_hi = row_hi + 0.5f;  // samples that can touch the band's rows
  for (std::size_t i = 0; i < count; ++i) {
    const Sample& s = samples_[i];
    if (!(s.y >= y_lo && s.y < y_hi)) continue;
    const float fx = s.x - 0.5f, fy = s.y - 0.5f;  // >= -0.5, so truncating x + 1 gives floor(x) + 1
    const int x0 = static_cast<int>(fx + 1.0f) - 1, y0 = static_cast<int>(fy + 1.0f) - 1;
    const float tx = fx - x0, ty = fy - y0;
    const float4 c = {s.color.x, s.color.y, s.color.z, 1.0f};
    const float4 rows[2] = {(1.0f - ty) * c, ty * c};
    for (int dy = 0; dy < 2; ++dy) {
      const int y = y0 + dy;
      if (y < row_lo || y >= row_hi) continue;
      glm::vec4* texel = &grid_.sum[std::size_t(y) * size];
      if (x0 >= 0) add4(texel[x0], (1.0f - tx) * rows[dy]);
      if (x0 + 1 < size) add4(texel[x0 + 1], tx * rows[dy]);
    }
  }
}

void RegionsBuilder::build(const Image& art, const std::vector<Region>& regions, int size, Parameterization p,
                           SphereMap& out) {
  setups_.clear();
  for (const Region& r : regions) setups_.emplace_back(r);
  compute_spans(art);
  grid_.reset(size, size);
  // Samples are splatted in their order in the spans (region by region, row by row), chunk by chunk. Each
  // band of map rows is written by one task only, so every texel adds up its samples in that order whatever
  // the bands are: the result is the same on any number of threads.
  const int bands = std::max(1, std::min(size, parallel_thread_count()));
  for (std::size_t span_begin = 0, span_end = 0; span_begin < spans_.size(); span_begin = span_end) {
    const std::size_t first = spans_[span_begin].first;
    span_end = span_begin + 1;
    while (span_end < spans_.size() && spans_[span_end].first - first < kChunkSamples) ++span_end;
    const Span& tail = spans_[span_end - 1];
    const std::size_t count = tail.first + std::size_t(tail.x1 - tail.x0 + 1) - first;
    samples_.resize(
        std::max(samples_.size(), count + 4));  // + 4: the lanes past the last span end point here
    parallel_for_ranges(span_begin, span_end, 16, [&](std::size_t spans_first, std::size_t spans_last) {
      for (std::size_t si = spans_first; si != spans_last; ++si)
        compute_samples(art, spans_[si], size, p, &samples_[spans_[si].first - first]);
    });
    // Bands of equal sample counts, so that no task waits for another.
    balance_bands(count, size, bands);
    parallel_for(std::size_t{0}, band_starts_.size() - 1, [&](std::size_t band) {
      if (band_starts_[band] < band_starts_[band + 1])
        splat_band(count, band_starts_[band], band_starts_[band + 1]);
    });
  }
  if (out.image.width != size || out.image.height != size) out.image = Image(size, size);
  out.parameterization = p;
  push_pull_.fill(grid_, out.image.pixels.data());
  finish_disk(out);
}

SphereMap from_regions(const Image& art, const std::vector<Region>& regions, int size, Parameterization p) {
  SphereMap map;
  RegionsBuilder().build(art, regions, size, p, map);
  return map;
}

}  // namespace airbrush
