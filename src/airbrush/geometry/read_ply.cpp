// PLY reader (ASCII, binary little- and big-endian).
//
// Written here rather than taken from assimp because assimp 5.2 aborts the process (ai_assert) on a truncated
// binary PLY and cannot report which element was short; no PLY library is packaged in Debian 12.
#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>
#include <vector>

#include "airbrush/core/error.h"
#include "airbrush/core/limits.h"
#include "airbrush/geometry/internal/mesh_readers.h"
#include "airbrush/geometry/internal/text_scanner.h"

namespace airbrush::detail {
namespace {

enum class Scalar { i8, u8, i16, u16, i32, u32, f32, f64 };

std::optional<Scalar> parse_scalar(std::string_view name) {
  if (name == "char" || name == "int8") return Scalar::i8;
  if (name == "uchar" || name == "uint8") return Scalar::u8;
  if (name == "short" || name == "int16") return Scalar::i16;
  if (name == "ushort" || name == "uint16") return Scalar::u16;
  if (name == "int" || name == "int32") return Scalar::i32;
  if (name == "uint" || name == "uint32") return Scalar::u32;
  if (name == "float" || name == "float32") return Scalar::f32;
  if (name == "double" || name == "float64") return Scalar::f64;
  return std::nullopt;
}

std::size_t scalar_size(Scalar s) {
  switch (s) {
    case Scalar::i8:
    case Scalar::u8:
      return 1;
    case Scalar::i16:
    case Scalar::u16:
      return 2;
    case Scalar::i32:
    case Scalar::u32:
    case Scalar::f32:
      return 4;
    case Scalar::f64:
      return 8;
  }
  return 0;
}

struct Property {
  std::string name;
  Scalar type = Scalar::f32;
  bool is_list = false;
  Scalar count_type = Scalar::u8;
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
};

enum class Format { ascii, binary_le, binary_be };

// Reads values one at a time from the body, ASCII or binary.
class BodyReader {
 public:
  BodyReader(std::string_view body, Format format, const std::string& where)
      : body_(body), format_(format), text_(body, where), where_(where) {}

  double read(Scalar type, const char* what) {
    if (format_ == Format::ascii) return text_.next_number(what);
    const std::size_t n = scalar_size(type);
    if (pos_ + n > body_.size()) throw Error(where_, std::string("file is truncated while reading ") + what);
    unsigned char raw[8];
    std::memcpy(raw, body_.data() + pos_, n);
    pos_ += n;
    const bool swap = (format_ == Format::binary_be) == (std::endian::native == std::endian::little);
    if (swap) std::reverse(raw, raw + n);
    switch (type) {
      case Scalar::i8:
        return static_cast<double>(static_cast<std::int8_t>(raw[0]));
      case Scalar::u8:
        return raw[0];
      case Scalar::i16:
        return load<std::int16_t>(raw);
      case Scalar::u16:
        return load<std::uint16_t>(raw);
      case Scalar::i32:
        return load<std::int32_t>(raw);
      case Scalar::u32:
        return load<std::uint32_t>(raw);
      case Scalar::f32:
        return load<float>(raw);
      case Scalar::f64:
        return load<double>(raw);
    }
    return 0.0;
  }

 private:
  template <class T>
  static double load(const unsigned char* raw) {
    T v;
    std::memcpy(&v, raw, sizeof v);
    return static_cast<double>(v);
  }

  std::string_view body_;
  Format format_;
  TextScanner text_;
  std::string where_;
  std::size_t pos_ = 0;
};

// A PLY header: the body's format, its elements and where the body starts.
struct PlyHeader {
  Format format = Format::ascii;
  std::vector<Element> elements;
  std::size_t body_start = 0;
};

// A property line's type and name ("property float x", "property list uchar int vertex_indices").
Property read_property(TextScanner& header, const std::string& where) {
  Property p;
  auto type = header.next_word().value_or("");
  if (type == "list") {
    p.is_list = true;
    auto ct = parse_scalar(header.next_word().value_or(""));
    auto it = parse_scalar(header.next_word().value_or(""));
    if (!ct || !it) throw Error(where, "bad PLY list property type");
    p.count_type = *ct;
    p.type = *it;
  } else {
    auto t = parse_scalar(type);
    if (!t) throw Error(where, "unknown PLY property type '" + std::string(type) + "'");
    p.type = *t;
  }
  p.name = std::string(header.next_word().value_or(""));
  return p;
}

PlyHeader read_header(std::string_view bytes, const std::string& where) {
  const std::size_t header_end = bytes.find("end_header");
  if (bytes.substr(0, 3) != "ply" || header_end == std::string_view::npos)
    throw Error(where, "not a PLY file (no 'ply' magic or no end_header)");
  PlyHeader h;
  h.body_start = bytes.find('\n', header_end);
  if (h.body_start == std::string_view::npos) throw Error(where, "file is truncated after end_header");
  ++h.body_start;
  TextScanner header(bytes.substr(3, header_end - 3), where);
  bool have_format = false;
  while (auto word = header.next_word()) {
    if (*word == "comment" || *word == "obj_info") {
      header.skip_line();
    } else if (*word == "format") {
      const auto f = header.next_word().value_or("");
      if (f == "ascii")
        h.format = Format::ascii;
      else if (f == "binary_little_endian")
        h.format = Format::binary_le;
      else if (f == "binary_big_endian")
        h.format = Format::binary_be;
      else
        throw Error(where, "unknown PLY format '" + std::string(f) + "'");
      header.skip_line();
      have_format = true;
    } else if (*word == "element") {
      Element e;
      e.name = std::string(header.next_word().value_or(""));
      const double count = header.next_number("element count");
      if (!is_whole_in(count, static_cast<double>(kMaxMeshElements)))
        throw Error(where, "element '" + e.name + "' has an impossible count (a whole number up to " +
                               std::to_string(kMaxMeshElements) + ")");
      e.count = static_cast<std::size_t>(count);
      h.elements.push_back(std::move(e));
    } else if (*word == "property") {
      if (h.elements.empty()) throw Error(where, "PLY property before any element");
      h.elements.back().properties.push_back(read_property(header, where));
    } else {
      throw Error(where, "unexpected PLY header keyword '" + std::string(*word) + "'");
    }
  }
  if (!have_format) throw Error(where, "PLY header has no format line");
  return h;
}

// Refuses counts the body cannot possibly hold, before anything is allocated for them: a binary record takes
// at least the sum of its scalar sizes, an ASCII one at least two bytes a property.
void check_counts_fit(const PlyHeader& h, std::size_t body_size, const std::string& where) {
  std::size_t min_body = 0;
  for (const Element& e : h.elements) {
    std::size_t min_record = 0;
    for (const Property& p : e.properties)
      min_record += h.format == Format::ascii ? 2 : scalar_size(p.is_list ? p.count_type : p.type);
    if (min_record > 0 && e.count > (body_size - std::min(min_body, body_size)) / min_record + 1)
      throw Error(where, "file is truncated: element '" + e.name + "' claims " + std::to_string(e.count) +
                             " records");
    min_body += e.count * min_record;
  }
}

// A list's count, checked to be a whole number up to a million; `error` says which list (made only when the
// count is bad, so that a million faces cost no strings).
template <class ErrorText>
std::size_t list_count(BodyReader& body, const Property& p, const char* what, ErrorText&& error,
                       const std::string& where) {
  const double count = body.read(p.count_type, what);
  if (!is_whole_in(count, 1.0e6)) throw Error(where, error());
  return static_cast<std::size_t>(count);
}

// A PLY color channel as stored (0..255 for integer types, 0..1 for floats; color sRGB-encoded as MeshLab
// and scanners write it) to linear light, alpha as it is.
float ply_color_channel(double value, Scalar type, bool alpha) {
  const double c = type == Scalar::f32 || type == Scalar::f64 ? value : value / 255.0;
  return alpha ? static_cast<float>(std::clamp(c, 0.0, 1.0)) : srgb_channel_to_linear(c);
}

void read_vertices(const Element& e, BodyReader& body, Mesh& mesh, const std::string& where) {
  int ix = -1, iy = -1, iz = -1, icolor[4] = {-1, -1, -1, -1};
  for (int i = 0; i < static_cast<int>(e.properties.size()); ++i) {
    const auto& n = e.properties[i].name;
    if (n == "x") ix = i;
    if (n == "y") iy = i;
    if (n == "z") iz = i;
    if (e.properties[i].is_list) continue;
    if (n == "red" || n == "r") icolor[0] = i;
    if (n == "green" || n == "g") icolor[1] = i;
    if (n == "blue" || n == "b") icolor[2] = i;
    if (n == "alpha" || n == "a") icolor[3] = i;
  }
  if (ix < 0 || iy < 0 || iz < 0) throw Error(where, "PLY vertex element lacks x, y or z");
  mesh.positions.resize(e.count);
  const bool colors = icolor[0] >= 0 && icolor[1] >= 0 && icolor[2] >= 0;
  if (colors) mesh.colors.assign(e.count, glm::vec4(1.0f));
  for (std::size_t v = 0; v < e.count; ++v) {
    float xyz[3] = {0, 0, 0};
    for (int i = 0; i < static_cast<int>(e.properties.size()); ++i) {
      const Property& p = e.properties[i];
      if (p.is_list) {
        const std::size_t n = list_count(
            body, p, "a vertex list", [&] { return "vertex " + std::to_string(v) + " has a bad list count"; },
            where);
        for (std::size_t k = 0; k < n; ++k) body.read(p.type, "a vertex list");
        continue;
      }
      const double value = body.read(p.type, "vertex data");
      if (i == ix) xyz[0] = static_cast<float>(value);
      if (i == iy) xyz[1] = static_cast<float>(value);
      if (i == iz) xyz[2] = static_cast<float>(value);
      for (int k = 0; k < 4 && colors; ++k)
        if (i == icolor[k]) mesh.colors[v][k] = ply_color_channel(value, p.type, k == 3);
    }
    mesh.positions[v] = {xyz[0], xyz[1], xyz[2]};
  }
}

void read_faces(const Element& e, BodyReader& body, Mesh& mesh, const std::string& where) {
  const std::size_t nv = mesh.positions.size();
  mesh.triangles.reserve(e.count);
  std::vector<std::uint32_t> poly;
  for (std::size_t f = 0; f < e.count; ++f) {
    for (const Property& p : e.properties) {
      if (!p.is_list) {
        body.read(p.type, "face data");
        continue;
      }
      const std::size_t n = list_count(
          body, p, "a face", [&] { return "face " + std::to_string(f) + " has a bad vertex count"; }, where);
      const bool is_index = p.name == "vertex_indices" || p.name == "vertex_index";
      poly.clear();
      for (std::size_t k = 0; k < n; ++k) {
        const double idx = body.read(p.type, "a face");
        if (!is_index) continue;
        if (!is_whole_in(idx, static_cast<double>(nv) - 1))
          throw Error(where, "face " + std::to_string(f) + " has an out-of-range vertex index");
        poly.push_back(static_cast<std::uint32_t>(idx));
      }
      if (!is_index) continue;
      if (poly.size() < 3) {
        ++mesh.skipped_primitives;
        continue;
      }
      for (std::size_t k = 1; k + 1 < poly.size(); ++k)
        mesh.triangles.push_back({poly[0], poly[k], poly[k + 1]});
    }
  }
}

void skip_element(const Element& e, BodyReader& body, const std::string& where) {
  for (std::size_t r = 0; r < e.count; ++r)
    for (const Property& p : e.properties) {
      const std::size_t n = p.is_list
                                ? list_count(
                                      body, p, e.name.c_str(),
                                      [&] { return "element '" + e.name + "' has a bad list count"; }, where)
                                : 1;
      for (std::size_t k = 0; k < n; ++k) body.read(p.type, e.name.c_str());
    }
}

}  // namespace

Mesh read_ply(std::string_view bytes, const std::string& where) {
  const PlyHeader header = read_header(bytes, where);
  check_counts_fit(header, bytes.size() - header.body_start, where);
  Mesh mesh;
  BodyReader body(bytes.substr(header.body_start), header.format, where);
  bool have_vertices = false;
  for (const Element& e : header.elements) {
    if (e.name == "vertex") {
      read_vertices(e, body, mesh, where);
      have_vertices = true;
    } else if (e.name == "face") {
      if (!have_vertices) throw Error(where, "PLY faces come before vertices");
      read_faces(e, body, mesh, where);
    } else {
      skip_element(e, body, where);
    }
  }
  if (!have_vertices) throw Error(where, "PLY file has no vertex element");
  return mesh;
}

}  // namespace airbrush::detail
