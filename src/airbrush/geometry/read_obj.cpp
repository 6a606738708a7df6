// OBJ reader over tinyobjloader's line-by-line callbacks. Each face goes to the part of its object and group
// ("o" and "g"; a face in several groups takes the first) and the material in use ("usemtl", by name: no
// .mtl is ever opened, so a missing .mtl or one with Windows paths in it cannot fail a load). Polygons are
// fan-triangulated here, after their indices are range-checked.
#include <tiny_obj_loader.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <istream>
#include <streambuf>

#include "airbrush/core/error.h"
#include "airbrush/geometry/internal/mesh_readers.h"
#include "airbrush/geometry/internal/text_scanner.h"
#include "airbrush/geometry/mesh_parts.h"

#include <cmath>

namespace airbrush::detail {
namespace {

// The bytes from `pos` on that are blank (newlines, spaces, tabs, carriage returns), skipped eight at a time
// while they are newlines, as a file padded with millions of empty lines is; `lines` counts the newlines.
std::size_t skip_blank(std::string_view text, std::size_t pos, std::size_t& lines) {
  constexpr std::uint64_t kNewlines = 0x0a0a0a0a0a0a0a0aull;
  while (pos < text.size()) {
    if (pos + 8 <= text.size()) {
      std::uint64_t word;
      std::memcpy(&word, text.data() + pos, 8);
      if (word == kNewlines) {
        pos += 8;
        lines += 8;
        continue;
      }
    }
    const char c = text[pos];
    if (c == '\n')
      ++lines;
    else if (c != ' ' && c != '\t' && c != '\r')
      break;
    ++pos;
  }
  return pos;
}

// One pass over the file before tinyobjloader sees it. tinyobjloader reads "nan", "inf" and garbage
// coordinates as 0 without a word, so every "v" line must hold at least three finite numbers here. Blank
// lines and comments are left out of `kept`, the text tinyobjloader parses (it would skip them one
// getline at a time: minutes for a file of a billion empty lines); line numbers in errors are the file's.
// Returns how many line ("l") and point ("p") statements the file holds, which a triangle mesh skips.
// Also collects the vertex colors some writers put after a vertex's position ("v x y z r g b", 0..1,
// sRGB-encoded as MeshLab and ZBrush write them): tinyobjloader's callback reader passes a vertex's position
// alone, so they are read here, where every vertex line is scanned anyway. `colors` gets one entry per vertex
// (white where a line has none), or stays empty when no line has any.
std::size_t check_and_compact(std::string_view text, const std::string& where, std::string& kept,
                              std::vector<glm::vec4>& colors) {
  bool any_color = false;
  std::size_t others = 0;
  std::size_t line_no = 1, pos = 0;
  while ((pos = skip_blank(text, pos, line_no)) < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    pos = end;
    if (line[0] == '#') continue;
    kept.append(line).push_back('\n');
    if (line.size() < 2 || (line[1] != ' ' && line[1] != '\t')) continue;
    if (line[0] == 'l' || line[0] == 'p') ++others;
    if (line[0] != 'v') continue;
    TextScanner s(line.substr(1), where);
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
    glm::vec4 color(1.0f);
    int extra = 0;
    try {
      for (; extra < 3; ++extra) color[extra] = static_cast<float>(s.next_number("a vertex color"));
    } catch (const Error&) {
    }
    const bool has_color = extra == 3 && std::isfinite(color.r + color.g + color.b);
    if (has_color && !any_color) colors.assign(colors.size(), glm::vec4(1.0f));
    any_color |= has_color;
    for (int k = 0; k < 3; ++k) color[k] = srgb_channel_to_linear(has_color ? color[k] : 1.0f);
    colors.push_back(glm::vec4(glm::vec3(color), 1.0f));
  }
  if (!any_color) colors.clear();
  return others;
}

// An input stream over text in memory, without the copy std::istringstream makes.
struct TextStreambuf : std::streambuf {
  explicit TextStreambuf(std::string& text) { setg(text.data(), text.data(), text.data() + text.size()); }
};

// The state of a read as tinyobjloader's callbacks report it, line by line.
struct ObjRead {
  const std::string& where;
  Mesh mesh;
  PartedFaces faces;
  std::string object, group, material;
  std::uint32_t part = 0;
  bool part_known = false;
  std::size_t face_lines = 0;
  std::string error;  ///< the first bad face, reported once the parser returns (callbacks cannot throw)

  // The part of the faces that follow: the group within the object ("object/group"), the object or the
  // group alone, with the material in use.
  void name_changed() { part_known = false; }
  std::uint32_t current_part() {
    if (!part_known) {
      const std::string name = object.empty() ? group : group.empty() ? object : object + "/" + group;
      part = faces.part(name, material);
      part_known = true;
    }
    return part;
  }
};

extern "C" void obj_vertex(void* user, tinyobj::real_t x, tinyobj::real_t y, tinyobj::real_t z,
                           tinyobj::real_t) {
  static_cast<ObjRead*>(user)->mesh.positions.push_back({x, y, z});
}

extern "C" void obj_face(void* user, tinyobj::index_t* indices, int n) {
  ObjRead& r = *static_cast<ObjRead*>(user);
  const std::size_t face = r.face_lines++;
  if (!r.error.empty()) return;
  const auto nv = static_cast<long long>(r.mesh.positions.size());
  std::uint32_t v[3] = {0, 0, 0};
  for (int k = 0; k < n; ++k) {
    // OBJ counts from 1, or back from the latest vertex with negative indices; 0 is no index.
    const long long raw = indices[k].vertex_index;
    const long long idx = raw > 0 ? raw - 1 : raw < 0 ? nv + raw : -1;
    if (idx < 0 || idx >= nv) {
      r.error = "face " + std::to_string(face) + " has out-of-range vertex index " + std::to_string(raw);
      return;
    }
    indices[k].vertex_index = static_cast<int>(idx);
  }
  if (n < 3) {
    ++r.mesh.skipped_primitives;
    return;
  }
  const std::uint32_t part = r.current_part();
  v[0] = static_cast<std::uint32_t>(indices[0].vertex_index);
  for (int k = 1; k + 1 < n; ++k) {  // a fan: the face's vertices as written
    v[1] = static_cast<std::uint32_t>(indices[k].vertex_index);
    v[2] = static_cast<std::uint32_t>(indices[k + 1].vertex_index);
    r.faces.add({v[0], v[1], v[2]}, part);
  }
}

extern "C" void obj_group(void* user, const char** names, int n) {
  ObjRead& r = *static_cast<ObjRead*>(user);
  r.group = n > 0 ? names[0] : "";  // a face in several groups takes the first
  r.name_changed();
}

extern "C" void obj_object(void* user, const char* name) {
  ObjRead& r = *static_cast<ObjRead*>(user);
  r.object = name;
  r.group.clear();
  r.name_changed();
}

extern "C" void obj_material(void* user, const char* name, int) {
  ObjRead& r = *static_cast<ObjRead*>(user);
  r.material = name;
  r.name_changed();
}

}  // namespace

Mesh read_obj(std::string_view bytes, const std::string& where) {
  std::string kept;
  std::vector<glm::vec4> colors;
  const std::size_t other_primitives = check_and_compact(bytes, where, kept, colors);
  ObjRead read{where, {}, {}, {}, {}, {}, 0, false, 0, {}};
  tinyobj::callback_t callbacks;
  callbacks.vertex_cb = obj_vertex;
  callbacks.index_cb = obj_face;
  callbacks.group_cb = obj_group;
  callbacks.object_cb = obj_object;
  callbacks.usemtl_cb = obj_material;
  TextStreambuf text(kept);
  std::istream in(&text);
  std::string warn, err;
  // No material reader: no .mtl is ever opened; usemtl's names are all a part needs.
  if (!tinyobj::LoadObjWithCallback(in, callbacks, &read, nullptr, &warn, &err)) {
    while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
    throw Error(where, err.empty() ? "not a readable OBJ file" : err.substr(0, err.find('\n')));
  }
  if (!read.error.empty()) throw Error(where, read.error);
  read.faces.finish(read.mesh, part_stem(where));
  read.mesh.skipped_primitives += other_primitives;
  if (colors.size() == read.mesh.positions.size()) read.mesh.colors = std::move(colors);
  return std::move(read.mesh);
}

}  // namespace airbrush::detail
