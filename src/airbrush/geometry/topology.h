// MeshTopology: a welded, cleaned, consistently oriented mesh with its edges and derived per-mesh data.
//
// Built once per mesh (build_topology) and then read by every per-view pass. Everything is flat arrays so a
// per-view pass is a tight loop with no allocation per edge and no hash lookups.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "airbrush/geometry/mesh.h"

namespace airbrush {

/// Stands in edge_faces[e].y for an edge with one face (boundary) or three and more (non-manifold).
inline constexpr std::uint32_t kBoundaryEdge = 0xFFFFFFFFu;
inline constexpr std::uint32_t kNonmanifoldEdge = 0xFFFFFFFEu;

struct TopologyOptions {
  /// Keep the faces' winding as loaded instead of re-orienting each component consistently.
  bool keep_orientation = false;
};

struct MeshTopology {
  /// #V welded positions: one per distinct exact position, in order of first use in the source (for meshes of
  /// 65536 faces or more, in order of first use by the spatially sorted faces).
  std::vector<glm::vec3> positions;
  /// #F triangles over `positions`, with repeated-index and zero-area faces dropped, consistently oriented;
  /// in source order, or along a Morton curve for meshes of 65536 faces or more (for cache locality).
  std::vector<glm::uvec3> triangles;
  /// #F the index in the source mesh (Mesh::triangles) of each face, and #V the index of a source vertex at
  /// each welded position (the lowest of those welded into it): how a caller joins per-face or per-vertex
  /// data of its own to the reordered, welded mesh.
  std::vector<std::uint32_t> source_face, source_vertex;
  /// #F unit face normals (counter-clockwise), and #F plane offsets dot(normal, any point of the face).
  std::vector<glm::vec3> face_normals;
  std::vector<float> face_offsets;
  /// #V unit vertex normals, weighted by the angle of each incident face at the vertex.
  std::vector<glm::vec3> vertex_normals;
  /// #F component id of each face, 0 .. component_count-1, in order of each component's first face.
  std::vector<std::uint32_t> face_component;
  /// The mesh's parts, each a surface of its own (welded within itself only, so no edge joins two parts),
  /// their face ranges tiling `triangles` in order.
  std::vector<MeshPart> parts;
  /// #V the part of each vertex, or empty for a mesh of one part.
  std::vector<std::uint32_t> vertex_part;
  /// Per part, the distance from the centre of its bounding box to its farthest vertex (empty for a mesh of
  /// one part): the scale of tolerances that go with a part's size, such as how far behind the surface a
  /// stroke may lie and still show.
  std::vector<float> part_radius;
  /// Per face corner (3 per face, in the order of `triangles`), where the source mesh has them (else empty):
  /// the source vertex's color and texture coordinates. Per corner, not per welded vertex, so that seams in
  /// a texture's layout stay seams. `textures` are the source mesh's (the parts index them).
  std::vector<glm::vec4> corner_colors;
  std::vector<glm::vec2> corner_uvs;
  std::vector<MeshTexture> textures;

  /// #E unique undirected edges as (low, high) vertex index, sorted.
  std::vector<glm::uvec2> edge_vertices;
  /// #E incident faces: (f0, f1) for a manifold edge, (f0, kBoundaryEdge), or (f0, kNonmanifoldEdge).
  std::vector<glm::uvec2> edge_faces;
  /// #E cosine of the angle between the two face normals of a manifold edge (1 elsewhere).
  std::vector<float> edge_cos_angle;
  /// #E 1 where a manifold edge is convex (each face's far vertex lies behind the other's plane), else 0.
  std::vector<std::uint8_t> edge_convex;
  /// All incident faces of edge e: incident_faces[incident_offsets[e] .. incident_offsets[e+1]).
  std::vector<std::uint32_t> incident_offsets;
  std::vector<std::uint32_t> incident_faces;

  std::size_t source_triangles = 0;          ///< triangles in the source mesh
  std::size_t dropped_faces = 0;             ///< repeated-index or zero-area faces removed
  std::size_t flipped_faces = 0;             ///< faces whose winding was reversed to orient them consistently
  std::size_t inconsistent_edges = 0;        ///< manifold edges whose faces disagree in orientation, as built
  std::size_t nonorientable_components = 0;  ///< components that no choice of windings makes consistent
  std::size_t boundary_edges = 0;
  std::size_t nonmanifold_edges = 0;
  std::size_t component_count = 0;
  std::size_t closed_component_count = 0;

  std::size_t vertex_count() const { return positions.size(); }
  std::size_t face_count() const { return triangles.size(); }
  std::size_t edge_count() const { return edge_vertices.size(); }
  /// The part that holds face `f`.
  std::size_t part_of(std::uint32_t f) const;
  /// The part vertex `v` belongs to (each vertex belongs to one: parts are not welded together).
  std::uint32_t part_of_vertex(std::uint32_t v) const { return vertex_part.empty() ? 0u : vertex_part[v]; }
  /// Bytes held by all the arrays above.
  std::size_t memory_bytes() const;
};

/// Welds each part of `mesh` by exact position (so uv or normal seams never become boundaries; parts are
/// not welded to each other), drops degenerate faces,
/// builds the edges, components and normals, and orients each component consistently (outwards where it is
/// closed; otherwise the way most of its faces already face) unless options.keep_orientation.
MeshTopology build_topology(const Mesh& mesh, const TopologyOptions& options = {});

/// Recomputes everything that follows from `t.positions` (face normals and offsets, vertex normals, dihedral
/// cosines, convexity) and keeps the connectivity: for a mesh whose vertices moved (deformed or animated).
void update_geometry(MeshTopology& t);

}  // namespace airbrush
