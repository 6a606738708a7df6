#include "map_preview.h"

#include <glm/geometric.hpp>

#include "airbrush/core/error.h"
#include "airbrush/look/look_map.h"
#include "airbrush/shading/lit_sphere.h"
#include "airbrush/shading/post.h"

namespace airbrush::studio {
namespace {

SphereMap neutral_map(Parameterization p) {
  return make_sphere_map(64, p, [](const glm::vec3&) { return glm::vec3(0.5f); });
}

}  // namespace

void MapPreview::update(const Look& look, const std::vector<Region>& regions, const Painting& painting) {
  // Compared field by field, not serialized: this runs every frame.
  const bool capture = look.source == ShadingSource::regions;
  Inputs inputs{map_inputs(look), capture ? regions : std::vector<Region>{}, capture ? painting.path : ""};
  if (made_from_ == inputs) return;
  made_from_ = std::move(inputs);
  try {
    build(look, regions, painting);
  } catch (const Error&) {
    map_ = neutral_map(Parameterization::orthographic);
    ++version_;
    texture_.upload(map_.image);
    throw;
  }
  ++version_;
  texture_.upload(map_.image);
  if (map_.layers() == MapLayers::diffuse_specular) specular_texture_.upload(map_.extra_layers[0]);
}

void MapPreview::build(const Look& look, const std::vector<Region>& regions, const Painting& painting) {
  if (look.source == ShadingSource::image && look.image_path.empty()) {
    map_ = neutral_map(look.parameterization);
  } else if (look.source == ShadingSource::regions) {
    if (painting.empty() || regions.empty()) {
      map_ = neutral_map(look.parameterization);
    } else {
      regions_builder_.build(painting.art, regions, look.map_size, look.parameterization, map_);
      apply_post(map_, look.post, glm::normalize(look.light));
    }
  } else {
    map_ = build_map_layers(look);  // the portraits apply the look's color, the panel shows the layers
  }
}

}  // namespace airbrush::studio
