// SphereMap: a lit-sphere (matcap) image together with its parameterization.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "airbrush/image/image.h"
#include "airbrush/shading/parameterization.h"

namespace airbrush {

/// How a map's layers make a color (see map_color.h): one image; a diffuse and a specular layer (Blender's
/// two-layer matcaps: diffuse * color + specular); or Polyscope's four tintable images (r*R + g*G + b*B +
/// (1 - r - g - b)*K for a color (r, g, b)).
enum class MapLayers { one, diffuse_specular, rgbk };

struct SphereMap {
  /// Square, linear RGBA. Alpha is 1 inside the disk and 0 outside; the color outside the disk repeats the
  /// nearest rim color, so bilinear lookups near the rim never pick up the outside. Of a two-layer map the
  /// diffuse layer; of an RGBK map the K layer.
  Image image;
  Parameterization parameterization = Parameterization::orthographic;
  /// The other layers, of the same size: none; {specular}; or {R, G, B} of an RGBK map.
  std::vector<Image> extra_layers;

  int size() const { return image.width; }
  MapLayers layers() const {
    return extra_layers.empty()       ? MapLayers::one
           : extra_layers.size() == 1 ? MapLayers::diffuse_specular
                                      : MapLayers::rgbk;
  }
  /// Layer i: 0 is `image`, then the extra layers in order.
  const Image& layer(std::size_t i) const { return i == 0 ? image : extra_layers[i - 1]; }
  Image& layer(std::size_t i) { return i == 0 ? image : extra_layers[i - 1]; }
  std::size_t layer_count() const { return 1 + extra_layers.size(); }
  /// The first layer's color for a unit eye-space normal (bilinear).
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

/// Sets alpha to the disk's coverage of each texel and repeats the nearest rim color outside the disk, in
/// every layer.
void finish_disk(SphereMap& map);

/// The same shading (every layer) in another parameterization and size.
SphereMap resample(const SphereMap& map, Parameterization to, int size);

}  // namespace airbrush
