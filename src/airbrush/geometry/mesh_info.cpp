#include "airbrush/geometry/mesh_info.h"

#include <chrono>

#include "airbrush/core/error.h"
#include "airbrush/geometry/load_mesh.h"

#include <glm/common.hpp>

namespace airbrush {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

nlohmann::json bounds_json(const Bounds& b) {
  return {{"min", {b.min.x, b.min.y, b.min.z}}, {"max", {b.max.x, b.max.y, b.max.z}}};
}

nlohmann::json parts_json(const MeshTopology& t) {
  const std::vector<PartFacts> facts = part_facts(t);
  nlohmann::json parts = nlohmann::json::array();
  for (std::size_t p = 0; p < t.parts.size(); ++p)
    parts.push_back({{"name", t.parts[p].name},
                     {"material", t.parts[p].material},
                     {"triangles", t.parts[p].face_count},
                     {"vertices", facts[p].vertices},
                     {"bounds", bounds_json(facts[p].bounds)},
                     {"closed", facts[p].closed}});
  return parts;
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
  return load_topology(std::vector<std::string>{path}, {}, options);
}

LoadedMesh load_topology(const std::vector<std::string>& paths, const PartFilter& filter,
                         const TopologyOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  Mesh mesh = load_meshes(paths);
  if (!filter.empty()) mesh = with_parts(mesh, kept_parts(mesh.parts, filter));
  const double load_ms = ms_since(t0);
  LoadedMesh out = topology_of(mesh, mesh_name(paths), options);
  out.load_ms = load_ms;
  return out;
}

std::string mesh_name(const std::vector<std::string>& paths) {
  std::string name;
  for (const std::string& p : paths) name += (name.empty() ? "" : " + ") + p;
  return name;
}

std::vector<PartFacts> part_facts(const MeshTopology& t) {
  std::vector<PartFacts> out(t.parts.size());
  std::vector<std::uint32_t> stamp(t.vertex_count(), 0);
  for (std::size_t p = 0; p < t.parts.size(); ++p) {
    PartFacts& facts = out[p];
    const MeshPart& part = t.parts[p];
    bool first = true;
    for (std::uint32_t f = part.first_face; f < part.end_face(); ++f)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t v = t.triangles[f][k];
        if (stamp[v] == p + 1) continue;
        stamp[v] = static_cast<std::uint32_t>(p + 1);
        ++facts.vertices;
        const glm::vec3 q = t.positions[v];
        facts.bounds.min = first ? q : glm::min(facts.bounds.min, q);
        facts.bounds.max = first ? q : glm::max(facts.bounds.max, q);
        first = false;
      }
  }
  // A part is closed where none of its edges is a boundary or non-manifold one (no edge joins two parts).
  for (std::size_t e = 0; e < t.edge_count(); ++e)
    if (t.edge_faces[e].y >= kNonmanifoldEdge) out[t.part_of(t.edge_faces[e].x)].closed = false;
  for (std::size_t p = 0; p < t.parts.size(); ++p) out[p].closed = out[p].closed && t.parts[p].face_count > 0;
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
      {"bounds", bounds_json(b)},
      {"parts", parts_json(t)},
      {"load_ms", load_ms},
      {"topology_ms", topology_ms},
  };
}

}  // namespace airbrush
