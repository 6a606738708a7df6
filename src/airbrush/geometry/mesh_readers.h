// Readers for single mesh formats, from bytes already in memory. Internal to load_mesh.
#pragma once

#include <string>
#include <string_view>

#include "airbrush/geometry/mesh.h"

namespace airbrush::detail {

/// Each reader parses `bytes` (the whole file, decompressed) and throws Error(where, reason) on bad input.
/// Indices are range-checked here; finiteness of coordinates is checked by load_mesh.
Mesh read_ply(std::string_view bytes, const std::string& where);
Mesh read_off(std::string_view bytes, const std::string& where);
Mesh read_obj(std::string_view bytes, const std::string& where);
/// STL, glTF, GLB and anything else assimp knows; `extension` is the format hint, such as "stl".
Mesh read_with_assimp(std::string_view bytes, const std::string& extension, const std::string& where);

}  // namespace airbrush::detail
