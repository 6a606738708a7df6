// How a chain in mesh space becomes strokes: projected, its visibility sampled against the depth raster and
// split where it changes, the short pieces dropped. Internal to the lines module: view_strokes.cpp finds the
// chains kind by kind, figure_strokes.cpp adds the curves where parts cross.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "airbrush/core/parallel.h"
#include "airbrush/geometry/topology.h"
#include "airbrush/lines/depth_raster.h"
#include "airbrush/lines/smooth_contours.h"
#include "airbrush/lines/stroke.h"
#include "airbrush/lines/view_strokes.h"

namespace airbrush::detail {

// Visibility is sampled at least this often along a stroke on screen (pixels).
constexpr float kSampleSpacing = 1.0f;
// The passes over a chain's points read scattered vertices and depth pixels, and ask for those of the point
// this many ahead, so that the memory works on several at once (about 4% of the view's strokes' time on the
// dragon).
constexpr std::size_t kAhead = 16;

inline float warm_weight(const glm::vec3& normal, const glm::vec3& light, float blend) {
  const float d = glm::dot(normal, light);
  if (!(blend > 0.0f)) return d > 0.0f ? 1.0f : 0.0f;
  const float t = std::clamp((d + blend) / (2.0f * blend), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// A chain in mesh space: positions and warm weights, before projection.
struct MeshStroke {
  StrokeKind kind;
  bool closed;
  std::uint32_t part = 0;  ///< the part of the mesh the chain lies on
  std::vector<glm::vec3> positions;
  std::vector<float> warm;
  std::vector<float> fade;  ///< empty: 1 everywhere
  /// With StrokeSettings::surface_points: each position as a point of a mesh edge (a vertex: an edge
  /// (v, v)); empty otherwise, or where the chain does not lie on edges.
  std::vector<ContourPoint> anchors;
};

class Projector {
 public:
  // The depth tolerance scales with the framed radius, or for a figure of several parts with each part's
  // own size where that is smaller: an eye under its lid lies a little behind the skin, far less than the
  // whole figure's tolerance.
  Projector(const StrokeCamera& c, const DepthRaster* depth, const StrokeSettings& s, const MeshTopology& t)
      : c_(c), depth_(depth), tolerance_(s.depth_tolerance * c.radius) {
    orthographic_ = c.projection[3][3] == 1.0f;
    for (const float r : t.part_radius) part_tolerance_.push_back(s.depth_tolerance * std::min(c.radius, r));
  }

  // The tolerance of strokes on `part`.
  float tolerance(std::uint32_t part) const {
    return part < part_tolerance_.size() ? part_tolerance_[part] : tolerance_;
  }
  // How the depth raster numbers `part` (the raster may cover a larger figure than this mesh).
  std::uint32_t raster_part(std::uint32_t part) const {
    return raster_parts_ && part < raster_parts_->size() ? (*raster_parts_)[part] : part;
  }
  void set_raster_parts(const std::vector<std::uint32_t>* parts) { raster_parts_ = parts; }

  // (x, y, depth, warm) of p, or false where p lies behind the eye.
  bool project(const glm::vec3& p, float warm, glm::vec4& out) const {
    const glm::vec4 e = c_.view * glm::vec4(p, 1.0f);
    const glm::vec4 clip = c_.projection * e;
    if (!orthographic_ && !(clip.w > 1e-6f * c_.radius)) return false;
    const float inv_w = 1.0f / clip.w;
    out = glm::vec4((clip.x * inv_w * 0.5f + 0.5f) * float(c_.width),
                    (0.5f - clip.y * inv_w * 0.5f) * float(c_.height), -e.z, warm);
    return std::isfinite(out.x) && std::isfinite(out.y);
  }

  // The depth at pixel position (x, y), +infinity off the raster or where no surface is; NaN without one.
  float depth_at(const glm::vec2& q) const {
    if (!depth_) return std::numeric_limits<float>::quiet_NaN();
    const int x = int(std::floor(q.x)), y = int(std::floor(q.y));
    if (x < 0 || y < 0 || x >= depth_->width || y >= depth_->height) return DepthRaster::kEmpty;
    return depth_->at(x, y);
  }

  // Asks the memory for the depth around p, which visible(p) reads soon.
  void prefetch(const glm::vec4& p) const {
    if (!depth_) return;
    const int px = int(std::floor(p.x)), py = int(std::floor(p.y)), w = depth_->width;
    if (px < 1 || py < 1 || px >= w - 1 || py >= depth_->height - 1) return;
    const float* centre = depth_->depth.data() + std::size_t(py) * w + px;
    for (const float* row : {centre - w, centre, centre + w}) __builtin_prefetch(row);
  }

  // Visible unless the depth raster's farthest sample around the point lies in front of it by more than
  // the tolerance: at a contour the pixels beside it show what is behind, so it stays visible.
  // With a raster of parts, a neighbour of another part than the stroke's (`part`, as the raster numbers it)
  // gets no tolerance: the stroke is behind it.
  static constexpr std::uint32_t kAnyPart =
      0xFFFFFFFFu;  ///< a stroke on two parts at once (where they cross)
  bool visible(const glm::vec4& p, float tolerance, std::uint32_t part) const {
    if (!depth_) return true;
    const int px = int(std::floor(p.x)), py = int(std::floor(p.y));
    const int w = depth_->width;
    // Nothing there beside the raster's border.
    if (px < 1 || py < 1 || px >= w - 1 || py >= depth_->height - 1) return true;
    const float needed = p.z - tolerance;  // visible where some neighbour's depth reaches this
    if (needed <= 0.0f) return true;
    const float* centre = depth_->depth.data() + std::size_t(py) * w + px;
    if (!depth_->part.empty() && part != kAnyPart) {
      const std::uint32_t* parts = depth_->part.data() + std::size_t(py) * w + px;
      float reach = -std::numeric_limits<float>::infinity();
      for (const int row : {-w, 0, w})
        for (const int col : {-1, 0, 1})
          reach = std::max(reach, centre[row + col] + (parts[row + col] == part + 1 ? tolerance : 0.0f));
      return reach >= p.z;
    }
    // The farthest of the nine, without branches: which of them reaches is as good as random, and
    // mispredicted early exits cost more than the reads.
    float farthest = centre[-w - 1];
    for (const float* row : {centre - w, centre, centre + w})
      farthest = std::max({farthest, row[-1], row[0], row[1]});
    return farthest >= needed;
  }

 private:
  const StrokeCamera& c_;
  const DepthRaster* depth_;
  float tolerance_;
  std::vector<float> part_tolerance_;  ///< per part, for a figure of several
  const std::vector<std::uint32_t>* raster_parts_ = nullptr;
  bool orthographic_ = false;
};

/// Projects `m`, splits it where its visibility changes and appends the pieces that are kept (visible, or
/// hidden with settings.keep_hidden, and long enough) to `out`, counting them in `stats`. With `any_part`
/// its visibility holds against the pixels of every part alike (a curve where two parts cross).
void emit(MeshStroke& m, const Projector& proj, const StrokeSettings& settings, std::vector<Stroke>& out,
          StrokeStats* stats, bool any_part = false);

// Builds (make(i, m) fills chain i's MeshStroke, or returns false to skip it) n chains of `kind` in
// parallel and appends those made to `chains` in chain order, counting them in `stats`.
template <class Make>
void collect_chains(std::size_t n, StrokeKind kind, std::vector<MeshStroke>& chains, StrokeStats* stats,
                    Make&& make) {
  std::vector<MeshStroke> made(n, MeshStroke{kind, false, 0, {}, {}, {}, {}});
  std::vector<std::uint8_t> kept(n, 0);
  parallel_for(std::size_t{0}, n, [&](std::size_t i) { kept[i] = make(i, made[i]) ? 1 : 0; });
  for (std::size_t i = 0; i < n; ++i) {
    if (!kept[i]) continue;
    chains.push_back(std::move(made[i]));
    if (stats) ++stats->chains[static_cast<std::size_t>(kind)];
  }
}

/// Emits every one of `chains` (emptied as it goes) in parallel, appending their strokes to `out` in chain
/// order and adding their counts to `stats`.
void emit_all(std::vector<MeshStroke>& chains, const Projector& proj, const StrokeSettings& settings,
              std::vector<Stroke>& out, StrokeStats* stats, bool any_part = false);

}  // namespace airbrush::detail
