// pdf_writer: a vector drawing as a one-page PDF, through cairo. The page is the drawing's size in points
// (one pixel, one point); the picture underneath, then the layers' paths in order. PDF has no layers here
// (cairo writes no optional content groups); each layer's paths stay together in drawing order.
#pragma once

#include <string>

#include "airbrush/vector/vector_drawing.h"

namespace airbrush {

/// The bytes of the PDF of `drawing`. Throws Error(where, reason) should cairo fail.
std::string pdf_bytes(const VectorDrawing& drawing, const std::string& where);

}  // namespace airbrush
