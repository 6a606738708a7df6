// The painting open in the studio: what the capture editor picks triangles on and the image source's disk
// editor shows, with its preview texture.
#pragma once

#include <string>

#include "airbrush/image/image.h"
#include "airbrush/shading/region_placement.h"
#include "preview_texture.h"

namespace airbrush::studio {

struct Painting {
  Image art;                 ///< empty: none open
  std::string path;          ///< where it was opened from
  LightnessRange lightness;  ///< of art, for placing new capture triangles
  PreviewTexture texture;

  /// Opens the painting at `path` in place of this one. Throws Error (this one then stays).
  void open(const std::string& path);
  bool empty() const { return art.empty(); }
};

}  // namespace airbrush::studio
