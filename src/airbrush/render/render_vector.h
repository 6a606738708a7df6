// render_vector: a rendered frame as a vector drawing. The renderer shades the surface and finds the
// view's strokes; the strokes become the drawing's paths, the shaded picture (without lines) its bottom
// layer, so that the drawing alone reproduces the render.
#pragma once

#include "airbrush/render/renderer.h"
#include "airbrush/vector/vector_drawing.h"

namespace airbrush {

/// Renders `frame` with the strokes method (whatever frame.method says) and returns its drawing: the
/// visible strokes (and the hidden parts with options.hidden) styled by the renderer's look, over the
/// shading as options.shading asks (and with frame.lines false, the shading alone). Fills and tones are
/// found in the rendered picture, split by the view's strokes and the pixels' parts.
VectorDrawing render_vector_drawing(Renderer& renderer, FrameSettings frame, const VectorOptions& options);

}  // namespace airbrush
