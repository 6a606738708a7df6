#include "airbrush/lines/figure_strokes.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstring>
#include <map>
#include <unordered_map>

#include "airbrush/core/error.h"
#include "airbrush/lines/internal/stroke_emit.h"
#include "airbrush/lines/internal/view_chains.h"
#include "airbrush/lines/intersections.h"

namespace airbrush {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

bool wants(const StrokeSettings& s, StrokeKind k) {
  return s.kinds[static_cast<std::size_t>(k)];
}

// The curves where the figure's parts cross, as chains of the settings of their first part, where those
// ask for intersection lines (projected and tested for visibility like any stroke, against the pixels of
// both parts): one list per settings.
std::vector<std::vector<detail::MeshStroke>> intersection_chains(
    const MeshData& mesh, const StrokeCamera& sc, const std::vector<StrokeSettings>& settings,
    const std::vector<std::uint32_t>& settings_of_part, StrokeStats& stats) {
  std::vector<std::vector<detail::MeshStroke>> chains(settings.size());
  const auto settings_of = [&](std::uint32_t part) {
    return part < settings_of_part.size() ? settings_of_part[part] : 0u;
  };
  bool self = false, any = false;
  for (const StrokeSettings& s : settings)
    if (wants(s, StrokeKind::intersection)) any = true, self = self || s.self_intersections;
  if (!any) return chains;
  const std::vector<SpaceCurve>& curves = mesh.intersection_curves(self);
  for (std::uint32_t s = 0; s < settings.size(); ++s) {
    if (!wants(settings[s], StrokeKind::intersection)) continue;
    std::vector<const SpaceCurve*> mine;
    for (const SpaceCurve& c : curves)
      if (settings_of(c.part) == s && (settings[s].self_intersections || c.part != c.other_part))
        mine.push_back(&c);
    detail::collect_chains(mine.size(), StrokeKind::intersection, chains[s], &stats,
                           [&](std::size_t i, detail::MeshStroke& m) {
                             const SpaceCurve& c = *mine[i];
                             m.closed = c.closed, m.part = c.part, m.positions = c.points;
                             for (const glm::vec3& n : c.normals)
                               m.warm.push_back(detail::warm_weight(n, sc.light, settings[s].warm_blend));
                             return true;
                           });
  }
  return chains;
}

// The surface points of strokes found on `subset` (some of the figure's parts, numbered afresh) in the
// figure's own vertex numbers, matched by position: the subset's vertices are the figure's, copied.
void renumber_surface_points(const MeshData& subset, const MeshData& figure, std::vector<Stroke>& strokes) {
  const auto key = [](const glm::vec3& p) {
    std::array<std::uint32_t, 3> bits;
    std::memcpy(bits.data(), &p, sizeof bits);
    return (std::uint64_t(bits[0]) * 0x9E3779B97F4A7C15ull) ^ (std::uint64_t(bits[1]) << 21) ^ bits[2];
  };
  std::unordered_multimap<std::uint64_t, std::uint32_t> by_position;
  const std::vector<glm::vec3>& positions = figure.topology().positions;
  for (std::uint32_t v = 0; v < positions.size(); ++v) by_position.emplace(key(positions[v]), v);
  const std::vector<glm::vec3>& own = subset.topology().positions;
  std::vector<std::uint32_t> in_figure(own.size(), 0);
  for (std::uint32_t v = 0; v < own.size(); ++v) {
    const auto [lo, hi] = by_position.equal_range(key(own[v]));
    for (auto it = lo; it != hi; ++it)
      if (positions[it->second] == own[v]) {
        in_figure[v] = it->second;
        break;
      }
  }
  for (Stroke& s : strokes)
    for (SurfacePoint& p : s.surface)
      for (std::uint32_t& v : p.vertex) v = in_figure[v];
}

}  // namespace

// One settings' parts of the figure, their mesh, and the chains found on it.
struct FigureStrokeSearch::Group {
  std::uint32_t settings = 0;
  std::shared_ptr<const MeshData> subset;
  std::vector<std::uint32_t> part_in_figure;  ///< the figure's part of each of the subset's
  std::vector<detail::MeshStroke> chains;
};

struct FigureStrokeSearch::State {
  const MeshData* mesh = nullptr;
  Camera camera;
  StrokeCamera stroke_camera;
  std::vector<StrokeSettings> settings;
  std::vector<std::uint32_t> settings_of_part;
  std::vector<Group> groups;
  std::vector<std::vector<detail::MeshStroke>> intersections;  ///< per settings
  StrokeStats chain_counts;
  double search_ms = 0.0;
  bool searched = false;
};

FigureStrokeSearch::FigureStrokeSearch() : state_(std::make_unique<State>()) {}
FigureStrokeSearch::~FigureStrokeSearch() = default;

void FigureStrokeSearch::search(const MeshData& mesh, const Camera& camera, const glm::vec3& light_eye,
                                const std::vector<StrokeSettings>& settings,
                                const std::vector<std::uint32_t>& settings_of_part, SearchMethod method,
                                ViewStrokeScratch* scratch) {
  const auto start = std::chrono::steady_clock::now();
  ViewStrokeScratch local;
  ViewStrokeScratch& sc = scratch ? *scratch : local;
  State& st = *state_;
  st.mesh = &mesh, st.camera = camera, st.stroke_camera = stroke_camera(camera, light_eye);
  st.settings = settings, st.settings_of_part = settings_of_part;
  st.chain_counts = StrokeStats{};
  const MeshTopology& t = mesh.topology();
  std::size_t used = 0;
  for (std::uint32_t s = 0; s < settings.size(); ++s) {
    std::vector<bool> keep(t.parts.size(), false);
    std::vector<std::uint32_t> part_in_figure;
    for (std::uint32_t p = 0; p < t.parts.size(); ++p)
      if ((p < settings_of_part.size() ? settings_of_part[p] : 0u) == s)
        keep[p] = true, part_in_figure.push_back(p);
    if (part_in_figure.empty()) continue;
    if (st.groups.size() <= used) st.groups.emplace_back();
    Group& g = st.groups[used++];
    g.settings = s, g.subset = mesh.with_parts(keep), g.part_in_figure = std::move(part_in_figure);
    g.chains.clear();
    const MeshData& subset = *g.subset;
    find_view_chains(subset.search(method), st.stroke_camera, settings[s],
                     needs_curvature(settings[s]) ? &subset.curvature() : nullptr, g.chains, &st.chain_counts,
                     sc);
  }
  st.groups.resize(used);
  st.intersections = intersection_chains(mesh, st.stroke_camera, settings, settings_of_part, st.chain_counts);
  st.search_ms = ms_since(start);
  st.searched = true;
}

void FigureStrokeSearch::strokes(const DepthRaster* depth, std::vector<Stroke>& out, StrokeStats* stats,
                                 ViewStrokeScratch* scratch) {
  State& st = *state_;
  if (!st.searched) throw Error("strokes", "no chains: search() first", Error::Kind::internal);
  st.searched = false;
  const MeshData& mesh = *st.mesh;
  const auto start = std::chrono::steady_clock::now();
  ViewStrokeScratch local;
  ViewStrokeScratch& sc = scratch ? *scratch : local;
  if (!depth) {
    rasterize_figure_depth(mesh.topology(), st.camera, sc.depth);
    depth = &sc.depth;
  }
  const double raster_ms = ms_since(start);
  out.clear();
  StrokeStats total = st.chain_counts;
  std::vector<Stroke> found;
  for (Group& g : st.groups) {
    const StrokeSettings& settings = st.settings[g.settings];
    detail::Projector proj(st.stroke_camera, depth, settings, g.subset->topology());
    proj.set_raster_parts(&g.part_in_figure);
    found.clear();
    detail::emit_all(g.chains, proj, settings, found, &total);
    if (settings.surface_points && g.subset.get() != &mesh) renumber_surface_points(*g.subset, mesh, found);
    for (Stroke& stroke : found) {
      stroke.part = g.part_in_figure[stroke.part];
      out.push_back(std::move(stroke));
    }
  }
  for (std::uint32_t s = 0; s < st.intersections.size(); ++s) {
    const detail::Projector proj(st.stroke_camera, depth, st.settings[s], mesh.topology());
    detail::emit_all(st.intersections[s], proj, st.settings[s], out, &total, true);
  }
  // Where parts meet on screen, from the raster's parts, as strokes of the nearer part's settings.
  if (!depth->part.empty())
    for (std::uint32_t s = 0; s < st.settings.size(); ++s) {
      if (!wants(st.settings[s], StrokeKind::part_boundary)) continue;
      std::vector<Stroke> edges;
      part_boundary_strokes(*depth, 2.0f * st.settings[s].depth_tolerance * st.camera.radius,
                            st.settings[s].min_length_pixels, edges);
      for (Stroke& e : edges) {
        if ((e.part < st.settings_of_part.size() ? st.settings_of_part[e.part] : 0u) != s) continue;
        ++total.strokes[static_cast<std::size_t>(StrokeKind::part_boundary)];
        out.push_back(std::move(e));
      }
    }
  if (stats) {
    *stats = total;
    stats->depth_raster_ms = raster_ms;
    stats->strokes_ms = st.search_ms + ms_since(start) - raster_ms;
  }
}

void find_figure_strokes(const MeshData& mesh, const Camera& camera, const glm::vec3& light_eye,
                         const std::vector<StrokeSettings>& settings,
                         const std::vector<std::uint32_t>& settings_of_part, const DepthRaster* depth,
                         SearchMethod method, std::vector<Stroke>& out, StrokeStats* stats,
                         ViewStrokeScratch* scratch) {
  FigureStrokeSearch search;
  search.search(mesh, camera, light_eye, settings, settings_of_part, method, scratch);
  search.strokes(depth, out, stats, scratch);
}

namespace {

// A corner of the pixel grid: x and y from 0 to width and height.
using PixelCorner = std::pair<int, int>;

struct BoundaryEdge {
  PixelCorner a, b;
  float depth;
  std::uint32_t part;  ///< the nearer part's index
};

}  // namespace

void part_boundary_strokes(const DepthRaster& depth, float tolerance, float min_length_pixels,
                           std::vector<Stroke>& out) {
  out.clear();
  if (depth.part.empty()) return;
  const int w = depth.width, h = depth.height;
  std::vector<BoundaryEdge> edges;
  // Between pixel (x, y) and its neighbour to the right or below: an edge along their shared side.
  const auto consider = [&](int x0, int y0, int x1, int y1, PixelCorner a, PixelCorner b) {
    const std::size_t i = std::size_t(y0) * w + x0, j = std::size_t(y1) * w + x1;
    const std::uint32_t pi = depth.part[i], pj = depth.part[j];
    if (pi == 0 || pj == 0 || pi == pj) return;
    const float di = depth.depth[i], dj = depth.depth[j];
    if (!(std::abs(di - dj) <= tolerance)) return;  // one hides the other: its contour draws that
    edges.push_back({a, b, std::min(di, dj), (di <= dj ? pi : pj) - 1});
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (x + 1 < w) consider(x, y, x + 1, y, {x + 1, y}, {x + 1, y + 1});
      if (y + 1 < h) consider(x, y, x, y + 1, {x, y + 1}, {x + 1, y + 1});
    }
  // Chain the edges through corners where exactly two meet (of one part).
  std::map<PixelCorner, std::vector<std::uint32_t>> at;
  for (std::uint32_t e = 0; e < edges.size(); ++e) at[edges[e].a].push_back(e), at[edges[e].b].push_back(e);
  std::vector<std::uint8_t> used(edges.size(), 0);
  const auto other_end = [&](std::uint32_t e, const PixelCorner& c) {
    return edges[e].a == c ? edges[e].b : edges[e].a;
  };
  const auto next_at = [&](const PixelCorner& c, std::uint32_t from) -> std::int64_t {
    const auto& list = at[c];
    if (list.size() != 2) return -1;
    const std::uint32_t n = list[0] == from ? list[1] : list[0];
    return edges[n].part == edges[from].part && !used[n] ? std::int64_t(n) : std::int64_t(-1);
  };
  for (std::uint32_t seed = 0; seed < edges.size(); ++seed) {
    if (used[seed]) continue;
    // Back to the chain's start, then along it.
    std::uint32_t first = seed;
    PixelCorner start = edges[seed].a;
    for (std::size_t steps = 0; steps < edges.size(); ++steps) {
      const std::int64_t prev = next_at(start, first);
      if (prev < 0 || prev == seed) break;
      start = other_end(static_cast<std::uint32_t>(prev), start), first = static_cast<std::uint32_t>(prev);
    }
    std::vector<glm::vec2> corners{glm::vec2(start.first, start.second)};
    std::vector<float> depths;
    PixelCorner here = start;
    std::uint32_t e = first;
    bool closed = false;
    for (std::size_t steps = 0; steps < edges.size(); ++steps) {
      used[e] = 1;
      depths.push_back(edges[e].depth);
      here = other_end(e, here);
      corners.emplace_back(here.first, here.second);
      if (here == start) {
        closed = true;
        break;
      }
      const std::int64_t next = next_at(here, e);
      if (next < 0) break;
      e = static_cast<std::uint32_t>(next);
    }
    // The mid-points of the unit edges (no stair steps), smoothed once along the chain.
    const std::size_t n = depths.size();
    std::vector<glm::vec2> mid(n);
    for (std::size_t i = 0; i < n; ++i) mid[i] = 0.5f * (corners[i] + corners[i + 1]);
    Stroke s;
    s.kind = StrokeKind::part_boundary;
    s.closed = closed && n > 2;
    s.part = edges[first].part;
    for (std::size_t i = 0; i < n; ++i) {
      const bool ends = !s.closed && (i == 0 || i + 1 == n);
      const glm::vec2 prev = mid[s.closed ? (i + n - 1) % n : std::max<std::size_t>(i, 1) - 1];
      const glm::vec2 next = mid[s.closed ? (i + 1) % n : std::min(i + 1, n - 1)];
      const glm::vec2 p = ends ? mid[i] : 0.25f * prev + 0.5f * mid[i] + 0.25f * next;
      s.points.emplace_back(p.x, p.y, depths[i], 0.5f);
    }
    if (s.points.size() >= 2 && s.screen_length() >= min_length_pixels) out.push_back(std::move(s));
  }
}

}  // namespace airbrush
