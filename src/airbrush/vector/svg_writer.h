// svg_writer: a vector drawing as SVG 1.1 text with Inkscape layers (inkscape:groupmode="layer"), the
// shaded picture, if any, in a layer "0 shading" as an embedded PNG, then one layer per line kind.
#pragma once

#include <string>

#include "airbrush/vector/vector_drawing.h"

namespace airbrush {

/// The SVG document of `drawing`: a viewBox of its size in pixels, coordinates to 1/100 px, colors in sRGB.
std::string svg_text(const VectorDrawing& drawing);

}  // namespace airbrush
