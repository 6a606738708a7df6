// mesh_info: a mesh loaded with its topology, and what `airbrush info` says about it.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "airbrush/geometry/mesh.h"
#include "airbrush/geometry/mesh_parts.h"
#include "airbrush/geometry/topology.h"

namespace airbrush {

/// A mesh's topology and how long loading and building it took.
struct LoadedMesh {
  MeshTopology topology;
  double load_ms = 0;
  double topology_ms = 0;
};

/// Loads a mesh (a path or builtin:NAME) and builds its topology. Throws Error as load_mesh does, and for a
/// mesh whose every face is degenerate.
LoadedMesh load_topology(const std::string& path, const TopologyOptions& options = {});
/// The same for one figure of several files (load_meshes), keeping the parts `filter` keeps (kept_parts:
/// an Error names a glob that matches no part).
LoadedMesh load_topology(const std::vector<std::string>& paths, const PartFilter& filter,
                         const TopologyOptions& options = {});
/// The name of a figure of `paths`, as messages and `info` give it: "body.obj + eyes.obj".
std::string mesh_name(const std::vector<std::string>& paths);

/// What `info` says of each part beyond its name, material and triangles.
struct PartFacts {
  std::size_t vertices = 0;
  Bounds bounds;
  bool closed = true;  ///< no boundary or non-manifold edge
};
/// The facts of each of `topology`'s parts, in order.
std::vector<PartFacts> part_facts(const MeshTopology& topology);

/// The topology of `mesh` (arrays given by a caller), timed; `name` names it in errors.
LoadedMesh topology_of(const Mesh& mesh, const std::string& name, const TopologyOptions& options = {});

/// The facts `airbrush info --json` prints about `topology`: "mesh" (`name`), "triangles",
/// "source_triangles", "vertices", "edges", "boundary_edges", "nonmanifold_edges", "components",
/// "closed_components", "dropped_faces", "flipped_faces", "inconsistent_edges", "nonorientable_components",
/// "bounds" {"min", "max"}, "parts" [{"name", "material", "triangles", "vertices", "bounds", "closed"}],
/// "load_ms", "topology_ms".
nlohmann::json mesh_info(const MeshTopology& topology, const std::string& name, double load_ms,
                         double topology_ms);

}  // namespace airbrush
