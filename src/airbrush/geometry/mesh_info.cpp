#include "airbrush/geometry/mesh_info.h"

#include <chrono>

#include "airbrush/core/error.h"
#include "airbrush/geometry/load_mesh.h"

namespace airbrush {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

LoadedMesh topology_of(const Mesh& mesh, const std::string& name, const TopologyOptions& options) {
  LoadedMesh out;
  const auto t0 = std::chrono::steady_clock::now();
  out.topology = build_topology(mesh, options);
  out.topology_ms = ms_since(t0);
  if (out.topology.face_count() == 0) throw Error(name, "every face is degenerate; nothing is left to draw");
  return out;
}

LoadedMesh load_topology(const std::string& path, const TopologyOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const Mesh mesh = load_mesh(path);
  const double load_ms = ms_since(t0);
  LoadedMesh out = topology_of(mesh, path, options);
  out.load_ms = load_ms;
  return out;
}

nlohmann::json mesh_info(const MeshTopology& t, const std::string& name, double load_ms, double topology_ms) {
  const Bounds b = compute_bounds(t.positions);
  return {
      {"mesh", name},
      {"triangles", t.face_count()},
      {"source_triangles", t.source_triangles},
      {"vertices", t.vertex_count()},
      {"edges", t.edge_count()},
      {"boundary_edges", t.boundary_edges},
      {"nonmanifold_edges", t.nonmanifold_edges},
      {"components", t.component_count},
      {"closed_components", t.closed_component_count},
      {"dropped_faces", t.dropped_faces},
      {"flipped_faces", t.flipped_faces},
      {"inconsistent_edges", t.inconsistent_edges},
      {"nonorientable_components", t.nonorientable_components},
      {"bounds", {{"min", {b.min.x, b.min.y, b.min.z}}, {"max", {b.max.x, b.max.y, b.max.z}}}},
      {"load_ms", load_ms},
      {"topology_ms", topology_ms},
  };
}

}  // namespace airbrush
