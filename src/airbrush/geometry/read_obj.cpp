// OBJ reader over tinyobjloader. Materials are ignored: no .mtl is ever opened, so a missing .mtl or one with
// Windows paths in it cannot fail a load. Polygons are fan-triangulated here, after their indices are
// range-checked (tinyobjloader's own triangulation reads positions through unchecked indices).
#include <tiny_obj_loader.h>

#include "airbrush/core/error.h"
#include "airbrush/geometry/internal/mesh_readers.h"
#include "airbrush/geometry/internal/text_scanner.h"

#include <cmath>

namespace airbrush::detail {
namespace {

// tinyobjloader reads "nan", "inf" and garbage coordinates as 0 without a word, so vertex lines are checked
// here first: every "v" line must hold at least three finite numbers.
void check_vertex_lines(std::string_view text, const std::string& where) {
  std::size_t line_no = 0, pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos || line[first] != 'v' || first + 1 >= line.size() ||
        (line[first + 1] != ' ' && line[first + 1] != '\t'))
      continue;
    TextScanner s(line.substr(first + 1), where);
    for (int k = 0; k < 3; ++k) {
      double value = 0.0;
      try {
        value = s.next_number("a vertex");
      } catch (const Error&) {
        throw Error(where, "line " + std::to_string(line_no) + ": vertex needs three numbers");
      }
      if (!std::isfinite(value))
        throw Error(where,
                    "line " + std::to_string(line_no) + ": vertex has a non-finite (NaN or inf) coordinate");
    }
  }
}

}  // namespace

Mesh read_obj(std::string_view bytes, const std::string& where) {
  check_vertex_lines(bytes, where);
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(std::string(bytes), std::string(), config)) {
    std::string message = reader.Error();
    while (!message.empty() && (message.back() == '\n' || message.back() == '\r')) message.pop_back();
    throw Error(where, message.empty() ? "not a readable OBJ file" : message.substr(0, message.find('\n')));
  }
  const auto& attrib = reader.GetAttrib();
  Mesh mesh;
  const std::size_t nv = attrib.vertices.size() / 3;
  mesh.positions.resize(nv);
  for (std::size_t i = 0; i < nv; ++i)
    mesh.positions[i] = {attrib.vertices[3 * i], attrib.vertices[3 * i + 1], attrib.vertices[3 * i + 2]};
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    const auto& indices = shape.mesh.indices;
    std::size_t offset = 0;
    for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
      const std::size_t n = shape.mesh.num_face_vertices[f];
      if (offset + n > indices.size()) throw Error(where, "face list is inconsistent");
      for (std::size_t k = 0; k < n; ++k) {
        const int idx = indices[offset + k].vertex_index;
        if (idx < 0 || static_cast<std::size_t>(idx) >= nv)
          throw Error(where, "face " + std::to_string(f) + " of '" + shape.name +
                                 "' has out-of-range vertex index " + std::to_string(idx + 1));
      }
      if (n < 3) {
        ++mesh.skipped_primitives;
      } else {
        const auto v0 = static_cast<std::uint32_t>(indices[offset].vertex_index);
        for (std::size_t k = 1; k + 1 < n; ++k)
          mesh.triangles.push_back({v0, static_cast<std::uint32_t>(indices[offset + k].vertex_index),
                                    static_cast<std::uint32_t>(indices[offset + k + 1].vertex_index)});
      }
      offset += n;
    }
    mesh.skipped_primitives += shape.lines.num_line_vertices.size() + shape.points.indices.size();
  }
  return mesh;
}

}  // namespace airbrush::detail
