#include "preview_texture.h"

#include <epoxy/gl.h>

#include <vector>

#include "airbrush/image/srgb8.h"

namespace airbrush::studio {

PreviewTexture::~PreviewTexture() {
  if (id_) glDeleteTextures(1, &id_);
}

void PreviewTexture::upload(const Image& image) {
  std::vector<std::uint8_t> px(image.pixels.size() * 4);
  pack_srgb8(image, px.data());
  if (!id_) glGenTextures(1, &id_);
  glBindTexture(GL_TEXTURE_2D, id_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               px.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
}

}  // namespace airbrush::studio
