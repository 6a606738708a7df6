#include "airbrush/lines/view_strokes.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "airbrush/lines/chains.h"
#include "airbrush/lines/curvature_lines.h"
#include "airbrush/lines/extract_lines.h"
#include "airbrush/lines/line_hierarchy.h"
#include "airbrush/lines/smooth_contours.h"

namespace airbrush {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// Visibility is sampled at least this often along a stroke on screen (pixels).
constexpr float kSampleSpacing = 1.0f;
// The passes over a chain's points read scattered vertices and depth pixels, and ask for those of the point
// this many ahead, so that the memory works on several at once (about 4% of the view's strokes' time on the
// dragon).
constexpr std::size_t kAhead = 16;

// Asks the memory for the positions and normals that contour point p is made from.
void prefetch_vertices(const MeshTopology& t, const ContourPoint& p) {
  for (std::uint32_t v : {p.edge.x, p.edge.y}) {
    __builtin_prefetch(&t.positions[v]);
    __builtin_prefetch(&t.vertex_normals[v]);
  }
}

float warm_weight(const glm::vec3& normal, const glm::vec3& light, float blend) {
  const float d = glm::dot(normal, light);
  if (!(blend > 0.0f)) return d > 0.0f ? 1.0f : 0.0f;
  const float t = std::clamp((d + blend) / (2.0f * blend), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// A chain in mesh space: positions and warm weights, before projection.
struct MeshStroke {
  StrokeKind kind;
  bool closed;
  std::uint32_t part = 0;  ///< the part of the mesh the chain lies on
  std::vector<glm::vec3> positions;
  std::vector<float> warm;
  std::vector<float> fade;  ///< empty: 1 everywhere
};

class Projector {
 public:
  // The depth tolerance scales with the framed radius, or for a figure of several parts with each part's
  // own size where that is smaller: an eye under its lid lies a little behind the skin, far less than the
  // whole figure's tolerance.
  Projector(const StrokeCamera& c, const DepthRaster* depth, const StrokeSettings& s, const MeshTopology& t)
      : c_(c), depth_(depth), tolerance_(s.depth_tolerance * c.radius) {
    orthographic_ = c.projection[3][3] == 1.0f;
    for (const float r : t.part_radius) part_tolerance_.push_back(s.depth_tolerance * std::min(c.radius, r));
  }

  // The tolerance of strokes on `part`.
  float tolerance(std::uint32_t part) const {
    return part < part_tolerance_.size() ? part_tolerance_[part] : tolerance_;
  }
  // How the depth raster numbers `part` (the raster may cover a larger figure than this mesh).
  std::uint32_t raster_part(std::uint32_t part) const {
    return raster_parts_ && part < raster_parts_->size() ? (*raster_parts_)[part] : part;
  }
  void set_raster_parts(const std::vector<std::uint32_t>* parts) { raster_parts_ = parts; }

  // (x, y, depth, warm) of p, or false where p lies behind the eye.
  bool project(const glm::vec3& p, float warm, glm::vec4& out) const {
    const glm::vec4 e = c_.view * glm::vec4(p, 1.0f);
    const glm::vec4 clip = c_.projection * e;
    if (!orthographic_ && !(clip.w > 1e-6f * c_.radius)) return false;
    const float inv_w = 1.0f / clip.w;
    out = glm::vec4((clip.x * inv_w * 0.5f + 0.5f) * float(c_.width),
                    (0.5f - clip.y * inv_w * 0.5f) * float(c_.height), -e.z, warm);
    return std::isfinite(out.x) && std::isfinite(out.y);
  }

  // The depth at pixel position (x, y), +infinity off the raster or where no surface is; NaN without one.
  float depth_at(const glm::vec2& q) const {
    if (!depth_) return std::numeric_limits<float>::quiet_NaN();
    const int x = int(std::floor(q.x)), y = int(std::floor(q.y));
    if (x < 0 || y < 0 || x >= depth_->width || y >= depth_->height) return DepthRaster::kEmpty;
    return depth_->at(x, y);
  }

  // Asks the memory for the depth around p, which visible(p) reads soon.
  void prefetch(const glm::vec4& p) const {
    if (!depth_) return;
    const int px = int(std::floor(p.x)), py = int(std::floor(p.y)), w = depth_->width;
    if (px < 1 || py < 1 || px >= w - 1 || py >= depth_->height - 1) return;
    const float* centre = depth_->depth.data() + std::size_t(py) * w + px;
    for (const float* row : {centre - w, centre, centre + w}) __builtin_prefetch(row);
  }

  // Visible unless the depth raster's farthest sample around the point lies in front of it by more than
  // the tolerance: at a contour the pixels beside it show what is behind, so it stays visible.
  // With a raster of parts, a neighbour of another part than the stroke's (`part`, as the raster numbers it)
  // gets no tolerance: the stroke is behind it.
  bool visible(const glm::vec4& p, float tolerance, std::uint32_t part) const {
    if (!depth_) return true;
    const int px = int(std::floor(p.x)), py = int(std::floor(p.y));
    const int w = depth_->width;
    // Nothing there beside the raster's border.
    if (px < 1 || py < 1 || px >= w - 1 || py >= depth_->height - 1) return true;
    const float needed = p.z - tolerance;  // visible where some neighbour's depth reaches this
    if (needed <= 0.0f) return true;
    const float* centre = depth_->depth.data() + std::size_t(py) * w + px;
    if (!depth_->part.empty()) {
      const std::uint32_t* parts = depth_->part.data() + std::size_t(py) * w + px;
      float reach = -std::numeric_limits<float>::infinity();
      for (const int row : {-w, 0, w})
        for (const int col : {-1, 0, 1})
          reach = std::max(reach, centre[row + col] + (parts[row + col] == part + 1 ? tolerance : 0.0f));
      return reach >= p.z;
    }
    // The farthest of the nine, without branches: which of them reaches is as good as random, and
    // mispredicted early exits cost more than the reads.
    float farthest = centre[-w - 1];
    for (const float* row : {centre - w, centre, centre + w})
      farthest = std::max({farthest, row[-1], row[0], row[1]});
    return farthest >= needed;
  }

 private:
  const StrokeCamera& c_;
  const DepthRaster* depth_;
  float tolerance_;
  std::vector<float> part_tolerance_;  ///< per part, for a figure of several
  const std::vector<std::uint32_t>* raster_parts_ = nullptr;
  bool orthographic_ = false;
};

// A projected point and its fade, as the split interpolates them.
struct Sample {
  glm::vec4 p;
  float fade;
};
Sample lerp(const Sample& a, const Sample& b, float t) {
  return {a.p + (b.p - a.p) * t, a.fade + (b.fade - a.fade) * t};
}

// A piece of one visibility under construction.
struct Piece {
  bool visible;
  std::vector<Sample> samples;
  bool closed = false;
  bool cut_start = false, cut_end = false;
};

// Splits one projected run (no point behind the eye) into pieces of one visibility. Visibility is sampled
// every kSampleSpacing pixels of the run's length on screen, from its start, and at its end; a piece ends
// half-way (in length) between the last sample of its visibility and the next. Samples by length rather
// than at every point: a dense mesh puts a contour point every half pixel or so, and the samples are most of
// the strokes' time. Hidden pieces get their samples only when `keep_hidden`.
void split_by_visibility(const std::vector<Sample>& run, bool closed, const Projector& proj, float tolerance,
                         std::uint32_t raster_part, bool keep_hidden, std::vector<Piece>& pieces,
                         std::vector<float>& along) {
  const std::size_t first_piece = pieces.size();
  const std::size_t n = run.size();
  const std::size_t segments = closed ? n : n - 1;
  auto add = [keep_hidden](Piece& piece, const Sample& x) {
    if (piece.visible || keep_hidden) piece.samples.push_back(x);
  };
  // along[i]: the length on screen from the run's start to the start of segment i (its end for i = segments).
  along.resize(segments + 1);
  along[0] = 0.0f;
  for (std::size_t i = 0; i < segments; ++i)
    along[i + 1] = along[i] + glm::length(glm::vec2(run[(i + 1) % n].p) - glm::vec2(run[i].p));
  const float total = along[segments];
  Piece current{proj.visible(run[0].p, tolerance, raster_part), {}};
  add(current, run[0]);
  float sampled = 0.0f;  // where the last sample was
  // Where sample `at` (inside segment i, or at its end) differs from the last: the cut half-way back, which
  // may lie in a segment before i, whose later points then move to the new piece.
  auto cut_before = [&](std::size_t i, float at, bool visible) {
    const float cut = 0.5f * (sampled + at);
    std::size_t j = i;
    while (j > 0 && along[j] > cut) --j;  // the segment that holds the cut
    const std::size_t moved = i - j;      // points j + 1 .. i, already in `current`
    if (current.visible || keep_hidden) current.samples.resize(current.samples.size() - moved);
    const float len = along[j + 1] - along[j];
    const Sample x =
        lerp(run[j], run[(j + 1) % n], len > 0.0f ? std::clamp((cut - along[j]) / len, 0.0f, 1.0f) : 0.0f);
    add(current, x);
    current.cut_end = true;
    pieces.push_back(std::move(current));
    current = Piece{visible, {}};
    add(current, x);
    current.cut_start = true;
    for (std::size_t k = j + 1; k <= i; ++k) add(current, run[k]);
  };
  float next = kSampleSpacing;
  for (std::size_t i = 0; i < segments; ++i) {
    if (i + kAhead < n) proj.prefetch(run[i + kAhead].p);
    const Sample& a = run[i];
    const Sample& b = run[(i + 1) % n];
    const float start = along[i], end = along[i + 1];
    // The samples inside this segment; the run's end is sampled below, exactly at its last point.
    for (; next <= end && next < total; next += kSampleSpacing) {
      const Sample here = lerp(a, b, (next - start) / (end - start));
      const bool vis = proj.visible(here.p, tolerance, raster_part);
      if (vis != current.visible) cut_before(i, next, vis);
      sampled = next;
    }
    if (i + 1 == segments) {
      const bool vis = proj.visible(b.p, tolerance, raster_part);
      if (vis != current.visible) cut_before(i, total, vis);
    }
    add(current, b);
  }
  if (closed && pieces.size() == first_piece) {
    if (!current.samples.empty()) current.samples.pop_back();  // back at the start
    current.closed = true;
    pieces.push_back(std::move(current));
    return;
  }
  if (closed && current.visible == pieces[first_piece].visible) {
    // The loop's last piece runs on into its first: one piece.
    Piece& head = pieces[first_piece];
    if (!head.samples.empty())
      current.samples.insert(current.samples.end(), head.samples.begin() + 1, head.samples.end());
    current.cut_end = head.cut_end;
    head = std::move(current);
    return;
  }
  pieces.push_back(std::move(current));
}

// Drops repeated positions (a contour through a vertex where g is 0 meets it along several edges), and a
// closed chain's last point where it repeats the first.
void drop_repeats(MeshStroke& m) {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    if (kept == 0 || m.positions[i] != m.positions[kept - 1]) {
      m.positions[kept] = m.positions[i];
      m.warm[kept] = m.warm[i];
      if (!m.fade.empty()) m.fade[kept] = m.fade[i];
      ++kept;
    }
  while (m.closed && kept > 1 && m.positions[kept - 1] == m.positions[0]) --kept;
  m.positions.resize(kept);
  m.warm.resize(kept);
  if (!m.fade.empty()) m.fade.resize(kept);
}

// The side of the stroke on screen where the surface lies: +1 left, -1 right (seen along it, y down), by a
// vote along it of which side's depth, two pixels out, is nearer; 0 without a depth raster.
int inside_side(const Stroke& s, const Projector& proj) {
  // A vote every kVoteSpacing pixels along the stroke (each costs two scattered depth reads): dense meshes
  // put several points in a pixel, and one vote a few pixels decides the side as surely.
  constexpr float kVoteSpacing = 3.0f;
  int votes = 0;
  float since_vote = kVoteSpacing;  // the first segment votes
  for (std::size_t i = 0; i + 1 < s.points.size(); ++i) {
    const glm::vec2 a(s.points[i]), b(s.points[i + 1]);
    const float len = glm::length(b - a);
    if (!(len > 0.0f)) continue;
    since_vote += len;
    if (since_vote < kVoteSpacing) continue;
    since_vote = 0.0f;
    const glm::vec2 mid = 0.5f * (a + b), left = glm::vec2((b - a).y, -(b - a).x) / len;  // y down
    const float dl = proj.depth_at(mid + 2.0f * left), dr = proj.depth_at(mid - 2.0f * left);
    if (std::isnan(dl)) return 0;
    votes += dl < dr ? 1 : dr < dl ? -1 : 0;
  }
  return votes > 0 ? 1 : votes < 0 ? -1 : 0;
}

void emit(MeshStroke& m, const Projector& proj, const StrokeSettings& settings, std::vector<Stroke>& out,
          StrokeStats* stats) {
  drop_repeats(m);
  if (m.closed && m.positions.size() < 3) m.closed = false;
  // Runs of points in front of the eye; a closed chain stays closed only if every point is.
  std::vector<std::vector<Sample>> runs(1);
  runs.back().reserve(m.positions.size());
  bool all = true;
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    glm::vec4 p;
    if (proj.project(m.positions[i], m.warm[i], p)) {
      runs.back().push_back({p, m.fade.empty() ? 1.0f : m.fade[i]});
    } else {
      all = false;
      if (!runs.back().empty()) runs.emplace_back();
    }
  }
  std::vector<Piece> pieces;
  std::vector<float> along;
  for (const std::vector<Sample>& run : runs)
    if (run.size() >= 2)
      split_by_visibility(run, m.closed && all, proj, proj.tolerance(m.part), proj.raster_part(m.part),
                          settings.keep_hidden, pieces, along);
  for (Piece& piece : pieces) {
    if (!piece.visible && !settings.keep_hidden) continue;
    Stroke s{m.kind, piece.closed, piece.visible, piece.cut_start, piece.cut_end, {}, {}};
    s.part = m.part;
    s.points.reserve(piece.samples.size());
    for (const Sample& x : piece.samples) s.points.push_back(x.p);
    if (s.screen_length() < settings.min_length_pixels) {
      if (s.visible && stats) ++stats->dropped_short;
      continue;
    }
    if (!m.fade.empty()) {
      s.fade.reserve(piece.samples.size());
      for (const Sample& x : piece.samples) s.fade.push_back(x.fade);
    }
    if (s.visible && stats) ++stats->strokes[static_cast<std::size_t>(m.kind)];
    if (m.kind == StrokeKind::contour || m.kind == StrokeKind::silhouette) s.inside = inside_side(s, proj);
    out.push_back(std::move(s));
  }
}

// Builds (make(i, m) fills chain i's MeshStroke, or returns false to skip it) and emits n chains in
// parallel, appending their strokes in chain order and adding up their counts.
template <class Make>
void emit_chains(std::size_t n, StrokeKind kind, const Projector& proj, const StrokeSettings& settings,
                 std::vector<Stroke>& out, StrokeStats* stats, Make&& make) {
  std::vector<std::vector<Stroke>> per(n);
  std::vector<StrokeStats> counts(n);
  parallel_for(std::size_t{0}, n, [&](std::size_t i) {
    MeshStroke m{kind, false, 0, {}, {}, {}};
    if (!make(i, m)) return;
    ++counts[i].chains[static_cast<std::size_t>(kind)];
    emit(m, proj, settings, per[i], &counts[i]);
  });
  for (std::size_t i = 0; i < n; ++i) {
    out.insert(out.end(), std::make_move_iterator(per[i].begin()), std::make_move_iterator(per[i].end()));
    if (!stats) continue;
    for (std::size_t k = 0; k < kStrokeKindCount; ++k) {
      stats->chains[k] += counts[i].chains[k];
      stats->strokes[k] += counts[i].strokes[k];
    }
    stats->dropped_short += counts[i].dropped_short;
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

// What every kind's strokes are made with: the search over the mesh, the view, the settings, and where the
// strokes go.
struct StrokeContext {
  const LineSearch& search;
  const StrokeCamera& camera;
  const StrokeSettings& settings;
  const Projector& proj;
  ViewStrokeScratch& sc;
  std::vector<Stroke>& out;
  StrokeStats* stats;

  const MeshTopology& topology() const { return search.topology(); }
  bool wanted(StrokeKind k) const { return settings.kinds[static_cast<std::size_t>(k)]; }
  float warm(const glm::vec3& normal) const { return warm_weight(normal, camera.light, settings.warm_blend); }
};

// The smooth contour: its segments chained head to tail, warm by the interpolated normal.
void contour_strokes(const StrokeContext& c) {
  const MeshTopology& t = c.topology();
  std::vector<ContourSegment>& segments = c.sc.segments;
  c.search.contours(c.camera.line_view, segments, c.sc.hierarchy);
  std::vector<ContourChain>& chains = c.sc.contour_chains;
  c.search.chain(segments, chains, c.sc.chain);
  emit_chains(chains.size(), StrokeKind::contour, c.proj, c.settings, c.out, c.stats,
              [&](std::size_t ci, MeshStroke& m) {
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
                return true;
              });
}

// The polygonal kinds: silhouettes, boundaries, non-manifold edges and creases (kept by hysteresis), each
// kind's edges chained straight on through junctions.
void polygonal_strokes(const StrokeContext& c) {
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
    Source s{StrokeKind::silhouette, lines[LineKind::silhouette_warm]};
    s.edges.insert(s.edges.end(), lines[LineKind::silhouette_cool].begin(),
                   lines[LineKind::silhouette_cool].end());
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
    emit_chains(chains.size(), s.kind, c.proj, c.settings, c.out, c.stats, [&](std::size_t i, MeshStroke& m) {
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
      }
      return true;
    });
  }
}

// Segments of a line from curvature (suggestive contours, curvature ridges or valleys) as strokes of `kind`:
// chained undirected, faded in from `low` to `high` by their strength, and kept where a chain reaches `high`
// somewhere (hysteresis).
void faded_strokes(const StrokeContext& c, StrokeKind kind, float low, float high) {
  const MeshTopology& t = c.topology();
  const std::vector<FadedSegment>& segments = c.sc.faded;
  std::vector<ContourSegment>& plain = c.sc.segments;
  std::vector<ContourChain>& chains = c.sc.contour_chains;
  plain.clear();
  for (const FadedSegment& f : segments) plain.push_back(f.segment);
  chain_contours(plain, chains, false);
  const float span = std::max(high - low, 1e-6f);
  emit_chains(chains.size(), kind, c.proj, c.settings, c.out, c.stats, [&](std::size_t ci, MeshStroke& m) {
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
    return true;
  });
}

// Suggestive contours and curvature ridges and valleys, from the mesh's curvature.
void curvature_strokes(const StrokeContext& c, const MeshCurvature& curvature) {
  const MeshTopology& t = c.topology();
  const StrokeSettings& s = c.settings;
  const float radius = c.camera.radius;
  if (c.wanted(StrokeKind::suggestive)) {
    extract_suggestive_contours(t, curvature, c.camera.line_view, s.suggestive_threshold, radius, c.sc.faded);
    // Faded in from the threshold to twice it, as rtsc does.
    faded_strokes(c, StrokeKind::suggestive, s.suggestive_threshold, 2.0f * s.suggestive_threshold);
  }
  const float low = std::min(s.curvature_low_threshold, s.curvature_threshold);
  for (const bool ridge : {true, false}) {
    const StrokeKind kind = ridge ? StrokeKind::curvature_ridge : StrokeKind::curvature_valley;
    if (!c.wanted(kind)) continue;
    extract_curvature_lines(t, curvature, c.camera.line_view, ridge, low, radius, c.sc.faded);
    faded_strokes(c, kind, low, s.curvature_threshold);
  }
}

}  // namespace

bool needs_curvature(const StrokeSettings& settings) {
  return settings.kinds[static_cast<std::size_t>(StrokeKind::suggestive)] ||
         settings.kinds[static_cast<std::size_t>(StrokeKind::curvature_ridge)] ||
         settings.kinds[static_cast<std::size_t>(StrokeKind::curvature_valley)];
}

void build_view_strokes(const LineSearch& search, const StrokeCamera& camera, const StrokeSettings& settings,
                        const DepthRaster* depth, const MeshCurvature* curvature, std::vector<Stroke>& out,
                        StrokeStats* stats, ViewStrokeScratch* scratch,
                        const std::vector<std::uint32_t>* raster_parts) {
  ViewStrokeScratch local;
  ViewStrokeScratch& sc = scratch ? *scratch : local;
  out.clear();
  if (stats) *stats = StrokeStats{};
  Projector proj(camera, depth, settings, search.topology());
  proj.set_raster_parts(raster_parts);
  const StrokeContext context{search, camera, settings, proj, sc, out, stats};
  if (context.wanted(StrokeKind::contour)) contour_strokes(context);
  polygonal_strokes(context);
  if (!needs_curvature(settings)) return;
  if (curvature) {
    curvature_strokes(context, *curvature);
  } else {
    const MeshCurvature own = estimate_curvature(search.topology());
    curvature_strokes(context, own);
  }
}

void rasterize_figure_depth(const MeshTopology& t, const Camera& camera, DepthRaster& out) {
  // A figure of several parts keeps each pixel's part, so that a part hides the strokes of another.
  std::vector<std::uint32_t> face_part;
  if (t.parts.size() > 1) {
    face_part.resize(t.face_count());
    for (std::uint32_t p = 0; p < t.parts.size(); ++p)
      std::fill(face_part.begin() + t.parts[p].first_face, face_part.begin() + t.parts[p].end_face(), p);
  }
  rasterize_depth(t.positions, t.triangles, camera.view, camera.projection, camera.width, camera.height, out,
                  face_part.empty() ? nullptr : &face_part);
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

void find_figure_strokes(const MeshData& mesh, const Camera& camera, const glm::vec3& light_eye,
                         const std::vector<StrokeSettings>& settings,
                         const std::vector<std::uint32_t>& settings_of_part, const DepthRaster* depth,
                         SearchMethod method, std::vector<Stroke>& out, StrokeStats* stats,
                         ViewStrokeScratch* scratch) {
  ViewStrokeScratch local;
  ViewStrokeScratch& sc = scratch ? *scratch : local;
  const MeshTopology& t = mesh.topology();
  const auto start = std::chrono::steady_clock::now();
  if (!depth) {
    rasterize_figure_depth(t, camera, sc.depth);
    depth = &sc.depth;
  }
  const double raster_ms = ms_since(start);
  out.clear();
  StrokeStats total;
  std::vector<Stroke> found;
  for (std::uint32_t s = 0; s < settings.size(); ++s) {
    std::vector<bool> keep(t.parts.size(), false);
    std::vector<std::uint32_t> part_in_figure;
    for (std::uint32_t p = 0; p < t.parts.size(); ++p)
      if ((p < settings_of_part.size() ? settings_of_part[p] : 0u) == s)
        keep[p] = true, part_in_figure.push_back(p);
    if (part_in_figure.empty()) continue;
    StrokeStats part_stats;
    find_view_strokes(*mesh.with_parts(keep), camera, light_eye, settings[s], depth, method, found,
                      &part_stats, &sc, &part_in_figure);
    for (Stroke& stroke : found) {
      stroke.part = part_in_figure[stroke.part];
      out.push_back(std::move(stroke));
    }
    for (std::size_t k = 0; k < kStrokeKindCount; ++k)
      total.chains[k] += part_stats.chains[k], total.strokes[k] += part_stats.strokes[k];
    total.dropped_short += part_stats.dropped_short;
  }
  if (stats) {
    *stats = total;
    stats->depth_raster_ms = raster_ms;
    stats->strokes_ms = ms_since(start) - raster_ms;
  }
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
