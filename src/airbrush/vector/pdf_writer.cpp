#include "airbrush/vector/pdf_writer.h"

#include <cairo-pdf.h>
#include <cairo.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <memory>
#include <optional>

#include "airbrush/core/error.h"
#include "airbrush/image/color.h"

namespace airbrush {
namespace {

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using Context = std::unique_ptr<cairo_t, ContextDeleter>;

// The picture as a cairo image: premultiplied sRGB in native-endian ARGB words.
Surface image_surface(const Image& image) {
  Surface s(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, image.width, image.height));
  if (cairo_surface_status(s.get()) != CAIRO_STATUS_SUCCESS) return s;
  cairo_surface_flush(s.get());
  unsigned char* data = cairo_image_surface_get_data(s.get());
  const int stride = cairo_image_surface_get_stride(s.get());
  for (int y = 0; y < image.height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + std::size_t(y) * stride);
    for (int x = 0; x < image.width; ++x) {
      const glm::vec4& c = image.pixels[std::size_t(y) * image.width + x];
      const float a = std::clamp(c.w, 0.0f, 1.0f);
      auto channel = [&](float v) { return static_cast<std::uint32_t>(std::lround(linear_to_srgb8(v) * a)); };
      row[x] = static_cast<std::uint32_t>(std::lround(a * 255.0f)) << 24 | channel(c.x) << 16 |
               channel(c.y) << 8 | channel(c.z);
    }
  }
  cairo_surface_mark_dirty(s.get());
  return s;
}

void trace(cairo_t* cr, const VectorPath& p) {
  cairo_new_path(cr);
  std::size_t ring = 0;
  cairo_move_to(cr, p.points.front().x, p.points.front().y);
  for (std::size_t i = 1; i < p.points.size(); ++i) {
    if (ring < p.ring_starts.size() && i == p.ring_starts[ring]) {
      cairo_close_path(cr);
      cairo_move_to(cr, p.points[i].x, p.points[i].y);
      ++ring;
      continue;
    }
    cairo_line_to(cr, p.points[i].x, p.points[i].y);
  }
  if (p.closed) cairo_close_path(cr);
}

// The paths of a layer, dashed or not.
void draw_paths(cairo_t* cr, const VectorLayer& layer) {
  const double dashes[] = {4.0, 3.0};
  cairo_set_dash(cr, dashes, layer.dashed ? 2 : 0, 0.0);
  for (const VectorPath& p : layer.paths) {
    if (p.points.size() < 2) continue;
    const glm::vec3 c = linear_to_srgb(glm::clamp(p.color, 0.0f, 1.0f));
    cairo_set_source_rgba(cr, c.x, c.y, c.z, p.opacity);
    trace(cr, p);
    if (p.width > 0.0f) {
      cairo_set_line_width(cr, p.width);
      cairo_stroke(cr);
    } else if (p.edge) {
      cairo_fill_preserve(cr);
      cairo_set_line_width(cr, kRegionEdgeWidth);
      cairo_stroke(cr);
    } else {
      cairo_fill(cr);
    }
  }
}

// SOURCE_DATE_EPOCH as cairo's ISO 8601 date ("2026-12-20T23:29:00Z", which cairo 1.16 writes as the PDF
// date "(20261220232900Z)"), or nothing where it is unset.
std::optional<std::string> source_date() {
  const char* text = std::getenv("SOURCE_DATE_EPOCH");
  if (!text) return std::nullopt;
  std::int64_t seconds = -1;
  const char* end = text + std::strlen(text);
  const auto [at, error] = std::from_chars(text, end, seconds);
  // Up to the year 9999, which a PDF date can hold.
  if (error != std::errc() || at != end || at == text || seconds < 0 || seconds > 253402300799LL)
    throw Error("SOURCE_DATE_EPOCH",
                "expected whole seconds since 1970 (UTC), not '" + std::string(text).substr(0, 40) + "'");
  const std::time_t t = static_cast<std::time_t>(seconds);
  std::tm utc{};
  gmtime_r(&t, &utc);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return std::string(date);
}

}  // namespace

std::string pdf_bytes(const VectorDrawing& d, const std::string& where) {
  const std::optional<std::string> date = source_date();
  std::string out;
  {
    Surface pdf(cairo_pdf_surface_create_for_stream(
        [](void* closure, const unsigned char* data, unsigned int length) {
          static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
          return CAIRO_STATUS_SUCCESS;
        },
        &out, d.width, d.height));
    cairo_pdf_surface_set_metadata(pdf.get(), CAIRO_PDF_METADATA_CREATOR, "airbrush");
    if (date) cairo_pdf_surface_set_metadata(pdf.get(), CAIRO_PDF_METADATA_CREATE_DATE, date->c_str());
    Context cr(cairo_create(pdf.get()));
    if (d.shading) {
      Surface picture = image_surface(*d.shading);
      if (cairo_surface_status(picture.get()) != CAIRO_STATUS_SUCCESS)
        throw Error(where, "cannot make the shading image for the PDF", Error::Kind::internal);
      cairo_save(cr.get());
      cairo_scale(cr.get(), static_cast<double>(d.width) / d.shading->width,
                  static_cast<double>(d.height) / d.shading->height);
      cairo_set_source_surface(cr.get(), picture.get(), 0.0, 0.0);
      cairo_paint(cr.get());
      cairo_restore(cr.get());
    }
    cairo_set_line_cap(cr.get(), CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(cr.get(), CAIRO_LINE_JOIN_ROUND);
    if (d.background) {
      const glm::vec3 c = linear_to_srgb(glm::clamp(*d.background, 0.0f, 1.0f));
      cairo_set_source_rgb(cr.get(), c.x, c.y, c.z);
      cairo_paint(cr.get());
    }
    if (d.regions) {
      cairo_save(cr.get());
      if (d.regions->clip) {
        trace(cr.get(), *d.regions->clip);
        cairo_clip(cr.get());
      }
      draw_paths(cr.get(), *d.regions);
      cairo_restore(cr.get());
    }
    for (const VectorLayer& layer : d.layers) draw_paths(cr.get(), layer);
    cr.reset();
    cairo_surface_finish(pdf.get());
    if (cairo_surface_status(pdf.get()) != CAIRO_STATUS_SUCCESS)
      throw Error(where,
                  std::string("cannot write the PDF (") +
                      cairo_status_to_string(cairo_surface_status(pdf.get())) + ")",
                  Error::Kind::cannot_write);
  }
  return out;
}

}  // namespace airbrush
