#include "airbrush/shading/sphere_map.h"
#include "airbrush/core/parallel.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>

#include <glm/geometric.hpp>

namespace airbrush {
namespace {

std::unique_ptr<DiskLayout> build_layout(int size, Parameterization p) {
  auto d = std::make_unique<DiskLayout>();
  d->size = size;
  d->parameterization = p;
  const float texel = 2.0f / size;
  d->coverage.resize(std::size_t(size) * size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const glm::vec2 disk(2.0f * (x + 0.5f) / size - 1.0f, 1.0f - 2.0f * (y + 0.5f) / size);
      const float r = glm::length(disk);
      const auto i = static_cast<std::uint32_t>(y * size + x);
      // Coverage of the texel by the disk, from its centre's distance to the rim (an antialiased edge).
      d->coverage[i] = std::clamp((1.0f - r) / texel + 0.5f, 0.0f, 1.0f);
      if (r <= 1.0f) {
        d->inside.push_back(i);
        d->normal.push_back(disk_to_normal(p, disk));
        d->solid_angle.push_back(solid_angle_density(p, r) * texel * texel);
      } else {
        // The nearest texel whose centre is inside, along the radius.
        const glm::vec2 rim = disk / r * (1.0f - 0.75f * texel);
        const int rx = std::clamp(static_cast<int>((rim.x + 1.0f) * 0.5f * size), 0, size - 1);
        const int ry = std::clamp(static_cast<int>((1.0f - rim.y) * 0.5f * size), 0, size - 1);
        d->outside.push_back(i);
        d->rim_source.push_back(static_cast<std::uint32_t>(ry * size + rx));
      }
    }
  return d;
}

}  // namespace

const DiskLayout& disk_layout(int size, Parameterization p) {
  static std::mutex mutex;
  static std::map<std::pair<int, Parameterization>, std::unique_ptr<DiskLayout>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[{size, p}];
  if (!slot) slot = build_layout(size, p);
  return *slot;
}

glm::vec3 SphereMap::lookup(const glm::vec3& normal) const {
  return glm::vec3(image.sample_uv(to_uv(parameterization, normal)));
}

SphereMap make_sphere_map(int size, Parameterization p,
                          const std::function<glm::vec3(const glm::vec3&)>& color) {
  SphereMap map{Image(size, size), p};
  const DiskLayout& d = disk_layout(size, p);
  parallel_for(std::size_t{0}, d.inside.size(),
               [&](std::size_t i) { map.image.pixels[d.inside[i]] = glm::vec4(color(d.normal[i]), 1.0f); });
  finish_disk(map);
  return map;
}

void finish_disk(SphereMap& map) {
  const DiskLayout& d = disk_layout(map.size(), map.parameterization);
  for (std::size_t layer = 0; layer < map.layer_count(); ++layer) {
    glm::vec4* px = map.layer(layer).pixels.data();
    // The outside reads only inside texels' colors, which the first loop leaves as they are.
    parallel_for_ranges(std::size_t{0}, d.inside.size(), 1 << 14, [&](std::size_t begin, std::size_t end) {
      for (std::size_t k = begin; k != end; ++k) px[d.inside[k]].w = d.coverage[d.inside[k]];
    });
    parallel_for_ranges(std::size_t{0}, d.outside.size(), 1 << 14, [&](std::size_t begin, std::size_t end) {
      for (std::size_t k = begin; k != end; ++k)
        px[d.outside[k]] = glm::vec4(glm::vec3(px[d.rim_source[k]]), d.coverage[d.outside[k]]);
    });
  }
}

SphereMap resample(const SphereMap& map, Parameterization to, int size) {
  SphereMap out = make_sphere_map(size, to, [&](const glm::vec3& n) { return map.lookup(n); });
  for (const Image& layer : map.extra_layers) {
    const SphereMap from{layer, map.parameterization};
    out.extra_layers.push_back(
        make_sphere_map(size, to, [&](const glm::vec3& n) { return from.lookup(n); }).image);
  }
  return out;
}

}  // namespace airbrush
