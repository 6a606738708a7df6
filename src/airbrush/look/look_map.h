// build_map: the lit-sphere map a look describes, from its source and post-processing.
#pragma once

#include <optional>
#include <string>

#include <glm/vec3.hpp>

#include "airbrush/look/look.h"
#include "airbrush/shading/sphere_map.h"

namespace airbrush {

/// `look` with everything that does not go into its map (the lines, the image blur, the background) at
/// their defaults: two looks whose map_inputs are equal build the same map, so a caller can tell whether a
/// map must be built again by comparing these, field by field.
Look map_inputs(const Look& look);

/// Builds the look's map: the palette, the lit-sphere image, or the regions spec; then its post-processing;
/// then its color (colored_map): one layer, unless the color is the mesh's own (vertex or texture), which
/// leaves the map's layers for the renderer to color per pixel.
/// The palette's shading and highlight and the rim follow `light` when given, else the look's key light.
/// Reads image and spec files; throws Error naming them on bad input.
SphereMap build_map(const Look& look, std::optional<glm::vec3> light = std::nullopt);
/// The same before its color: the map's layers as made (a palette has two when the look has a color), for
/// callers that show them or apply the color themselves (colored_map).
SphereMap build_map_layers(const Look& look, std::optional<glm::vec3> light = std::nullopt);

}  // namespace airbrush
