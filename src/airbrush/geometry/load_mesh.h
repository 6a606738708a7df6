// load_mesh: read a mesh file (OBJ, PLY, OFF, STL, glTF/GLB, optionally gzip-compressed) or a builtin shape.
#pragma once

#include <string>

#include "airbrush/geometry/mesh.h"

namespace airbrush {

/// Loads `path`: a file in any supported format (gzip-compressed or not), or `builtin:NAME[:RES]`
/// (see procedural.h). Polygons are triangulated, materials ignored, scene-graph transforms applied.
/// Throws Error("PATH", reason) for a missing path, a directory, an empty, truncated or garbage file,
/// out-of-range indices and non-finite coordinates.
Mesh load_mesh(const std::string& path);

/// The same for a file's bytes already in memory; `name` gives the format (by its extension) and names the
/// mesh in errors.
Mesh load_mesh_from_memory(std::string bytes, const std::string& name);

}  // namespace airbrush
