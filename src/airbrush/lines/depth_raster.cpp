#include "airbrush/lines/depth_raster.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "airbrush/core/parallel.h"

namespace airbrush {
namespace {

// A clipped triangle's corner: pixel position and eye depth, with 1/w for perspective-correct depth.
struct Corner {
  float x, y, inv_w, depth_over_w;
};

// Rows per band: each band is rasterized by one task, which walks every triangle overlapping it.
constexpr int kBandRows = 32;

// Clips the clip-space triangle at the near plane (z >= -w), giving 0, 3 or 4 corners.
int clip_near(const std::array<glm::vec4, 3>& in, const std::array<float, 3>& depth, glm::vec4* out,
              float* out_depth) {
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    const glm::vec4 &a = in[i], &b = in[(i + 1) % 3];
    const float da = a.z + a.w, db = b.z + b.w;  // >= 0 inside
    if (da >= 0.0f) out[n] = a, out_depth[n++] = depth[i];
    if ((da >= 0.0f) != (db >= 0.0f)) {
      const float t = da / (da - db);
      out[n] = a + t * (b - a);
      out_depth[n++] = depth[i] + t * (depth[(i + 1) % 3] - depth[i]);
    }
  }
  return n;
}

// `part` (+1) goes with the depth where the raster keeps parts (out.part not empty).
void raster_triangle(const Corner& a, const Corner& b, const Corner& c, int row_begin, int row_end,
                     std::uint32_t part, DepthRaster& out) {
  const bool parts = !out.part.empty();
  const float area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  if (!(std::abs(area) > 0.0f)) return;
  const float min_x = std::min({a.x, b.x, c.x}), max_x = std::max({a.x, b.x, c.x});
  const float min_y = std::min({a.y, b.y, c.y}), max_y = std::max({a.y, b.y, c.y});
  const int x0 = std::max(0, int(std::ceil(min_x - 0.5f))),
            x1 = std::min(out.width - 1, int(std::floor(max_x - 0.5f)));
  const int y0 = std::max(row_begin, int(std::ceil(min_y - 0.5f)));
  const int y1 = std::min(row_end - 1, int(std::floor(max_y - 0.5f)));
  if (x0 > x1 || y0 > y1) return;
  const float inv_area = 1.0f / area;
  for (int y = y0; y <= y1; ++y) {
    const float py = float(y) + 0.5f;
    float* row = &out.depth[std::size_t(y) * out.width];
    std::uint32_t* part_row = parts ? &out.part[std::size_t(y) * out.width] : nullptr;
    for (int x = x0; x <= x1; ++x) {
      const float px = float(x) + 0.5f;
      // Barycentric weights; a pixel centre on an edge counts for both triangles (the depth is the same).
      const float wa = ((b.x - px) * (c.y - py) - (b.y - py) * (c.x - px)) * inv_area;
      const float wb = ((c.x - px) * (a.y - py) - (c.y - py) * (a.x - px)) * inv_area;
      const float wc = 1.0f - wa - wb;
      if (wa < 0.0f || wb < 0.0f || wc < 0.0f) continue;
      const float inv_w = wa * a.inv_w + wb * b.inv_w + wc * c.inv_w;
      const float d = (wa * a.depth_over_w + wb * b.depth_over_w + wc * c.depth_over_w) / inv_w;
      if (d < row[x]) {
        row[x] = d;
        if (parts) part_row[x] = part;
      }
    }
  }
}

// The screen of a width x height raster cut into bands of kBandRows rows.
struct Screen {
  int width, height, bands;
  Screen(int w, int h) : width(w), height(h), bands((h + kBandRows - 1) / kBandRows) {}
  // The pixel corner of a clip-space point in front of the near plane, with eye depth `depth`.
  Corner corner(const glm::vec4& p, float depth) const {
    const float inv_w = 1.0f / p.w;
    return Corner{(p.x * inv_w * 0.5f + 0.5f) * float(width), (0.5f - p.y * inv_w * 0.5f) * float(height),
                  inv_w, depth * inv_w};
  }
  // The bands of rows a triangle with corners at these heights may cover (none when y < x).
  glm::ivec2 bands_of(float y0, float y1, float y2) const {
    const float min_y = std::min({y0, y1, y2}), max_y = std::max({y0, y1, y2});
    if (!(max_y >= 0.0f && min_y <= float(height))) return glm::ivec2(0, -1);  // off screen, or not a number
    return glm::ivec2(std::max(0, int(min_y) / kBandRows), std::min(bands - 1, int(max_y) / kBandRows));
  }
};

// A triangle made by clipping a face at the near plane.
struct ClippedTriangle {
  Corner c[3];
  glm::ivec2 bands;
  std::uint32_t part;
};

// The faces that cross the near plane, clipped into triangles in front of it (a quad becomes two), in face
// order; those on screen only.
std::vector<ClippedTriangle> clipped_at_near(const std::vector<glm::uvec3>& triangles,
                                             const std::vector<std::uint8_t>& crosses_near,
                                             const std::vector<glm::vec4>& clip,
                                             const std::vector<float>& eye_depth, const Screen& screen,
                                             const std::vector<std::uint32_t>* face_part) {
  std::vector<ClippedTriangle> out;
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    if (!crosses_near[f]) continue;
    const glm::uvec3 t = triangles[f];
    const std::array<glm::vec4, 3> in{clip[t.x], clip[t.y], clip[t.z]};
    const std::array<float, 3> depth{eye_depth[t.x], eye_depth[t.y], eye_depth[t.z]};
    glm::vec4 poly[4];
    float poly_depth[4];
    const int n = clip_near(in, depth, poly, poly_depth);
    for (int k = 2; k < n; ++k) {
      ClippedTriangle e{{screen.corner(poly[0], poly_depth[0]), screen.corner(poly[k - 1], poly_depth[k - 1]),
                         screen.corner(poly[k], poly_depth[k])},
                        {},
                        face_part ? (*face_part)[f] + 1 : 0u};
      e.bands = screen.bands_of(e.c[0].y, e.c[1].y, e.c[2].y);
      if (e.bands.y >= e.bands.x) out.push_back(e);
    }
  }
  return out;
}

// Each band's triangles: the faces (by index), then the clipped triangles (numbered from the face count),
// band b's in members[start[b] .. start[b + 1]).
struct BandLists {
  std::vector<std::uint32_t> start, members;
};

BandLists band_lists(const std::vector<glm::ivec2>& face_bands, const std::vector<ClippedTriangle>& clipped,
                     int bands) {
  BandLists l;
  l.start.assign(bands + 1, 0);
  auto count = [&](const glm::ivec2& r) {
    for (int b = r.x; b <= r.y; ++b) ++l.start[b + 1];
  };
  for (const glm::ivec2& r : face_bands) count(r);
  for (const ClippedTriangle& e : clipped) count(e.bands);
  for (int b = 0; b < bands; ++b) l.start[b + 1] += l.start[b];
  l.members.resize(l.start[bands]);
  std::vector<std::uint32_t> fill(l.start.begin(), l.start.end() - 1);
  const std::size_t nf = face_bands.size();
  for (std::size_t f = 0; f < nf; ++f)
    for (int b = face_bands[f].x; b <= face_bands[f].y; ++b) l.members[fill[b]++] = std::uint32_t(f);
  for (std::size_t i = 0; i < clipped.size(); ++i)
    for (int b = clipped[i].bands.x; b <= clipped[i].bands.y; ++b)
      l.members[fill[b]++] = std::uint32_t(nf + i);
  return l;
}

}  // namespace

void rasterize_depth(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles,
                     const glm::mat4& view, const glm::mat4& projection, int width, int height,
                     DepthRaster& out, const std::vector<std::uint32_t>* face_part) {
  out.width = width, out.height = height;
  out.depth.assign(std::size_t(width) * height, DepthRaster::kEmpty);
  if (face_part)
    out.part.assign(out.depth.size(), 0);
  else
    out.part.clear();
  const auto part_of = [&](std::size_t f) { return face_part ? (*face_part)[f] + 1 : 0u; };
  if (width <= 0 || height <= 0) return;
  const Screen screen(width, height);
  // Every vertex once: its clip position, eye depth and, in front of the near plane, its screen corner.
  const std::size_t nv = positions.size(), nf = triangles.size();
  std::vector<glm::vec4> clip(nv);
  std::vector<float> eye_depth(nv);
  std::vector<Corner> corner(nv);
  parallel_for_ranges(std::size_t{0}, nv, 1 << 14, [&](std::size_t begin, std::size_t end) {
    for (std::size_t v = begin; v < end; ++v) {
      const glm::vec4 e = view * glm::vec4(positions[v], 1.0f);
      eye_depth[v] = -e.z;
      clip[v] = projection * e;
      corner[v] = screen.corner(clip[v], eye_depth[v]);
    }
  });
  auto in_front = [&](std::uint32_t v) { return clip[v].z + clip[v].w >= 0.0f && clip[v].w > 0.0f; };
  // The bands of rows each face may cover; faces that cross the near plane are clipped instead.
  std::vector<glm::ivec2> face_bands(nf);
  std::vector<std::uint8_t> crosses_near(nf, 0);
  parallel_for_ranges(std::size_t{0}, nf, 1 << 14, [&](std::size_t begin, std::size_t end) {
    for (std::size_t f = begin; f < end; ++f) {
      const glm::uvec3 t = triangles[f];
      if (in_front(t.x) && in_front(t.y) && in_front(t.z)) {
        face_bands[f] = screen.bands_of(corner[t.x].y, corner[t.y].y, corner[t.z].y);
      } else {
        face_bands[f] = glm::ivec2(0, -1);
        crosses_near[f] = 1;
      }
    }
  });
  const std::vector<ClippedTriangle> clipped =
      clipped_at_near(triangles, crosses_near, clip, eye_depth, screen, face_part);
  // Each band walks only its own triangles.
  const BandLists lists = band_lists(face_bands, clipped, screen.bands);
  parallel_for(0, screen.bands, [&](int band) {
    const int row_begin = band * kBandRows, row_end = std::min(height, row_begin + kBandRows);
    for (std::uint32_t k = lists.start[band]; k < lists.start[band + 1]; ++k) {
      const std::uint32_t m = lists.members[k];
      if (m < nf) {
        const glm::uvec3 t = triangles[m];
        raster_triangle(corner[t.x], corner[t.y], corner[t.z], row_begin, row_end, part_of(m), out);
      } else {
        const ClippedTriangle& e = clipped[m - nf];
        raster_triangle(e.c[0], e.c[1], e.c[2], row_begin, row_end, e.part, out);
      }
    }
  });
}

void rasterize_figure_depth(const MeshTopology& t, const Camera& camera, DepthRaster& out) {
  // A figure of several parts keeps each pixel's part, so that a part hides the strokes of another.
  std::vector<std::uint32_t> face_part;
  if (t.parts.size() > 1) {
    face_part.resize(t.face_count());
    for (std::uint32_t p = 0; p < t.parts.size(); ++p)
      std::fill(face_part.begin() + t.parts[p].first_face, face_part.begin() + t.parts[p].end_face(), p);
  }
  rasterize_depth(t.positions, t.triangles, camera.view, camera.projection, camera.width, camera.height, out,
                  face_part.empty() ? nullptr : &face_part);
}

}  // namespace airbrush
