// pdf_writer: a vector drawing as a one-page PDF, through cairo. The page is the drawing's size in points
// (one pixel, one point); the picture underneath, then the layers' paths in order. PDF has no layers here
// (cairo writes no optional content groups); each layer's paths stay together in drawing order.
#pragma once

#include <string>

#include "airbrush/vector/vector_drawing.h"

namespace airbrush {

/// The bytes of the PDF of `drawing`. Its creation date is now, or, where the environment sets
/// SOURCE_DATE_EPOCH (reproducible-builds.org: seconds since 1970, UTC), that time, which makes the same
/// drawing the same bytes. Throws Error(where, reason) should cairo fail, and
/// Error("SOURCE_DATE_EPOCH", reason) where that is not a time.
std::string pdf_bytes(const VectorDrawing& drawing, const std::string& where);

}  // namespace airbrush
