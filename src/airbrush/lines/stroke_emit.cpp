#include "airbrush/lines/internal/stroke_emit.h"

namespace airbrush::detail {
namespace {

// A projected point, its fade and where it lies along the chain (an index into its positions, fractional
// between them), as the split interpolates them.
struct Sample {
  glm::vec4 p;
  float fade;
  float at;
};
Sample lerp(const Sample& a, const Sample& b, float t) {
  return {a.p + (b.p - a.p) * t, a.fade + (b.fade - a.fade) * t, a.at + (b.at - a.at) * t};
}

// The sample after run[i], for a closed run's last segment the first again, `at` counted on past the end so
// that points between them interpolate it.
Sample after(const std::vector<Sample>& run, std::size_t i) {
  if (i + 1 < run.size()) return run[i + 1];
  Sample b = run[0];
  b.at = run[i].at + 1.0f;
  return b;
}

// The point `at` along a chain with `anchors` (closed: `at` taken modulo their count) as a mix of vertices.
SurfacePoint surface_point(const std::vector<ContourPoint>& anchors, float at) {
  const std::size_t n = anchors.size();
  const float whole = std::floor(at);
  const float f = at - whole;
  const std::size_t i = static_cast<std::size_t>(whole) % n;
  const ContourPoint& a = anchors[i];
  const ContourPoint& b = anchors[(i + 1) % n];
  SurfacePoint s;
  s.vertex = {a.edge.x, a.edge.y, b.edge.x, b.edge.y};
  s.weight = {(1.0f - f) * (1.0f - a.t), (1.0f - f) * a.t, f * (1.0f - b.t), f * b.t};
  return s;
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
        lerp(run[j], after(run, j), len > 0.0f ? std::clamp((cut - along[j]) / len, 0.0f, 1.0f) : 0.0f);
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
    const Sample b = after(run, i);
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
      if (!m.anchors.empty()) m.anchors[kept] = m.anchors[i];
      ++kept;
    }
  while (m.closed && kept > 1 && m.positions[kept - 1] == m.positions[0]) --kept;
  m.positions.resize(kept);
  m.warm.resize(kept);
  if (!m.fade.empty()) m.fade.resize(kept);
  if (!m.anchors.empty()) m.anchors.resize(kept);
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

}  // namespace

void emit(MeshStroke& m, const Projector& proj, const StrokeSettings& settings, std::vector<Stroke>& out,
          StrokeStats* stats, bool any_part) {
  drop_repeats(m);
  if (m.closed && m.positions.size() < 3) m.closed = false;
  // Runs of points in front of the eye; a closed chain stays closed only if every point is.
  std::vector<std::vector<Sample>> runs(1);
  runs.back().reserve(m.positions.size());
  bool all = true;
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    glm::vec4 p;
    if (proj.project(m.positions[i], m.warm[i], p)) {
      runs.back().push_back({p, m.fade.empty() ? 1.0f : m.fade[i], static_cast<float>(i)});
    } else {
      all = false;
      if (!runs.back().empty()) runs.emplace_back();
    }
  }
  // A small closed contour loop, whole on screen: a speck of scan noise, dropped before its pieces are.
  const bool contour = m.kind == StrokeKind::contour || m.kind == StrokeKind::silhouette;
  if (contour && m.closed && all && settings.min_loop_pixels > 0.0f) {
    glm::vec2 lo(runs.front().front().p), hi = lo;
    for (const Sample& x : runs.front()) lo = glm::min(lo, glm::vec2(x.p)), hi = glm::max(hi, glm::vec2(x.p));
    if (std::max(hi.x - lo.x, hi.y - lo.y) < settings.min_loop_pixels) {
      if (stats) ++stats->dropped_loops;
      return;
    }
  }
  std::vector<Piece> pieces;
  std::vector<float> along;
  for (const std::vector<Sample>& run : runs)
    if (run.size() >= 2)
      split_by_visibility(run, m.closed && all, proj, proj.tolerance(m.part),
                          any_part ? Projector::kAnyPart : proj.raster_part(m.part), settings.keep_hidden,
                          pieces, along);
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
    if (!m.anchors.empty()) {
      s.surface.reserve(piece.samples.size());
      for (const Sample& x : piece.samples) s.surface.push_back(surface_point(m.anchors, x.at));
    }
    if (s.visible && stats) ++stats->strokes[static_cast<std::size_t>(m.kind)];
    if (m.kind == StrokeKind::contour || m.kind == StrokeKind::silhouette) s.inside = inside_side(s, proj);
    out.push_back(std::move(s));
  }
}

void emit_all(std::vector<MeshStroke>& chains, const Projector& proj, const StrokeSettings& settings,
              std::vector<Stroke>& out, StrokeStats* stats, bool any_part) {
  const std::size_t n = chains.size();
  std::vector<std::vector<Stroke>> per(n);
  std::vector<StrokeStats> counts(n);
  parallel_for(std::size_t{0}, n, [&](std::size_t i) {
    emit(chains[i], proj, settings, per[i], &counts[i], any_part);
    chains[i] = MeshStroke{chains[i].kind, false, 0, {}, {}, {}, {}};
  });
  for (std::size_t i = 0; i < n; ++i) {
    out.insert(out.end(), std::make_move_iterator(per[i].begin()), std::make_move_iterator(per[i].end()));
    if (!stats) continue;
    for (std::size_t k = 0; k < kStrokeKindCount; ++k) stats->strokes[k] += counts[i].strokes[k];
    stats->dropped_short += counts[i].dropped_short;
    stats->dropped_loops += counts[i].dropped_loops;
  }
}

}  // namespace airbrush::detail
