#include "airbrush/vector/vector_file.h"

#include "airbrush/core/atomic_file.h"
#include "airbrush/core/error.h"
#include "airbrush/core/file_kind.h"
#include "airbrush/vector/pdf_writer.h"
#include "airbrush/vector/svg_writer.h"

namespace airbrush {

bool is_vector_path(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".svg" || ext == ".pdf";
}

void check_vector_file_options(const VectorOptions& options, const std::string& path) {
  if (options.soften_pixels > 0.0f && lower_extension(path) == ".pdf")
    throw Error::in_field("vector_soften", "is an SVG filter, which a PDF cannot hold (write an .svg)");
}

void write_vector_file(const VectorDrawing& drawing, const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".svg") return write_file_atomically(path, svg_text(drawing));
  if (ext == ".pdf") return write_file_atomically(path, pdf_bytes(drawing, path));
  throw Error(path, "unsupported vector format '" + ext + "' (use .svg or .pdf)");
}

}  // namespace airbrush
