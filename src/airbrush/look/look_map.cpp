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

SphereMap build_map(const Look& look, std::optional<glm::vec3> light) {
  SphereMap map;
  // The one key light: the palette's shading and highlight and the rim's warm side, for every source.
  const glm::vec3 key = glm::normalize(light.value_or(look.light));
  switch (look.source) {
    case ShadingSource::palette:
      map = from_palette(look.palette, key, look.map_size, look.parameterization, "look palette");
      break;
    case ShadingSource::image: {
      const Image painting = read_image(look.image_path);
      map =
          from_lit_sphere(painting, look.image_circle, look.map_size, look.parameterization, look.image_path);
      break;
    }
    case ShadingSource::regions: {
      const RegionsSpec spec = load_regions_spec(look.regions_path);
      const Image art = read_image(spec.art_path);
      map = from_regions(art, spec.regions, look.map_size, look.parameterization);
      break;
    }
  }
  apply_post(map, look.post, key);
  return map;
}

}  // namespace airbrush
