#include "airbrush/geometry/mesh_parts.h"

#include <fnmatch.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <numeric>

#include "airbrush/core/error.h"

namespace airbrush {

std::vector<MeshPart> parts_of(const Mesh& mesh, const std::string& name) {
  if (!mesh.parts.empty()) return mesh.parts;
  return {MeshPart{name, "", 0, static_cast<std::uint32_t>(mesh.triangles.size())}};
}

std::size_t part_of_face(const std::vector<MeshPart>& parts, std::uint32_t face) {
  const auto it = std::upper_bound(parts.begin(), parts.end(), face,
                                   [](std::uint32_t f, const MeshPart& p) { return f < p.first_face; });
  return it == parts.begin() ? 0 : std::size_t(it - parts.begin()) - 1;
}

std::uint32_t PartedFaces::part(const std::string& name, const std::string& material) {
  for (std::size_t i = keys_.size(); i-- > 0;)  // the last part used is the likeliest
    if (keys_[i].name == name && keys_[i].material == material) return static_cast<std::uint32_t>(i);
  keys_.push_back({name, material});
  return static_cast<std::uint32_t>(keys_.size() - 1);
}

void PartedFaces::add(const glm::uvec3& triangle, std::uint32_t part) {
  faces_.push_back(triangle);
  face_part_.push_back(part);
}

void PartedFaces::finish(Mesh& mesh, const std::string& unnamed) {
  std::vector<std::uint32_t> count(keys_.size() + 1, 0);
  for (std::uint32_t p : face_part_) ++count[p + 1];
  std::vector<std::uint32_t> start(count.size(), 0);
  std::partial_sum(count.begin(), count.end(), start.begin());
  mesh.triangles.resize(faces_.size());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t f = 0; f < faces_.size(); ++f) mesh.triangles[fill[face_part_[f]]++] = faces_[f];
  std::map<std::string, int> materials_of_name;
  for (const Key& k : keys_) ++materials_of_name[k.name];
  mesh.parts.clear();
  for (std::size_t p = 0; p < keys_.size(); ++p) {
    const Key& k = keys_[p];
    std::string name = k.name.empty() ? unnamed : k.name;
    if (materials_of_name[k.name] > 1 && !k.material.empty()) name += "/" + k.material;
    mesh.parts.push_back({name, k.material, start[p], count[p + 1]});
  }
}

std::string part_stem(const std::string& path) {
  if (path.rfind("builtin:", 0) == 0) {  // builtin:NAME[:RES]
    const std::string rest = path.substr(8);
    return rest.substr(0, rest.find(':'));
  }
  std::filesystem::path p(path);
  if (p.extension() == ".gz") p = p.stem();
  return p.stem().string();
}

Mesh merge_meshes(std::vector<Mesh> meshes) {
  if (meshes.size() == 1) return std::move(meshes.front());
  std::map<std::string, int> stems;
  for (const Mesh& m : meshes) ++stems[part_stem(m.source)];
  Mesh out;
  // Colors and texture coordinates carry over where any file has them (white and (0, 0) elsewhere).
  bool colors = false, uvs = false;
  for (const Mesh& m : meshes) colors |= !m.colors.empty(), uvs |= !m.uvs.empty();
  for (Mesh& m : meshes) {
    std::string stem = part_stem(m.source);
    if (stems[stem] > 1) stem = std::filesystem::path(m.source).filename().string();
    const auto base = static_cast<std::uint32_t>(out.positions.size());
    const auto first = static_cast<std::uint32_t>(out.triangles.size());
    out.positions.insert(out.positions.end(), m.positions.begin(), m.positions.end());
    if (colors) {
      m.colors.resize(m.positions.size(), glm::vec4(1.0f));
      out.colors.insert(out.colors.end(), m.colors.begin(), m.colors.end());
    }
    if (uvs) {
      m.uvs.resize(m.positions.size(), glm::vec2(0.0f));
      out.uvs.insert(out.uvs.end(), m.uvs.begin(), m.uvs.end());
    }
    const int texture_base = static_cast<int>(out.textures.size());
    out.textures.insert(out.textures.end(), m.textures.begin(), m.textures.end());
    for (const glm::uvec3& t : m.triangles) out.triangles.push_back(t + base);
    const std::vector<MeshPart> parts = parts_of(m, stem);
    const bool one_unnamed = parts.size() == 1 && parts[0].name == part_stem(m.source);
    for (MeshPart p : parts) {
      p.name = one_unnamed ? stem : stem + "/" + p.name;
      p.first_face += first;
      if (p.base_color_texture >= 0) p.base_color_texture += texture_base;
      out.parts.push_back(std::move(p));
    }
    out.skipped_primitives += m.skipped_primitives;
    out.source += (out.source.empty() ? "" : " + ") + m.source;
  }
  return out;
}

bool part_matches(const MeshPart& part, const std::string& glob) {
  return fnmatch(glob.c_str(), part.name.c_str(), 0) == 0 ||
         (!part.material.empty() && fnmatch(glob.c_str(), part.material.c_str(), 0) == 0);
}

std::vector<std::string> split_globs(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    std::string item = text.substr(start, comma - start);
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (!item.empty()) out.push_back(item);
    start = comma + 1;
  }
  return out;
}

std::vector<bool> kept_parts(const std::vector<MeshPart>& parts, const PartFilter& filter) {
  const auto matching = [&](const std::string& glob, const char* key) {
    std::vector<bool> hit(parts.size());
    bool any = false;
    for (std::size_t p = 0; p < parts.size(); ++p) any |= hit[p] = part_matches(parts[p], glob);
    if (!any) throw Error::in_field(key, "'" + printable_line(glob, 80) + "' matches no part");
    return hit;
  };
  std::vector<bool> keep(parts.size(), filter.keep.empty());
  for (const std::string& glob : filter.keep) {
    const std::vector<bool> hit = matching(glob, "parts");
    for (std::size_t p = 0; p < parts.size(); ++p) keep[p] = keep[p] || hit[p];
  }
  for (const std::string& glob : filter.hide) {
    const std::vector<bool> hit = matching(glob, "hide");
    for (std::size_t p = 0; p < parts.size(); ++p) keep[p] = keep[p] && !hit[p];
  }
  if (std::none_of(keep.begin(), keep.end(), [](bool k) { return k; }))
    throw Error::in_field(filter.hide.empty() ? "parts" : "hide", "leaves no part to draw");
  return keep;
}

Mesh with_parts(const Mesh& mesh, const std::vector<bool>& keep) {
  Mesh out;
  out.skipped_primitives = mesh.skipped_primitives;
  out.source = mesh.source;
  const std::vector<MeshPart> parts = parts_of(mesh, part_stem(mesh.source));
  for (std::size_t p = 0; p < parts.size(); ++p) {
    if (!keep[p]) continue;
    MeshPart part = parts[p];
    const auto first = static_cast<std::uint32_t>(out.triangles.size());
    out.triangles.insert(out.triangles.end(), mesh.triangles.begin() + part.first_face,
                         mesh.triangles.begin() + part.end_face());
    part.first_face = first;
    out.parts.push_back(std::move(part));
  }
  // Only the vertices the kept faces use (the others would still count in the figure's bounds).
  std::vector<std::uint32_t> renumber(mesh.positions.size(), ~0u);
  for (glm::uvec3& t : out.triangles)
    for (int k = 0; k < 3; ++k) {
      std::uint32_t& r = renumber[t[k]];
      if (r == ~0u)
        r = static_cast<std::uint32_t>(out.positions.size()), out.positions.push_back(mesh.positions[t[k]]);
      t[k] = r;
    }
  return out;
}

}  // namespace airbrush
