#include "airbrush/geometry/topology.h"
#include "airbrush/core/parallel.h"
#include "airbrush/geometry/mesh_parts.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace airbrush {
namespace {

// Meshes with at least this many faces are put in spatial order (see order_spatially).
constexpr std::size_t kSpatialOrderFaces = 65536;

// Exact-position welding, within a group (a part) where `group` gives one per vertex. Sorting (not hashing)
// keeps it deterministic; -0 and +0 weld together.
std::vector<std::uint32_t> weld_by_position(const std::vector<glm::vec3>& in,
                                            const std::vector<std::uint32_t>& group,
                                            std::vector<glm::vec3>& out) {
  const std::size_t n = in.size();
  auto key = [&](std::uint32_t i) {
    const glm::vec3 p = in[i] + glm::vec3(0.0f);  // adding +0 turns -0 into +0
    return std::tuple<std::uint32_t, float, float, float>{group.empty() ? 0u : group[i], p.x, p.y, p.z};
  };
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  parallel_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const auto ka = key(a), kb = key(b);
    return ka != kb ? ka < kb : a < b;
  });
  // Each group of equal positions is represented by its lowest source index (the first in the group).
  std::vector<std::uint32_t> representative(n);
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && key(order[j]) == key(order[i])) ++j;
    for (std::size_t k = i; k < j; ++k) representative[order[k]] = order[i];
    i = j;
  }
  std::vector<std::uint32_t> remap(n);
  out.clear();
  for (std::uint32_t i = 0; i < n; ++i) {
    if (representative[i] == i) {
      remap[i] = static_cast<std::uint32_t>(out.size());
      out.push_back(in[i]);
    } else {
      remap[i] = remap[representative[i]];
    }
  }
  return remap;
}

bool is_degenerate(const glm::uvec3& t, const std::vector<glm::vec3>& p) {
  if (t.x == t.y || t.y == t.z || t.x == t.z) return true;
  const glm::dvec3 a(p[t.x]), b(p[t.y]), c(p[t.z]);
  const glm::dvec3 e1 = b - a, e2 = c - a;
  const double cross2 = glm::dot(glm::cross(e1, e2), glm::cross(e1, e2));
  // Zero area up to float precision: the sine of the angle between the edges is below 1e-7.
  return cross2 <= 1e-14 * glm::dot(e1, e1) * glm::dot(e2, e2);
}

struct HalfEdge {
  std::uint32_t high;  // the larger vertex index (the smaller one is the bucket)
  std::uint32_t face;
  std::uint8_t forward;  // 1 when the face runs low -> high
};

// Union-find over faces, for components.
struct DisjointSets {
  std::vector<std::uint32_t> parent;
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

void build_edges(MeshTopology& t, std::vector<std::uint8_t>& halfedge_forward) {
  const std::size_t nv = t.positions.size(), nf = t.triangles.size();
  // Bucket the 3F half-edges by their lower vertex (a counting sort), then sort each small bucket.
  std::vector<std::uint32_t> bucket_start(nv + 1, 0);
  for (const auto& tri : t.triangles)
    for (int k = 0; k < 3; ++k) ++bucket_start[std::min(tri[k], tri[(k + 1) % 3]) + 1];
  std::partial_sum(bucket_start.begin(), bucket_start.end(), bucket_start.begin());
  std::vector<HalfEdge> half(3 * nf);
  {
    std::vector<std::uint32_t> fill(bucket_start.begin(), bucket_start.end() - 1);
    for (std::uint32_t f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = t.triangles[f][k], b = t.triangles[f][(k + 1) % 3];
        half[fill[std::min(a, b)]++] = {std::max(a, b), f, static_cast<std::uint8_t>(a < b)};
      }
  }
  parallel_for(std::size_t{0}, nv, [&](std::size_t v) {
    std::sort(half.begin() + bucket_start[v], half.begin() + bucket_start[v + 1],
              [](const HalfEdge& x, const HalfEdge& y) {
                return x.high != y.high ? x.high < y.high : x.face < y.face;
              });
  });

  t.incident_faces.resize(half.size());
  halfedge_forward.resize(half.size());
  t.incident_offsets.clear();
  t.edge_vertices.clear();
  t.incident_offsets.reserve(nf * 3 / 2 + 2);
  t.edge_vertices.reserve(nf * 3 / 2 + 1);
  for (std::uint32_t v = 0; v < nv; ++v)
    for (std::uint32_t i = bucket_start[v]; i < bucket_start[v + 1]; ++i) {
      if (i == bucket_start[v] || half[i].high != half[i - 1].high) {
        t.incident_offsets.push_back(i);
        t.edge_vertices.push_back({v, half[i].high});
      }
      t.incident_faces[i] = half[i].face;
      halfedge_forward[i] = half[i].forward;
    }
  t.incident_offsets.push_back(static_cast<std::uint32_t>(half.size()));

  const std::size_t ne = t.edge_vertices.size();
  t.edge_faces.resize(ne);
  t.boundary_edges = t.nonmanifold_edges = 0;
  for (std::size_t e = 0; e < ne; ++e) {
    const std::uint32_t b = t.incident_offsets[e], n = t.incident_offsets[e + 1] - b;
    const std::uint32_t f0 = t.incident_faces[b];
    if (n == 1) {
      t.edge_faces[e] = {f0, kBoundaryEdge};
      ++t.boundary_edges;
    } else if (n == 2) {
      t.edge_faces[e] = {f0, t.incident_faces[b + 1]};
    } else {
      t.edge_faces[e] = {f0, kNonmanifoldEdge};
      ++t.nonmanifold_edges;
    }
  }
}

// Chooses a winding per face so that the faces across every manifold edge agree, component by component.
// Returns per-face flips; fills the component ids and counts.
std::vector<std::uint8_t> orient(MeshTopology& t, const std::vector<std::uint8_t>& forward, bool keep) {
  const std::size_t nf = t.triangles.size(), ne = t.edge_vertices.size();
  DisjointSets sets(nf);
  for (std::size_t e = 0; e < ne; ++e)
    for (std::uint32_t i = t.incident_offsets[e] + 1; i < t.incident_offsets[e + 1]; ++i)
      sets.unite(t.incident_faces[t.incident_offsets[e]], t.incident_faces[i]);
  t.face_component.assign(nf, 0);
  std::vector<std::uint32_t> root_to_id(nf, 0xFFFFFFFFu);
  t.component_count = 0;
  for (std::uint32_t f = 0; f < nf; ++f) {
    const std::uint32_t r = sets.find(f);
    if (root_to_id[r] == 0xFFFFFFFFu) root_to_id[r] = static_cast<std::uint32_t>(t.component_count++);
    t.face_component[f] = root_to_id[r];
  }

  // Face adjacency across manifold edges, as a CSR list of (neighbour, same_direction).
  std::vector<std::uint32_t> adj_start(nf + 1, 0);
  for (std::size_t e = 0; e < ne; ++e)
    if (t.edge_faces[e].y < kNonmanifoldEdge)
      ++adj_start[t.edge_faces[e].x + 1], ++adj_start[t.edge_faces[e].y + 1];
  std::partial_sum(adj_start.begin(), adj_start.end(), adj_start.begin());
  std::vector<std::pair<std::uint32_t, std::uint8_t>> adj(adj_start.back());
  {
    std::vector<std::uint32_t> fill(adj_start.begin(), adj_start.end() - 1);
    for (std::size_t e = 0; e < ne; ++e) {
      if (t.edge_faces[e].y >= kNonmanifoldEdge) continue;
      const std::uint32_t b = t.incident_offsets[e];
      const std::uint8_t same = forward[b] == forward[b + 1];
      if (same) ++t.inconsistent_edges;
      adj[fill[t.edge_faces[e].x]++] = {t.edge_faces[e].y, same};
      adj[fill[t.edge_faces[e].y]++] = {t.edge_faces[e].x, same};
    }
  }

  std::vector<std::uint8_t> flip(nf, 0);
  if (keep) return flip;
  std::vector<std::uint8_t> seen(nf, 0);
  std::vector<std::uint32_t> stack, members;
  std::vector<std::uint8_t> component_bad(t.component_count, 0);
  for (std::uint32_t seed = 0; seed < nf; ++seed) {
    if (seen[seed]) continue;
    members.clear();
    stack.assign(1, seed);
    seen[seed] = 1;
    while (!stack.empty()) {
      const std::uint32_t f = stack.back();
      stack.pop_back();
      members.push_back(f);
      for (std::uint32_t i = adj_start[f]; i < adj_start[f + 1]; ++i) {
        const auto [g, same] = adj[i];
        const std::uint8_t want = flip[f] ^ same;
        if (!seen[g]) {
          seen[g] = 1;
          flip[g] = want;
          stack.push_back(g);
        } else if (flip[g] != want) {
          component_bad[t.face_component[f]] = 1;
        }
      }
    }
    // A patch (faces reached across manifold edges) keeps the winding most of its faces had, unless it is a
    // whole closed component, which is turned outwards below.
    const std::size_t flips = std::count_if(members.begin(), members.end(), [&](auto f) { return flip[f]; });
    if (2 * flips > members.size())
      for (auto f : members) flip[f] ^= 1;
  }
  t.nonorientable_components = std::count(component_bad.begin(), component_bad.end(), 1);
  return flip;
}

// Interleaves the low 10 bits of x, y and z.
std::uint32_t morton3(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  auto spread = [](std::uint32_t v) {
    v &= 0x3FF;
    v = (v | (v << 16)) & 0x030000FF;
    v = (v | (v << 8)) & 0x0300F00F;
    v = (v | (v << 4)) & 0x030C30C3;
    v = (v | (v << 2)) & 0x09249249;
    return v;
  };
  return spread(x) | (spread(y) << 1) | (spread(z) << 2);
}

// Sorts the faces along a Morton curve through their centroids (within each part: the faces stay sorted by
// part) and numbers the vertices in order of first use by them, so faces that share an edge sit close
// together in memory: the per-view pass reads the front-facing flags of both faces of every edge, and
// scattered reads cost more than the arithmetic.
void order_spatially(MeshTopology& t) {
  const Bounds b = compute_bounds(t.positions);
  const glm::vec3 extent = glm::max(b.max - b.min, glm::vec3(1e-30f));
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys(t.triangles.size());
  for (std::size_t p = 0; p < t.parts.size(); ++p)
    parallel_for(std::size_t{t.parts[p].first_face}, std::size_t{t.parts[p].end_face()}, [&](std::size_t f) {
      const glm::uvec3 tri = t.triangles[f];
      const glm::vec3 c =
          ((t.positions[tri.x] + t.positions[tri.y] + t.positions[tri.z]) / 3.0f - b.min) / extent;
      const glm::uvec3 q = glm::uvec3(glm::clamp(c, 0.0f, 1.0f) * 1023.0f);
      keys[f] = {(std::uint64_t(p) << 32) | morton3(q.x, q.y, q.z), static_cast<std::uint32_t>(f)};
    });
  parallel_sort(keys.begin(), keys.end());
  std::vector<glm::uvec3> faces(t.triangles.size());
  std::vector<std::uint32_t> source_face(t.triangles.size()), source_vertex;
  std::vector<std::uint32_t> renumber(t.positions.size(), 0xFFFFFFFFu);
  std::vector<glm::vec3> positions;
  positions.reserve(t.positions.size());
  source_vertex.reserve(t.positions.size());
  const auto keep_vertex = [&](std::uint32_t v) {
    positions.push_back(t.positions[v]);
    source_vertex.push_back(t.source_vertex[v]);
  };
  for (std::size_t i = 0; i < keys.size(); ++i) {
    glm::uvec3 tri = t.triangles[keys[i].second];
    for (int k = 0; k < 3; ++k) {
      std::uint32_t& r = renumber[tri[k]];
      if (r == 0xFFFFFFFFu) r = static_cast<std::uint32_t>(positions.size()), keep_vertex(tri[k]);
      tri[k] = r;
    }
    faces[i] = tri;
    source_face[i] = t.source_face[keys[i].second];
  }
  for (std::uint32_t v = 0; v < renumber.size(); ++v)
    if (renumber[v] == 0xFFFFFFFFu) keep_vertex(v);  // unused vertices keep a place at the end
  t.triangles.swap(faces);
  t.positions.swap(positions);
  t.source_face.swap(source_face);
  t.source_vertex.swap(source_vertex);
}

}  // namespace

std::size_t MeshTopology::part_of(std::uint32_t f) const {
  return part_of_face(parts, f);
}

std::size_t MeshTopology::memory_bytes() const {
  auto bytes = [](const auto& v) { return v.size() * sizeof(v[0]); };
  return bytes(positions) + bytes(triangles) + bytes(face_normals) + bytes(face_offsets) +
         bytes(vertex_normals) + bytes(face_component) + bytes(edge_vertices) + bytes(edge_faces) +
         bytes(edge_cos_angle) + bytes(edge_convex) + bytes(incident_offsets) + bytes(incident_faces) +
         bytes(vertex_part) + bytes(part_radius) + bytes(source_face) + bytes(source_vertex) +
         bytes(corner_colors) + bytes(corner_uvs);
}

void update_geometry(MeshTopology& t) {
  const std::size_t nf = t.face_count(), nv = t.vertex_count(), ne = t.edge_count();
  t.face_normals.resize(nf);
  t.face_offsets.resize(nf);
  parallel_for(std::size_t{0}, nf, [&](std::size_t f) {
    const glm::vec3 a = t.positions[t.triangles[f].x], b = t.positions[t.triangles[f].y],
                    c = t.positions[t.triangles[f].z];
    const glm::dvec3 n = glm::cross(glm::dvec3(b - a), glm::dvec3(c - a));
    const double len = glm::length(n);
    t.face_normals[f] = len > 0 ? glm::vec3(n / len) : glm::vec3(0, 0, 1);
    t.face_offsets[f] = glm::dot(t.face_normals[f], (a + b + c) / 3.0f);
  });

  // Angle-weighted vertex normals (Thürmer and Wüthrich).
  std::vector<glm::dvec3> accum(nv, glm::dvec3(0.0));
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 p(t.positions[t.triangles[f][k]]), q(t.positions[t.triangles[f][(k + 1) % 3]]),
          r(t.positions[t.triangles[f][(k + 2) % 3]]);
      const glm::dvec3 u = glm::normalize(q - p), w = glm::normalize(r - p);
      const double angle = std::acos(std::clamp(glm::dot(u, w), -1.0, 1.0));
      accum[t.triangles[f][k]] += angle * glm::dvec3(t.face_normals[f]);
    }
  t.vertex_normals.resize(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    const double len = glm::length(accum[v]);
    t.vertex_normals[v] = len > 0 ? glm::vec3(accum[v] / len) : glm::vec3(0, 0, 1);
  }

  t.edge_cos_angle.assign(ne, 1.0f);
  t.edge_convex.assign(ne, 0);
  parallel_for(std::size_t{0}, ne, [&](std::size_t e) {
    const glm::uvec2 f = t.edge_faces[e];
    if (f.y >= kNonmanifoldEdge) return;
    t.edge_cos_angle[e] = std::clamp(glm::dot(t.face_normals[f.x], t.face_normals[f.y]), -1.0f, 1.0f);
    const glm::uvec3 tri = t.triangles[f.y];
    const glm::uvec2 ev = t.edge_vertices[e];
    const std::uint32_t far = (tri.x != ev.x && tri.x != ev.y)   ? tri.x
                              : (tri.y != ev.x && tri.y != ev.y) ? tri.y
                                                                 : tri.z;
    const glm::vec3 p = t.positions[ev.x];
    t.edge_convex[e] = glm::dot(t.face_normals[f.x], t.positions[far] - p) < 0.0f;
  });
}

namespace {

// Each part a surface of its own: a vertex two parts share becomes one for each, so no edge (and no crease
// or contour) runs from one part into another. Fills `positions` and `vertex_part` with the copies and
// rewrites `triangles` to them.
void split_parts(const Mesh& mesh, const std::vector<MeshPart>& parts, std::vector<glm::vec3>& positions,
                 std::vector<std::uint32_t>& vertex_part, std::vector<glm::uvec3>& triangles,
                 std::vector<std::uint32_t>& source_vertex) {
  triangles = mesh.triangles;
  std::vector<std::uint32_t> copy_of(mesh.positions.size()), stamp(mesh.positions.size(), 0);
  for (std::uint32_t p = 0; p < parts.size(); ++p)
    for (std::uint32_t f = parts[p].first_face; f < parts[p].end_face(); ++f)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t v = triangles[f][k];
        if (stamp[v] != p + 1) {
          stamp[v] = p + 1, copy_of[v] = static_cast<std::uint32_t>(positions.size());
          positions.push_back(mesh.positions[v]);
          vertex_part.push_back(p);
          source_vertex.push_back(v);
        }
        triangles[f][k] = copy_of[v];
      }
}

// Closed components (no boundary or non-manifold edge) are turned so that they enclose positive volume;
// `flip` (faces to turn so that each component is consistent) gains those turns, and every face it marks is
// turned.
void orient_closed_outwards(MeshTopology& t, std::vector<std::uint8_t>& flip, bool keep_orientation) {
  std::vector<std::uint8_t> open(t.component_count, 0);
  for (std::size_t e = 0; e < t.edge_count(); ++e)
    if (t.edge_faces[e].y >= kNonmanifoldEdge) open[t.face_component[t.edge_faces[e].x]] = 1;
  t.closed_component_count = std::count(open.begin(), open.end(), 0);
  if (keep_orientation) return;
  std::vector<double> volume(t.component_count, 0.0);
  for (std::size_t f = 0; f < t.face_count(); ++f) {
    const glm::dvec3 a(t.positions[t.triangles[f].x]), b(t.positions[t.triangles[f].y]),
        c(t.positions[t.triangles[f].z]);
    const double v = glm::dot(a, glm::cross(b, c));
    volume[t.face_component[f]] += flip[f] ? -v : v;
  }
  for (std::size_t f = 0; f < t.face_count(); ++f)
    if (!open[t.face_component[f]] && volume[t.face_component[f]] < 0) flip[f] ^= 1;
  for (std::size_t f = 0; f < t.face_count(); ++f)
    if (flip[f]) {
      std::swap(t.triangles[f].y, t.triangles[f].z);
      ++t.flipped_faces;
    }
}

// Each vertex's part, and each part's radius about the centre of its bounding box.
void find_part_extents(MeshTopology& t) {
  t.vertex_part.assign(t.vertex_count(), 0);
  std::vector<Bounds> box(t.parts.size(), Bounds{glm::vec3(1e30f), glm::vec3(-1e30f)});
  for (std::uint32_t p = 0; p < t.parts.size(); ++p)
    for (std::uint32_t f = t.parts[p].first_face; f < t.parts[p].end_face(); ++f)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t v = t.triangles[f][k];
        t.vertex_part[v] = p;
        box[p].min = glm::min(box[p].min, t.positions[v]), box[p].max = glm::max(box[p].max, t.positions[v]);
      }
  t.part_radius.assign(t.parts.size(), 0.0f);
  for (std::uint32_t v = 0; v < t.vertex_count(); ++v) {
    const std::uint32_t p = t.vertex_part[v];
    t.part_radius[p] = std::max(t.part_radius[p], glm::length(t.positions[v] - box[p].center()));
  }
}

// Each face corner's source vertex: the one of its source face at the same (welded, so exactly equal)
// position, whatever reordering and re-orienting did to the face's vertices.
void copy_corner_attributes(const Mesh& mesh, MeshTopology& t) {
  const bool colors = mesh.colors.size() == mesh.positions.size() && !mesh.colors.empty();
  const bool uvs = mesh.uvs.size() == mesh.positions.size() && !mesh.uvs.empty();
  t.textures = mesh.textures;
  if (!colors && !uvs) return;
  if (colors) t.corner_colors.resize(3 * t.face_count());
  if (uvs) t.corner_uvs.resize(3 * t.face_count());
  parallel_for(std::size_t{0}, t.face_count(), [&](std::size_t f) {
    const glm::uvec3 src = mesh.triangles[t.source_face[f]];
    for (int k = 0; k < 3; ++k) {
      std::uint32_t v = src[k];
      for (int j = 0; j < 3; ++j)
        if (mesh.positions[src[j]] == t.positions[t.triangles[f][k]]) v = src[j];
      if (colors) t.corner_colors[3 * f + k] = mesh.colors[v];
      if (uvs) t.corner_uvs[3 * f + k] = mesh.uvs[v];
    }
  });
}

}  // namespace

MeshTopology build_topology(const Mesh& mesh, const TopologyOptions& options) {
  MeshTopology t;
  t.source_triangles = mesh.triangles.size();
  t.parts = parts_of(mesh, part_stem(mesh.source));
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> vertex_part;
  std::vector<glm::uvec3> split_triangles;
  std::vector<std::uint32_t> split_source;  // per copy made by split_parts, the source vertex
  const bool split = t.parts.size() > 1;
  if (split) split_parts(mesh, t.parts, positions, vertex_part, split_triangles, split_source);
  const std::vector<glm::uvec3>& triangles = split ? split_triangles : mesh.triangles;
  const std::vector<std::uint32_t> remap =
      weld_by_position(split ? positions : mesh.positions, vertex_part, t.positions);
  t.source_vertex.assign(t.positions.size(), 0xFFFFFFFFu);
  for (std::uint32_t i = 0; i < remap.size(); ++i) {
    const std::uint32_t source = split ? split_source[i] : i;
    t.source_vertex[remap[i]] = std::min(t.source_vertex[remap[i]], source);
  }
  t.triangles.reserve(triangles.size());
  t.source_face.reserve(triangles.size());
  for (MeshPart& part : t.parts) {
    const std::uint32_t first = static_cast<std::uint32_t>(t.triangles.size());
    for (std::uint32_t f = part.first_face; f < part.end_face(); ++f) {
      const glm::uvec3 w(remap[triangles[f].x], remap[triangles[f].y], remap[triangles[f].z]);
      if (is_degenerate(w, t.positions)) {
        ++t.dropped_faces;
        continue;
      }
      t.triangles.push_back(w);
      t.source_face.push_back(f);
    }
    part.first_face = first;
    part.face_count = static_cast<std::uint32_t>(t.triangles.size()) - first;
  }
  if (t.triangles.size() >= kSpatialOrderFaces) order_spatially(t);

  std::vector<std::uint8_t> forward;
  build_edges(t, forward);
  std::vector<std::uint8_t> flip = orient(t, forward, options.keep_orientation);
  orient_closed_outwards(t, flip, options.keep_orientation);
  if (split) find_part_extents(t);
  update_geometry(t);
  copy_corner_attributes(mesh, t);
  return t;
}
}  // namespace airbrush
