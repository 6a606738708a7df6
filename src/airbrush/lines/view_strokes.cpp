#include "airbrush/lines/view_strokes.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "airbrush/lines/chains.h"
#include "airbrush/lines/curvature_lines.h"
#include "airbrush/lines/extract_lines.h"
#include "airbrush/lines/internal/stroke_emit.h"
#include "airbrush/lines/internal/view_chains.h"
#include "airbrush/lines/line_hierarchy.h"
#include "airbrush/lines/smooth_contours.h"

namespace airbrush {
namespace {

using detail::collect_chains;
using detail::kAhead;
using detail::MeshStroke;
using detail::Projector;
using detail::warm_weight;

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// Asks the memory for the positions and normals that contour point p is made from.
void prefetch_vertices(const MeshTopology& t, const ContourPoint& p) {
  for (std::uint32_t v : {p.edge.x, p.edge.y}) {
    __builtin_prefetch(&t.positions[v]);
    __builtin_prefetch(&t.vertex_normals[v]);
  }
}

// The dihedral cosine of the edge (a, b) of `t`, found among its sorted edges (1 if it is not an edge).
float edge_cosine(const MeshTopology& t, glm::uvec2 e) {
  const glm::uvec2 key(std::min(e.x, e.y), std::max(e.x, e.y));
  auto it = std::lower_bound(
      t.edge_vertices.begin(), t.edge_vertices.end(), key,
      [](const glm::uvec2& a, const glm::uvec2& b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  if (it == t.edge_vertices.end() || *it != key) return 1.0f;
  return t.edge_cos_angle[std::size_t(it - t.edge_vertices.begin())];
}

}  // namespace

float Stroke::screen_length() const {
  float len = 0.0f;
  for (std::size_t i = 1; i < points.size(); ++i)
    len += glm::length(glm::vec2(points[i]) - glm::vec2(points[i - 1]));
  if (closed && points.size() > 2) len += glm::length(glm::vec2(points.front()) - glm::vec2(points.back()));
  return len;
}

namespace {

std::uint32_t part_of_face(const MeshTopology& t, std::uint32_t face) {
  return t.parts.size() > 1 ? static_cast<std::uint32_t>(t.part_of(face)) : 0u;
}

// What every kind's chains are made with: the search over the mesh, the view, the settings, and where the
// chains go.
struct StrokeContext {
  const LineSearch& search;
  const StrokeCamera& camera;
  const StrokeSettings& settings;
  ViewStrokeScratch& sc;
  std::vector<MeshStroke>& chains_out;
  StrokeStats* stats;

  const MeshTopology& topology() const { return search.topology(); }
  bool wanted(StrokeKind k) const { return settings.kinds[static_cast<std::size_t>(k)]; }
  float warm(const glm::vec3& normal) const { return warm_weight(normal, camera.light, settings.warm_blend); }
};

// The smooth contour: its segments chained head to tail, warm by the interpolated normal.
void find_contour_chains(const StrokeContext& c) {
  const MeshTopology& t = c.topology();
  std::vector<ContourSegment>& segments = c.sc.segments;
  c.search.contours(c.camera.line_view, segments, c.sc.hierarchy);
  std::vector<ContourChain>& chains = c.sc.contour_chains;
  c.search.chain(segments, chains, c.sc.chain);
  collect_chains(
      chains.size(), StrokeKind::contour, c.chains_out, c.stats, [&](std::size_t ci, MeshStroke& m) {
        const ContourChain& chain = chains[ci];
        m.closed = chain.closed;
        if (!chain.segments.empty()) m.part = part_of_face(t, segments[chain.segments[0]].face);
        const std::size_t np = chain.points.size();
        m.positions.reserve(np);
        m.warm.reserve(np);
        for (std::size_t i = 0; i < std::min(kAhead, np); ++i) prefetch_vertices(t, chain.points[i]);
        for (std::size_t i = 0; i < np; ++i) {
          if (i + kAhead < np) prefetch_vertices(t, chain.points[i + kAhead]);
          const ContourPoint& p = chain.points[i];
          const glm::vec3 n = glm::mix(t.vertex_normals[p.edge.x], t.vertex_normals[p.edge.y], p.t);
          const float len = glm::length(n);
          m.positions.push_back(contour_position(t, p));
          m.warm.push_back(c.warm(len > 0.0f ? n / len : n));
        }
        if (c.settings.surface_points) m.anchors = chain.points;
        return true;
      });
}

// The polygonal kinds: silhouettes, boundaries, non-manifold edges and creases (kept by hysteresis), each
// kind's edges chained straight on through junctions.
void find_polygonal_chains(const StrokeContext& c) {
  const MeshTopology& t = c.topology();
  const bool creases = c.wanted(StrokeKind::ridge) || c.wanted(StrokeKind::valley);
  if (!(creases || c.wanted(StrokeKind::silhouette) || c.wanted(StrokeKind::boundary) ||
        c.wanted(StrokeKind::nonmanifold)))
    return;
  LineParams params;
  params.light = c.camera.light;
  params.crease_degrees = std::min(c.settings.crease_low_degrees, c.settings.crease_degrees);
  FeatureLines& lines = c.sc.feature_lines;
  c.search.lines(c.camera.line_view, params, lines, c.sc.hierarchy);
  const float strong_cosine = crease_cosine(c.settings.crease_degrees);
  struct Source {
    StrokeKind kind;
    std::vector<glm::uvec2> edges;
  };
  std::vector<Source> sources;
  if (c.wanted(StrokeKind::silhouette)) {
    Source s{StrokeKind::silhouette, lines[LineKind::contour_warm]};
    s.edges.insert(s.edges.end(), lines[LineKind::contour_cool].begin(), lines[LineKind::contour_cool].end());
    sources.push_back(std::move(s));
  }
  const std::pair<StrokeKind, LineKind> plain[] = {{StrokeKind::boundary, LineKind::boundary},
                                                   {StrokeKind::nonmanifold, LineKind::nonmanifold},
                                                   {StrokeKind::ridge, LineKind::ridge},
                                                   {StrokeKind::valley, LineKind::valley}};
  for (const auto& [kind, line_kind] : plain)
    if (c.wanted(kind)) sources.push_back({kind, lines[line_kind]});
  std::vector<EdgeChain>& chains = c.sc.edge_chains;
  for (const Source& s : sources) {
    chain_edges(s.edges, t.positions, chains);
    const bool crease = s.kind == StrokeKind::ridge || s.kind == StrokeKind::valley;
    collect_chains(chains.size(), s.kind, c.chains_out, c.stats, [&](std::size_t i, MeshStroke& m) {
      const EdgeChain& chain = chains[i];
      // Hysteresis: a crease chain (every edge of it >= the low angle) is kept where one edge reaches the
      // high one.
      if (crease && std::none_of(chain.edges.begin(), chain.edges.end(), [&](std::uint32_t e) {
            return edge_cosine(t, s.edges[e]) <= strong_cosine;
          }))
        return false;
      m.closed = chain.closed;
      if (!chain.vertices.empty()) m.part = t.part_of_vertex(chain.vertices[0]);
      for (std::uint32_t v : chain.vertices) {
        m.positions.push_back(t.positions[v]);
        m.warm.push_back(s.kind == StrokeKind::ridge    ? 1.0f
                         : s.kind == StrokeKind::valley ? 0.0f
                                                        : c.warm(t.vertex_normals[v]));
        if (c.settings.surface_points) m.anchors.push_back({{v, v}, 0.0f});
      }
      return true;
    });
  }
}

// Segments of a line from curvature (suggestive contours, curvature ridges or valleys) as chains of `kind`:
// chained undirected, faded in from `low` to `high` by their strength, and kept where a chain reaches `high`
// somewhere (hysteresis).
void find_faded_chains(const StrokeContext& c, StrokeKind kind, float low, float high) {
  const MeshTopology& t = c.topology();
  const std::vector<FadedSegment>& segments = c.sc.faded;
  std::vector<ContourSegment>& plain = c.sc.segments;
  std::vector<ContourChain>& chains = c.sc.contour_chains;
  plain.clear();
  for (const FadedSegment& f : segments) plain.push_back(f.segment);
  chain_contours(plain, chains, false);
  const float span = std::max(high - low, 1e-6f);
  collect_chains(chains.size(), kind, c.chains_out, c.stats, [&](std::size_t ci, MeshStroke& m) {
    const ContourChain& chain = chains[ci];
    float strongest = 0.0f;
    std::vector<float> strength(chain.points.size());
    for (std::size_t i = 0; i < chain.points.size(); ++i) {
      // The strength at point i: the start of segment i (its end, reversed), or the last segment's end.
      const bool last = i == chain.segments.size();
      const FadedSegment& f = segments[chain.segments[last ? i - 1 : i]];
      const bool at_to = last != bool(chain.reversed[last ? i - 1 : i]);
      strength[i] = at_to ? f.strength_to : f.strength_from;
      strongest = std::max(strongest, strength[i]);
    }
    if (strongest < high) return false;
    m.closed = chain.closed;
    if (!chain.segments.empty()) m.part = part_of_face(t, segments[chain.segments[0]].segment.face);
    for (std::size_t i = 0; i < chain.points.size(); ++i) {
      const ContourPoint& p = chain.points[i];
      const glm::vec3 n =
          glm::normalize(glm::mix(t.vertex_normals[p.edge.x], t.vertex_normals[p.edge.y], p.t));
      m.positions.push_back(contour_position(t, p));
      m.warm.push_back(kind == StrokeKind::curvature_ridge    ? 1.0f
                       : kind == StrokeKind::curvature_valley ? 0.0f
                                                              : c.warm(n));
      m.fade.push_back(std::clamp((strength[i] - low) / span, 0.0f, 1.0f));
    }
    if (c.settings.surface_points) m.anchors = chain.points;
    return true;
  });
}

// Suggestive contours and curvature ridges and valleys, from the mesh's curvature.
void find_curvature_chains(const StrokeContext& c, const MeshCurvature& curvature) {
  const MeshTopology& t = c.topology();
  const StrokeSettings& s = c.settings;
  const float radius = c.camera.radius;
  if (c.wanted(StrokeKind::suggestive)) {
    extract_suggestive_contours(t, curvature, c.camera.line_view, s.suggestive_threshold, radius, c.sc.faded);
    // Faded in from the threshold to twice it, as rtsc does.
    find_faded_chains(c, StrokeKind::suggestive, s.suggestive_threshold, 2.0f * s.suggestive_threshold);
  }
  const float low = std::min(s.curvature_low_threshold, s.curvature_threshold);
  for (const bool ridge : {true, false}) {
    const StrokeKind kind = ridge ? StrokeKind::curvature_ridge : StrokeKind::curvature_valley;
    if (!c.wanted(kind)) continue;
    extract_curvature_lines(t, curvature, c.camera.line_view, ridge, low, radius, c.sc.faded);
    find_faded_chains(c, kind, low, s.curvature_threshold);
  }
}

}  // namespace

bool needs_curvature(const StrokeSettings& settings) {
  return settings.kinds[static_cast<std::size_t>(StrokeKind::suggestive)] ||
         settings.kinds[static_cast<std::size_t>(StrokeKind::curvature_ridge)] ||
         settings.kinds[static_cast<std::size_t>(StrokeKind::curvature_valley)];
}

void find_view_chains(const LineSearch& search, const StrokeCamera& camera, const StrokeSettings& settings,
                      const MeshCurvature* curvature, std::vector<MeshStroke>& chains, StrokeStats* stats,
                      ViewStrokeScratch& scratch) {
  const StrokeContext context{search, camera, settings, scratch, chains, stats};
  if (context.wanted(StrokeKind::contour)) find_contour_chains(context);
  find_polygonal_chains(context);
  if (!needs_curvature(settings)) return;
  if (curvature) {
    find_curvature_chains(context, *curvature);
  } else {
    const MeshCurvature own = estimate_curvature(search.topology());
    find_curvature_chains(context, own);
  }
}

void build_view_strokes(const LineSearch& search, const StrokeCamera& camera, const StrokeSettings& settings,
                        const DepthRaster* depth, const MeshCurvature* curvature, std::vector<Stroke>& out,
                        StrokeStats* stats, ViewStrokeScratch* scratch,
                        const std::vector<std::uint32_t>* raster_parts) {
  ViewStrokeScratch local;
  ViewStrokeScratch& sc = scratch ? *scratch : local;
  out.clear();
  if (stats) *stats = StrokeStats{};
  std::vector<MeshStroke> chains;
  find_view_chains(search, camera, settings, curvature, chains, stats, sc);
  Projector proj(camera, depth, settings, search.topology());
  proj.set_raster_parts(raster_parts);
  detail::emit_all(chains, proj, settings, out, stats);
}

void find_view_strokes(const MeshData& mesh, const Camera& camera, const glm::vec3& light_eye,
                       const StrokeSettings& settings, const DepthRaster* depth, SearchMethod method,
                       std::vector<Stroke>& out, StrokeStats* stats, ViewStrokeScratch* scratch,
                       const std::vector<std::uint32_t>* raster_parts) {
  ViewStrokeScratch local;
  ViewStrokeScratch& sc = scratch ? *scratch : local;
  if (!depth) {
    const auto start = std::chrono::steady_clock::now();
    rasterize_figure_depth(mesh.topology(), camera, sc.depth);
    depth = &sc.depth;
    if (stats) stats->depth_raster_ms = ms_since(start);
  }
  const double raster_ms = stats ? stats->depth_raster_ms : 0.0;
  const auto start = std::chrono::steady_clock::now();
  build_view_strokes(mesh.search(method), stroke_camera(camera, light_eye), settings, depth,
                     needs_curvature(settings) ? &mesh.curvature() : nullptr, out, stats, &sc, raster_parts);
  if (stats) stats->depth_raster_ms = raster_ms, stats->strokes_ms = ms_since(start);
}

StrokeCamera stroke_camera(const Camera& camera, const glm::vec3& light_eye) {
  StrokeCamera sc;
  sc.view = camera.view;
  sc.projection = camera.projection;
  sc.width = camera.width, sc.height = camera.height;
  sc.line_view = camera.line_view();
  sc.light = camera.eye_to_mesh(light_eye);
  sc.radius = camera.radius;
  return sc;
}

}  // namespace airbrush
