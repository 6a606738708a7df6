// SphereMap: a lit-sphere (matcap) image together with its parameterization.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "airbrush/image/image.h"
#include "airbrush/shading/parameterization.h"

namespace airbrush {

struct SphereMap {
  /// Square, linear RGBA. Alpha is 1 inside the disk and 0 outside; the color outside the disk repeats the
  /// nearest rim color, so bilinear lookups near the rim never pick up the outside.
  Image image;
  Parameterization parameterization = Parameterization::orthographic;

  int size() const { return image.width; }
  /// The map's color for a unit eye-space normal (bilinear).
  glm::vec3 lookup(const glm::vec3& normal) const;
};

/// What every map of one size and parameterization shares, computed once and cached: the disk texels with
/// their normals and solid angles, each texel's coverage, and for each outside texel the rim texel whose
/// color it repeats.
struct DiskLayout {
  int size = 0;
  Parameterization parameterization = Parameterization::orthographic;
  std::vector<std::uint32_t> inside;      ///< indices (y * size + x) of texels whose centre is in the disk
  std::vector<glm::vec3> normal;          ///< per inside texel
  std::vector<float> solid_angle;         ///< per inside texel, steradians
  std::vector<float> coverage;            ///< per texel, 0..1
  std::vector<std::uint32_t> outside;     ///< indices of texels whose centre is outside the disk
  std::vector<std::uint32_t> rim_source;  ///< per outside texel: the inside texel it copies
};

/// The layout for `size` and `p`, built on first use (thread-safe) and kept.
const DiskLayout& disk_layout(int size, Parameterization p);

/// Calls fn(x, y, normal) for every texel whose centre lies inside the disk of a size x size map.
template <class Fn>
void for_each_disk_texel(int size, Parameterization p, Fn&& fn) {
  const DiskLayout& d = disk_layout(size, p);
  for (std::size_t i = 0; i < d.inside.size(); ++i)
    fn(int(d.inside[i] % size), int(d.inside[i] / size), d.normal[i]);
}

/// Makes a map of `size` by evaluating `color(normal)` at every disk texel, then fixes alpha and the
/// outside colors (finish_disk). Parallel.
SphereMap make_sphere_map(int size, Parameterization p,
                          const std::function<glm::vec3(const glm::vec3&)>& color);

/// Sets alpha to the disk's coverage of each texel and repeats the nearest rim color outside the disk.
void finish_disk(SphereMap& map);

/// The same shading in another parameterization and size.
SphereMap resample(const SphereMap& map, Parameterization to, int size);

}  // namespace airbrush
