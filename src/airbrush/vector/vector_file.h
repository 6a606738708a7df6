// vector_file: writing a vector drawing to a file by its extension, .svg or .pdf.
#pragma once

#include <string>

#include "airbrush/vector/vector_drawing.h"

namespace airbrush {

/// Whether `path` ends in a vector format airbrush writes: .svg or .pdf (any case).
bool is_vector_path(const std::string& path);

/// Throws Error::in_field naming the option of `options` that the file at `path` cannot hold: a blur
/// (vector_soften) is an SVG filter, which PDF has not.
void check_vector_file_options(const VectorOptions& options, const std::string& path);

/// Writes `drawing` to `path` as SVG or PDF by its extension, atomically (the old file stays whole until
/// the new one is complete). Throws Error(path, reason) for another extension or a folder not writable.
void write_vector_file(const VectorDrawing& drawing, const std::string& path);

}  // namespace airbrush
