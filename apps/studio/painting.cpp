#include "painting.h"

#include "airbrush/image/image_io.h"

namespace airbrush::studio {

void Painting::open(const std::string& path) {
  Image opened = read_image(path);
  lightness = lightness_range(opened);
  art = std::move(opened);
  this->path = path;
  texture.upload(art);
}

}  // namespace airbrush::studio
