// check_gltf: what assimp would trust in a glTF or GLB file, checked before assimp sees it. assimp follows
// chunk lengths and node trees as given: a bogus GLB chunk length made it allocate gigabytes, and a node tree
// 20000 deep overflowed its (and our) recursion. So the container's lengths, the JSON's depth, the node graph
// (indices in range, no cycles, no node with two parents, depth at most kMaxNodeDepth) and the accessors'
// counts are checked here.
#include <cstdint>
#include <cstring>
#include <vector>

#include "airbrush/core/error.h"
#include "airbrush/core/json_object.h"
#include "airbrush/core/limits.h"
#include "airbrush/geometry/internal/mesh_readers.h"

namespace airbrush::detail {
namespace {

constexpr int kMaxNodeDepth = 256;

std::uint32_t le32(std::string_view b, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, b.data() + at, 4);  // glTF is little-endian, as is every machine we build for
  return v;
}

/// The JSON chunk of a GLB, its lengths checked against the file.
std::string_view glb_json(std::string_view b, const std::string& where) {
  if (b.size() < 20 || le32(b, 0) != 0x46546C67u) throw Error(where, "not a GLB file (no glTF header)");
  const std::uint32_t version = le32(b, 4), length = le32(b, 8);
  if (version != 2) throw Error(where, "GLB version " + std::to_string(version) + " (only 2 is supported)");
  if (length > b.size())
    throw Error(where, "GLB header claims " + std::to_string(length) + " bytes; the file has " +
                           std::to_string(b.size()));
  std::string_view json;
  for (std::size_t at = 12; at + 8 <= length;) {
    const std::uint32_t chunk = le32(b, at), type = le32(b, at + 4);
    if (chunk > length - at - 8)
      throw Error(where, "GLB chunk at byte " + std::to_string(at) + " claims " + std::to_string(chunk) +
                             " bytes, past the end of the file");
    if (at == 12) {
      if (type != 0x4E4F534Au) throw Error(where, "GLB's first chunk is not JSON");
      json = b.substr(at + 8, chunk);
    }
    at += 8 + chunk;
  }
  if (json.empty()) throw Error(where, "GLB holds no JSON chunk");
  return json;
}

void check_nodes(const nlohmann::json& gltf, const std::string& where) {
  const auto nodes = gltf.find("nodes");
  if (nodes == gltf.end()) return;
  if (!nodes->is_array()) throw Error(where, "nodes: expected an array");
  const std::size_t n = nodes->size();
  std::vector<std::vector<std::size_t>> children(n);
  std::vector<int> parents(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const nlohmann::json& node = (*nodes)[i];
    if (!node.is_object()) throw Error(where, "nodes[" + std::to_string(i) + "]: expected an object");
    const auto c = node.find("children");
    if (c == node.end()) continue;
    if (!c->is_array()) throw Error(where, "nodes[" + std::to_string(i) + "].children: expected an array");
    for (const auto& child : *c) {
      if (!child.is_number_unsigned() || child.get<std::uint64_t>() >= n)
        throw Error(where, "nodes[" + std::to_string(i) + "].children: a child index out of range");
      const auto k = static_cast<std::size_t>(child.get<std::uint64_t>());
      if (++parents[k] > 1 || k == i)
        throw Error(where,
                    "nodes[" + std::to_string(k) + "]: more than one parent (the node graph must be a tree)");
      children[i].push_back(k);
    }
  }
  // Depth of every tree, without recursion; a cycle leaves nodes unreached from any root.
  std::size_t reached = 0;
  std::vector<std::pair<std::size_t, int>> stack;
  for (std::size_t i = 0; i < n; ++i)
    if (parents[i] == 0) stack.push_back({i, 1});
  while (!stack.empty()) {
    const auto [node, depth] = stack.back();
    stack.pop_back();
    ++reached;
    if (depth > kMaxNodeDepth)
      throw Error(where, "nodes nest deeper than " + std::to_string(kMaxNodeDepth) + " levels");
    for (const std::size_t c : children[node]) stack.push_back({c, depth + 1});
  }
  if (reached != n) throw Error(where, "the node graph has a cycle");
}

void check_accessors(const nlohmann::json& gltf, const std::string& where) {
  const auto accessors = gltf.find("accessors");
  if (accessors == gltf.end() || !accessors->is_array()) return;
  for (std::size_t i = 0; i < accessors->size(); ++i) {
    const nlohmann::json& a = (*accessors)[i];
    if (!a.is_object()) continue;
    const auto count = a.find("count");
    if (count != a.end() &&
        (!count->is_number_unsigned() || count->get<std::uint64_t>() > 3 * kMaxMeshElements))
      throw Error(where, "accessors[" + std::to_string(i) + "].count: out of range");
  }
}

}  // namespace

void check_gltf(std::string_view bytes, bool binary, const std::string& where) {
  const nlohmann::json gltf = parse_json_text(binary ? glb_json(bytes, where) : bytes, where);
  if (!gltf.is_object()) throw Error(where, "not a glTF file (its JSON is not an object)");
  check_nodes(gltf, where);
  check_accessors(gltf, where);
}

}  // namespace airbrush::detail
