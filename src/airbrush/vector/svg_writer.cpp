#include "airbrush/vector/svg_writer.h"

#include <cctype>
#include <charconv>
#include <cmath>

#include "airbrush/image/color.h"
#include "airbrush/image/image_io.h"

namespace airbrush {
namespace {

// Base64 for the embedded PNG: a dozen lines, where a library (OpenSSL, GLib) would be a dependency for
// this alone.
void append_base64(std::string& out, const std::string& bytes) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t n = bytes.size();
  out.reserve(out.size() + (n + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < n; i += 3) {
    const unsigned v = b[i] << 16 | b[i + 1] << 8 | b[i + 2];
    out += {kDigits[v >> 18], kDigits[(v >> 12) & 63], kDigits[(v >> 6) & 63], kDigits[v & 63]};
  }
  if (i + 1 == n) {
    const unsigned v = b[i] << 16;
    out += {kDigits[v >> 18], kDigits[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == n) {
    const unsigned v = b[i] << 16 | b[i + 1] << 8;
    out += {kDigits[v >> 18], kDigits[(v >> 12) & 63], kDigits[(v >> 6) & 63], '='};
  }
}

// A number to 1/100, without trailing zeros.
void append_number(std::string& out, float v) {
  char buf[32];
  const long long hundredths = std::llround(static_cast<double>(v) * 100.0);
  const long long whole = hundredths / 100, frac = std::llabs(hundredths % 100);
  char* p = buf;
  if (hundredths < 0 && whole == 0) *p++ = '-';
  p = std::to_chars(p, buf + sizeof buf, whole).ptr;
  if (frac) {
    *p++ = '.';
    *p++ = static_cast<char>('0' + frac / 10);
    if (frac % 10) *p++ = static_cast<char>('0' + frac % 10);
  }
  out.append(buf, p);
}

// `text` as an XML attribute value.
std::string xml_escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += (static_cast<unsigned char>(c) < 0x20) ? ' ' : c;
    }
  }
  return out;
}

// `text` as the tail of an XML id: letters, digits, '-' and '_'; anything else a '-'.
std::string id_safe(const std::string& text) {
  std::string out;
  for (const char c : text) out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '-';
  return out;
}

void append_path_data(std::string& out, const VectorPath& path) {
  out += " d=\"";
  std::size_t ring = 0, ring_start = 0;  // the ring being written, and where it starts
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    if (ring < path.ring_starts.size() && i == path.ring_starts[ring]) {
      out += "Z";
      ++ring, ring_start = i;
    }
    out += i == ring_start ? 'M' : (i == ring_start + 1 ? 'L' : ' ');
    append_number(out, path.points[i].x);
    out += ' ';
    append_number(out, path.points[i].y);
  }
  if (path.closed) out += 'Z';
  out += '"';
}

// The paths of `layer`, each on a line.
void append_paths(std::string& out, const VectorLayer& layer) {
  for (const VectorPath& p : layer.paths) {
    if (p.points.size() < 2) continue;
    out += "<path";
    if (p.width > 0.0f) {
      out += " stroke=\"" + to_hex_color(p.color) + "\" stroke-width=\"";
      append_number(out, p.width);
      out += "\" stroke-opacity=\"";
    } else {
      out += " fill=\"" + to_hex_color(p.color) + "\"";
      if (p.edge) out += " stroke=\"" + to_hex_color(p.color) + "\"";
      out += " fill-opacity=\"";
    }
    append_number(out, p.opacity);
    out += '"';
    append_path_data(out, p);
    out += "/>\n";
  }
}

// The fill or tone layer, under the strokes; softened by a blur that keeps to the figure: the bands
// blurred, over the sharp bands (so that the figure's edge, where the blur is partly transparent, does not
// fade), then cut to the figure's own coverage.
void append_regions(std::string& out, const VectorLayer& layer, const std::string& w, const std::string& h) {
  std::string edge;
  append_number(edge, kRegionEdgeWidth);
  out += "<defs>\n";
  if (layer.clip) {
    out += "<clipPath id=\"figure-outline\"><path";
    append_path_data(out, *layer.clip);
    out += "/></clipPath>\n";
  }
  if (layer.soften > 0.0f) {
    out += "<filter id=\"soften\" filterUnits=\"userSpaceOnUse\" x=\"0\" y=\"0\" width=\"" + w +
           "\" height=\"" + h + "\">\n<feGaussianBlur in=\"SourceGraphic\" stdDeviation=\"";
    append_number(out, layer.soften);
    out +=
        "\" result=\"blurred\"/>\n<feMerge result=\"merged\"><feMergeNode in=\"SourceGraphic\"/>"
        "<feMergeNode in=\"blurred\"/></feMerge>\n"
        "<feComposite in=\"merged\" in2=\"SourceAlpha\" operator=\"in\"/>\n</filter>\n";
  }
  out += "</defs>\n";
  out += "<g inkscape:groupmode=\"layer\" id=\"layer0-" + layer.name + "\" inkscape:label=\"" + layer.label +
         "\" stroke-width=\"" + edge + "\" stroke-linejoin=\"round\"";
  if (layer.soften > 0.0f) out += " filter=\"url(#soften)\"";
  if (layer.clip) out += " clip-path=\"url(#figure-outline)\"";
  out += ">\n";
  append_paths(out, layer);
  out += "</g>\n";
}

}  // namespace

std::string svg_text(const VectorDrawing& d) {
  std::string out;
  std::string w, h;
  append_number(w, static_cast<float>(d.width));
  append_number(h, static_cast<float>(d.height));
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n";
  out += "<!-- Drawn by airbrush: one layer per line kind, in drawing order; 1 unit = 1 pixel. -->\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\"\n";
  out += "     xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\"\n";
  out +=
      "     version=\"1.1\" width=\"" + w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h + "\">\n";
  if (d.shading) {
    out += "<g inkscape:groupmode=\"layer\" id=\"layer0-shading\" inkscape:label=\"0 shading\">\n";
    out += "<image x=\"0\" y=\"0\" width=\"" + w + "\" height=\"" + h +
           "\" preserveAspectRatio=\"none\" xlink:href=\"data:image/png;base64,";
    append_base64(out, encode_png_srgb(*d.shading, "the embedded shading"));
    out += "\"/>\n</g>\n";
  }
  if (d.background)
    out += "<rect id=\"background\" x=\"0\" y=\"0\" width=\"" + w + "\" height=\"" + h + "\" fill=\"" +
           to_hex_color(*d.background) + "\"/>\n";
  if (d.regions) append_regions(out, *d.regions, w, h);
  std::size_t part_number = 0;
  for (std::size_t l = 0; l < d.layers.size(); ++l) {
    const VectorLayer& layer = d.layers[l];
    // A figure of several parts: each part's kind layers inside a layer of the part, so that an illustrator
    // can hide the clothes.
    if (!layer.part.empty() && (l == 0 || d.layers[l - 1].part != layer.part))
      out += "<g inkscape:groupmode=\"layer\" id=\"part" + std::to_string(++part_number) + "-" +
             id_safe(layer.part) + "\" inkscape:label=\"" + xml_escaped(layer.part) + "\">\n";
    out += "<g inkscape:groupmode=\"layer\" id=\"layer" + std::to_string(l + 1) + "-" + layer.name +
           "\" inkscape:label=\"" + layer.label + "\"";
    const bool stroked = !layer.paths.empty() && layer.paths.front().width > 0.0f;
    if (stroked || layer.dashed) out += " fill=\"none\" stroke-linecap=\"round\" stroke-linejoin=\"round\"";
    if (layer.dashed) out += " stroke-dasharray=\"4 3\"";
    out += ">\n";
    append_paths(out, layer);
    out += "</g>\n";
    if (!layer.part.empty() && (l + 1 == d.layers.size() || d.layers[l + 1].part != layer.part))
      out += "</g>\n";
  }
  out += "</svg>\n";
  return out;
}

}  // namespace airbrush
