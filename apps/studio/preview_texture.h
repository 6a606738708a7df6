// PreviewTexture: an image shown in a panel (the painting, the map), as an OpenGL texture this object owns.
// Made, replaced and deleted in the window's context, which must be current (the studio destroys its
// window last).
#pragma once

#include <cstdint>

#include "airbrush/image/image.h"

namespace airbrush::studio {

class PreviewTexture {
 public:
  PreviewTexture() = default;
  ~PreviewTexture();
  PreviewTexture(const PreviewTexture&) = delete;
  PreviewTexture& operator=(const PreviewTexture&) = delete;

  /// Shows `image` (linear, straight alpha) from now on, sRGB-encoded, its texture made on first use.
  void upload(const Image& image);
  /// The texture's name (0: nothing uploaded yet), as Dear ImGui's Image takes it.
  unsigned int id() const { return id_; }
  void* imgui_id() const { return reinterpret_cast<void*>(static_cast<std::intptr_t>(id_)); }

 private:
  unsigned int id_ = 0;
};

}  // namespace airbrush::studio
