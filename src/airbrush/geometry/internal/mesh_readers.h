// Readers for single mesh formats, from bytes already in memory. Internal to load_mesh.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>

#include "airbrush/geometry/mesh.h"

struct aiScene;
namespace Assimp {
class Importer;
}

namespace airbrush::detail {

/// Each reader parses `bytes` (the whole file, decompressed) and throws Error(where, reason) on bad input.
/// Indices are range-checked here; finiteness of coordinates is checked by load_mesh.
/// A color channel as PLY and OBJ files store it (sRGB-encoded, 0..1) in linear light, clamped to 0..1.
/// (The image module's converter is out of this module's reach.)
inline float srgb_channel_to_linear(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

Mesh read_ply(std::string_view bytes, const std::string& where);
Mesh read_off(std::string_view bytes, const std::string& where);
Mesh read_obj(std::string_view bytes, const std::string& where);
/// Checks what assimp would trust in a glTF (`binary`: GLB) file: container lengths, JSON depth, the node
/// graph and accessor counts. Throws Error(where, reason).
void check_gltf(std::string_view bytes, bool binary, const std::string& where);
/// STL, glTF, GLB and anything else assimp knows; `extension` is the format hint, such as "stl".
Mesh read_with_assimp(std::string_view bytes, const std::string& extension, const std::string& where);
/// `bytes` inflated where they are gzip (with load_mesh's limits), else as they are. Throws Error(where,
/// ...).
std::string gunzip_bytes(const std::string& bytes, const std::string& where);
/// The scene read_with_assimp reads (the same checks and settings), held by `importer`. Throws Error.
const aiScene& import_with_assimp(Assimp::Importer& importer, std::string_view bytes,
                                  const std::string& extension, const std::string& where);

}  // namespace airbrush::detail
