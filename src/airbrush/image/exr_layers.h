// Multilayer OpenEXR: images stored as named layers of one file (channels "diffuse.R", "specular.G", ...),
// as Blender's two-layer matcaps are.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "airbrush/image/image.h"

namespace airbrush {

/// One named layer of an EXR file.
struct ExrLayer {
  std::string name;  ///< "" for a file's unprefixed R, G, B(, A) channels
  Image image;       ///< linear RGBA; a missing alpha is 1, a missing color channel 0
};

/// Every layer of an OpenEXR file: channels grouped by the name before their last dot ("ViewLayer.diffuse.R"
/// is channel R of layer "ViewLayer.diffuse"), in the file's (sorted) channel order; layers with none of R,
/// G, B and A are left out. Sizes are checked as read_image checks them. Throws Error naming `path`.
std::vector<ExrLayer> read_exr_layers(const std::string& path, long long max_pixels);

/// The layer whose name is `pass` or ends in "." + pass (case-insensitive), or nullptr.
const ExrLayer* find_exr_layer(const std::vector<ExrLayer>& layers, const std::string& pass);

/// Writes the layers, of one size, as a half-float multilayer EXR (channels NAME.R, NAME.G, NAME.B, NAME.A),
/// atomically.
void write_exr_layers(const std::vector<std::pair<std::string, const Image*>>& layers,
                      const std::string& path);

}  // namespace airbrush
