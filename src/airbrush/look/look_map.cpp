#include "airbrush/look/look_map.h"

#include <glm/geometric.hpp>

#include "airbrush/image/image_io.h"
#include "airbrush/shading/map_file.h"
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
    PaintedLayers painted = look.image_rgbk ? read_rgbk(look.image_path) : read_painting(look.image_path);
    if (!look.image_specular_path.empty()) {
      if (painted.layers != MapLayers::one)
        throw Error(look.image_specular_path, "the painting has layers of its own; a second is one too many");
      painted.images.push_back(read_image(look.image_specular_path));
      if (painted.images[1].width != painted.images[0].width ||
          painted.images[1].height != painted.images[0].height)
        throw Error(look.image_specular_path, "the specular painting must have the painting's size");
      painted.layers = MapLayers::diffuse_specular;
    }
    return from_painted_layers(painted, look.image_circle, look.map_size, look.parameterization,
                               look.image_path);
  }
  const RegionsSpec spec = load_regions_spec(look.regions_path);
  const Image art = read_image(spec.art_path);
  SphereMap map = from_regions(art, spec.regions, look.map_size, look.parameterization);
  if (!spec.specular_art_path.empty()) {
    const Image specular = read_image(spec.specular_art_path);
    if (specular.width != art.width || specular.height != art.height)
      throw Error(spec.specular_art_path, "the specular artwork must have the artwork's size");
    map.extra_layers.push_back(
        from_regions(specular, spec.regions, look.map_size, look.parameterization).image);
  }
  return map;
} catch (const Error& e) {
  if (look.map_file_named_in.where.empty()) throw;
  throw e.within(look.map_file_named_in.where);
}

}  // namespace

SphereMap build_map(const Look& look, std::optional<glm::vec3> light) {
  SphereMap map = build_map_layers(look, light);
  // A color of the look's own is applied now; the mesh's own colors, per pixel, by the renderer.
  return look.color.per_pixel() ? map : colored_map(map, look.color);
}

SphereMap build_map_layers(const Look& look, std::optional<glm::vec3> light) {
  SphereMap map;
  // The one key light: the palette's shading and highlight and the rim's warm side, for every source.
  const glm::vec3 key = glm::normalize(light.value_or(look.light));
  switch (look.source) {
    case ShadingSource::palette:
      // With a color, the highlight is a layer of its own, so that it keeps its color.
      map = from_palette(look.palette, key, look.map_size, look.parameterization, "look palette",
                         look.color.source == SurfaceColor::Source::none || !look.palette.highlight
                             ? MapLayers::one
                             : MapLayers::diffuse_specular);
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
