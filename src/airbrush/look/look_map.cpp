#include "airbrush/look/look_map.h"

#include <glm/geometric.hpp>

#include "airbrush/image/image_io.h"
#include "airbrush/shading/regions_builder.h"

namespace airbrush {

Look map_inputs(const Look& look) {
  Look inputs = look;
  static_cast<DrawStyle&>(inputs) = DrawStyle{};
  return inputs;
}

namespace {

// The map a look's image or regions source makes; an error reading a file says which look and key named it.
SphereMap map_from_files(const Look& look) try {
  if (look.source == ShadingSource::image) {
    const Image painting = read_image(look.image_path);
    return from_lit_sphere(painting, look.image_circle, look.map_size, look.parameterization,
                           look.image_path);
  }
  const RegionsSpec spec = load_regions_spec(look.regions_path);
  const Image art = read_image(spec.art_path);
  return from_regions(art, spec.regions, look.map_size, look.parameterization);
} catch (const Error& e) {
  if (look.map_file_named_in.where.empty()) throw;
  throw e.within(look.map_file_named_in.where);
}

}  // namespace

SphereMap build_map(const Look& look, std::optional<glm::vec3> light) {
  SphereMap map;
  // The one key light: the palette's shading and highlight and the rim's warm side, for every source.
  const glm::vec3 key = glm::normalize(light.value_or(look.light));
  switch (look.source) {
    case ShadingSource::palette:
      map = from_palette(look.palette, key, look.map_size, look.parameterization, "look palette");
      break;
    case ShadingSource::image:
    case ShadingSource::regions:
      map = map_from_files(look);
      break;
  }
  apply_post(map, look.post, key);
  return map;
}

}  // namespace airbrush
