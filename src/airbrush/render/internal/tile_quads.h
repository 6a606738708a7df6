// TileQuads: draws rectangles of the frame (ScreenTiles::rectangles) as two triangles each, for a
// full-screen pass (its vertex shader tiles_vs.glsl) that runs where something was drawn and nowhere else.
// Internal to the renderer; needs a current context.
#pragma once

#include <vector>

#include "airbrush/render/internal/gl_program.h"
#include "airbrush/render/internal/screen_tiles.h"

namespace airbrush {

class TileQuads {
 public:
  /// Draws `rectangles` (window pixels x0, y0, x1, y1) of a width x height viewport with the bound program.
  void draw(const std::vector<glm::ivec4>& rectangles, int width, int height);

 private:
  GlVertexArray vao_;
  GlBuffer vertices_;
  std::vector<glm::vec2> corners_;  // scratch, kept between frames
};

}  // namespace airbrush
