// render_vector: a rendered frame as a vector drawing. The renderer shades the surface and finds the
// view's strokes; the strokes become the drawing's paths, the shaded picture (without lines) its bottom
// layer, so that the drawing alone reproduces the render.
#pragma once

#include "airbrush/render/renderer.h"
#include "airbrush/vector/vector_drawing.h"

namespace airbrush {

/// Renders `frame` with the strokes method (whatever frame.method says) and returns its drawing: the
/// visible strokes (and the hidden parts with options.hidden) styled by the renderer's look, over the
/// shaded picture when `embed_shading` (and with frame.lines false, the picture alone).
VectorDrawing render_vector_drawing(Renderer& renderer, FrameSettings frame, const VectorOptions& options,
                                    bool embed_shading);

}  // namespace airbrush
