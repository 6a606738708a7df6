// DepthRaster: the depth of the nearest surface at each pixel, rasterized on the CPU, for testing strokes'
// visibility where no OpenGL depth buffer is at hand (the CLI's `lines --strokes`, the library without GL).
// Written here rather than borrowed: only the depth is needed, and a z-buffer over triangles is short.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "airbrush/core/check.h"
#include "airbrush/geometry/topology.h"
#include "airbrush/lines/camera.h"

namespace airbrush {

struct DepthRaster {
  int width = 0, height = 0;
  /// Eye-space depth (distance in front of the eye along the view axis, mesh units) at each pixel centre,
  /// top row first; +infinity where no triangle covers the pixel.
  std::vector<float> depth;
  /// Empty, or per pixel the nearest surface's part plus one (0: none), for figures of several parts: a
  /// stroke behind another part is hidden by it even where it lies within the depth tolerance of its own.
  std::vector<std::uint32_t> part;

  float at(int x, int y) const {
    AIRBRUSH_DCHECK(x >= 0 && y >= 0 && x < width && y < height);
    return depth[std::size_t(y) * width + x];
  }
  static constexpr float kEmpty = std::numeric_limits<float>::infinity();
};

/// Rasterizes `triangles` over `positions` seen through `view` (mesh to eye) and `projection` (eye to clip)
/// into a width x height raster: pixel (x, y) covers [x, x+1) x [y, y+1) with y down, sampled at its centre,
/// as OpenGL does. Triangles are clipped at the near plane; both windings count. With `face_part` (one per
/// triangle), each pixel's part is kept too. Parallel.
void rasterize_depth(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles,
                     const glm::mat4& view, const glm::mat4& projection, int width, int height,
                     DepthRaster& out, const std::vector<std::uint32_t>* face_part = nullptr);

/// The depth of the view `camera` of `topology` rasterized on the CPU (rasterize_depth), with each pixel's
/// part for a mesh of several.
void rasterize_figure_depth(const MeshTopology& topology, const Camera& camera, DepthRaster& out);

}  // namespace airbrush
