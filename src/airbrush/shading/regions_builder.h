// RegionsBuilder: builds a lit-sphere map from regions of an artwork (see regions.h for the spec): every art
// pixel inside a source triangle is splatted onto its spherical triangle, overlaps blend by weight, and
// push-pull fills the rest of the disk.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "airbrush/image/image.h"
#include "airbrush/image/push_pull.h"
#include "airbrush/shading/regions.h"
#include "airbrush/shading/sphere_map.h"

namespace airbrush {

/// Keeps its buffers between builds, so that rebuilding a map of one size while the user drags a triangle
/// allocates nothing. Not thread-safe: one builder per thread that builds.
class RegionsBuilder {
 public:
  /// Builds the map of `regions` over `art` into `out` (size x size, parameterization p), reusing out's
  /// pixels when it has that size already. Deterministic: the same on any number of threads.
  void build(const Image& art, const std::vector<Region>& regions, int size, Parameterization p,
             SphereMap& out);

 private:
  // A region's source triangle set up for stepping barycentric coordinates along rows (they are affine in the
  // pixel position, so each pixel to the right adds `dwdx`), and its target normals in correspondence order.
  struct Setup {
    glm::vec2 a, b, c;
    float inv_area = 0.0f;
    glm::vec3 dwdx{0.0f};
    std::array<glm::vec3, 3> target;
    bool spherical = true;

    explicit Setup(const Region& r)
        : a(r.source[0]),
          b(r.source[1]),
          c(r.source[2]),
          target{r.target[r.target_of(0)], r.target[r.target_of(1)], r.target[r.target_of(2)]},
          spherical(r.mapping == RegionMapping::spherical) {
      const float area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
      if (std::abs(area) < 1e-6f) return;
      inv_area = 1.0f / area;
      dwdx = glm::vec3(b.y - c.y, c.y - a.y, a.y - b.y) * inv_area;
    }
    bool degenerate() const { return inv_area == 0.0f; }
    /// The barycentric coordinates of pixel (x, y)'s centre.
    glm::vec3 at(int x, int y) const {
      const glm::vec2 q(x + 0.5f, y + 0.5f);
      glm::vec3 w(((b.x - q.x) * (c.y - q.y) - (b.y - q.y) * (c.x - q.x)) * inv_area,
                  ((c.x - q.x) * (a.y - q.y) - (c.y - q.y) * (a.x - q.x)) * inv_area, 0.0f);
      w.z = 1.0f - w.x - w.y;
      return w;
    }
  };
  /// One row of art pixels inside a region's source triangle (a conservative span: pixels that turn out to
  /// be outside yield no sample).
  struct Span {
    std::size_t region;
    int y, x0, x1;
    std::size_t first;  ///< index of the span's first sample among all samples
  };
  /// Where one art pixel lands on the map, in map pixel coordinates (centres at +0.5), with its color.
  struct Sample {
    float x, y;
    glm::vec3 color;
  };
  void compute_spans(const Image& art);
  /// Writes a span's samples to out[0 .. x1 - x0].
  void compute_samples(const Image& art, const Span& span, int size, Parameterization p, Sample* out) const;
  /// Splits the map rows into `bands` bands holding about equal numbers of the first `count` samples.
  void balance_bands(std::size_t count, int size, int bands);
  /// Splats the first `count` samples into the grid, rows row_lo .. row_hi - 1 only.
  void splat_band(std::size_t count, int row_lo, int row_hi);

  std::vector<Setup> setups_;
  std::vector<Span> spans_;
  std::vector<Sample> samples_;
  std::vector<std::size_t> row_counts_;  ///< samples per map row, for balancing the splat's bands
  std::vector<int> band_starts_;         ///< first map row of each band, then the size
  SampleGrid grid_;
  PushPull push_pull_;
};

/// One-shot build (see RegionsBuilder::build).
SphereMap from_regions(const Image& art, const std::vector<Region>& regions, int size, Parameterization p);

}  // namespace airbrush
