// load_mesh: read a mesh file (OBJ, PLY, OFF, STL, glTF/GLB, optionally gzip-compressed) or a builtin shape.
#pragma once

#include <string>
#include <vector>

#include "airbrush/geometry/mesh.h"

namespace airbrush {

/// Loads `path`: a file in any supported format (gzip-compressed or not), or `builtin:NAME[:RES]`
/// (see procedural.h). Polygons are triangulated and scene-graph transforms applied; the faces come in
/// parts (mesh.h): OBJ objects, groups and materials; one per glTF primitive and node that holds it, named
/// by the node's path with its material; a PLY, OFF or STL file, or a builtin shape, is one part named after
/// it.
/// Throws Error("PATH", reason) for a missing path, a directory, an empty, truncated or garbage file,
/// out-of-range indices and non-finite coordinates.
Mesh load_mesh(const std::string& path);

/// One figure of several files (merge_meshes: each file's parts under its stem); one path is load_mesh's.
Mesh load_meshes(const std::vector<std::string>& paths);

/// The same for a file's bytes already in memory; `name` gives the format (by its extension) and names the
/// mesh in errors.
Mesh load_mesh_from_memory(std::string bytes, const std::string& name);

}  // namespace airbrush
