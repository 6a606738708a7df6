#include "airbrush/lines/stroke_tracking.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "airbrush/core/parallel.h"
#include "airbrush/lines/internal/screen_segments.h"

namespace airbrush {
namespace {

using detail::ScreenSegment;
using detail::SegmentGrid;

// Contours and polygonal silhouettes are the same line drawn two ways: either may follow the other.
bool compatible(StrokeKind a, StrokeKind b) {
  const auto group = [](StrokeKind k) { return k == StrokeKind::silhouette ? StrokeKind::contour : k; };
  return group(a) == group(b);
}

// A new point's vote: the previous stroke's u where it lies nearest, the point's arc length, and its weight
// (the length of stroke it stands for).
struct Vote {
  float u_previous, s, weight;
};
// All the votes of one new stroke for one previous stroke.
struct Claim {
  std::uint32_t parent = 0;
  double weight = 0.0;       ///< pixels of the new stroke that voted for it
  double orientation = 0.0;  ///< > 0 where the two run the same way
  std::vector<Vote> votes;
};

// The length of a stroke on screen, its closing segment included when closed.
float loop_length(const Stroke& s, const std::vector<float>& along) {
  if (along.empty()) return 0.0f;
  const float closing = s.closed && s.points.size() > 2
                            ? glm::length(glm::vec2(s.points.front()) - glm::vec2(s.points.back()))
                            : 0.0f;
  return along.back() + closing;
}

// The votes of stroke `s`'s points for the previous strokes whose moved segments `grid` holds.
std::vector<Claim> votes_of(const Stroke& s, const std::vector<Stroke>& previous, const SegmentGrid& grid,
                            float radius) {
  std::vector<Claim> claims;
  const std::size_t n = s.points.size();
  if (n < 2) return claims;
  const std::vector<float> along = detail::arc_lengths(s);
  for (std::size_t j = 0; j < n; ++j) {
    const glm::vec2 p(s.points[j]);
    const std::size_t before = j > 0 ? j - 1 : (s.closed ? n - 1 : 0);
    const std::size_t after = j + 1 < n ? j + 1 : (s.closed ? 0 : n - 1);
    const glm::vec2 tangent = glm::vec2(s.points[after]) - glm::vec2(s.points[before]);
    const float weight = 0.5f * glm::length(tangent);
    if (!(weight > 0.0f)) continue;
    const auto hit = grid.nearest(p, radius, [&](const ScreenSegment& g) {
      const Stroke& q = previous[g.stroke];
      return q.part == s.part && q.visible == s.visible && compatible(q.kind, s.kind);
    });
    if (!hit) continue;
    const ScreenSegment& g = grid.segment(hit->segment);
    auto claim =
        std::find_if(claims.begin(), claims.end(), [&](const Claim& c) { return c.parent == g.stroke; });
    if (claim == claims.end()) claim = claims.insert(claims.end(), Claim{g.stroke, 0.0, 0.0, {}});
    claim->weight += weight;
    const glm::vec2 d = g.b - g.a;
    const float dl = glm::length(d);
    if (dl > 0.0f) claim->orientation += double(weight) * glm::dot(tangent, d) / (2.0f * weight * dl);
    claim->votes.push_back({g.ua + (g.ub - g.ua) * hit->t, along[j], weight});
  }
  return claims;
}

// Reverses the order of a stroke's points (a loop keeps its first point), and what goes with them.
void reverse_stroke(Stroke& s) {
  const auto reverse = [&](auto& v) {
    if (v.size() < 2) return;
    if (s.closed)
      std::reverse(v.begin() + 1, v.end());
    else
      std::reverse(v.begin(), v.end());
  };
  reverse(s.points), reverse(s.fade), reverse(s.surface);
  if (!s.closed) std::swap(s.cut_start, s.cut_end);
  s.inside = -s.inside;
}

// Turns a loop to start at point `first`.
void rotate_stroke(Stroke& s, std::size_t first) {
  const auto rotate = [&](auto& v) {
    if (v.size() > first) std::rotate(v.begin(), v.begin() + std::ptrdiff_t(first), v.end());
  };
  rotate(s.points), rotate(s.fade), rotate(s.surface), rotate(s.u);
}

// x reduced to [0, period).
float wrap(float x, float period) {
  const float r = std::fmod(x, period);
  return r < 0.0f ? r + period : r;
}

// The weighted median of `values` (value, weight).
float weighted_median(std::vector<std::pair<float, float>>& values) {
  std::sort(values.begin(), values.end());
  double total = 0.0, run = 0.0;
  for (const auto& v : values) total += v.second;
  for (const auto& [value, weight] : values)
    if ((run += weight) >= 0.5 * total) return value;
  return values.empty() ? 0.0f : values.back().first;
}

// The period of a loop's u: its u from first to last point, on over the closing segment at the same rate.
float u_period(const Stroke& s) {
  const std::vector<float> along = detail::arc_lengths(s);
  const float length = loop_length(s, along);
  if (s.u.size() != s.points.size() || !(along.back() > 0.0f)) return length;
  return (s.u.back() - s.u.front()) * length / along.back();
}

// How far u may stretch against pixels from one frame to the next: u follows the figure where a stroke's
// length on screen changes a little, and stays close to pixels where it changes a lot.
constexpr float kMaxStretch = 0.05f;

// u = offset + scale * s fitted to the votes: the scale from a weighted least-squares line through the votes
// within 3 pixels of their median offset (kept within kMaxStretch of 1), or for a loop from a loop parent the
// ratio of their periods, so that u wraps where the parent's did; the offset their weighted median. Where
// the parent or the stroke is a loop, offsets are taken around a loop of `period` (unwrapped about their
// circular mean first).
std::pair<float, float> fitted_line(const std::vector<Vote>& votes, float period, float loop_scale) {
  std::vector<std::pair<float, float>> offsets;  // (u_previous - s, weight)
  offsets.reserve(votes.size());
  const auto unwrapped = [&](float scale) {
    offsets.clear();
    for (const Vote& v : votes) offsets.emplace_back(v.u_previous - scale * v.s, v.weight);
    if (!(period > 0.0f)) return;
    double c = 0.0, sn = 0.0;
    const double k = 2.0 * std::numbers::pi / period;
    for (const auto& [o, w] : offsets) c += w * std::cos(k * o), sn += w * std::sin(k * o);
    const float mean = float(std::atan2(sn, c) / k);
    for (auto& o : offsets) o.first = mean + (wrap(o.first - mean + 0.5f * period, period) - 0.5f * period);
  };
  float scale = 1.0f;
  if (loop_scale > 0.0f) {
    scale = std::clamp(loop_scale, 1.0f - kMaxStretch, 1.0f + kMaxStretch);
  } else {
    unwrapped(1.0f);
    std::vector<std::pair<float, float>> sorted = offsets;
    const float median = weighted_median(sorted);
    double w = 0.0, ws = 0.0, wo = 0.0, wss = 0.0, wso = 0.0;
    for (std::size_t k = 0; k < votes.size(); ++k) {
      if (!(std::abs(offsets[k].first - median) < 3.0f)) continue;
      const double x = votes[k].s, y = offsets[k].first, weight = offsets[k].second;
      w += weight, ws += weight * x, wo += weight * y, wss += weight * x * x, wso += weight * x * y;
    }
    const double spread = wss * w - ws * ws;
    if (w > 0.0 && spread > 100.0 * w * w)  // the votes span 10 pixels or more
      scale = 1.0f + std::clamp(float((wso * w - ws * wo) / spread), -kMaxStretch, kMaxStretch);
  }
  unwrapped(scale);
  return {weighted_median(offsets), scale};
}

// Gives `s` its u from the votes for its parent (`claim`), reversing it first where it runs against it.
void inherit_parameter(Stroke& s, Claim& claim, const Stroke& parent) {
  std::vector<float> along = detail::arc_lengths(s);
  const float length = loop_length(s, along);
  if (claim.orientation < 0.0) {
    reverse_stroke(s);
    // The votes' arc lengths as the reversed stroke counts them.
    for (Vote& v : claim.votes) v.s = s.closed ? wrap(length - v.s, length) : length - v.s;
    along = detail::arc_lengths(s);
  }
  const float parent_period = parent.closed ? u_period(parent) : 0.0f;
  const float period = parent.closed ? parent_period : s.closed ? length : 0.0f;
  const bool loops = parent.closed && s.closed && length > 0.0f;
  const auto [offset, scale] = fitted_line(claim.votes, period, loops ? parent_period / length : 0.0f);
  s.u.resize(s.points.size());
  for (std::size_t j = 0; j < s.points.size(); ++j) s.u[j] = offset + scale * along[j];
  if (!s.closed || !(length > 0.0f)) return;
  // A loop starts where its u wraps, and u runs from there: the seam stays on the same place of the figure.
  const float own_period = scale * length;
  std::size_t first = 0;
  for (std::size_t j = 0; j < s.u.size(); ++j)
    if (wrap(s.u[j], own_period) < wrap(s.u[first], own_period)) first = j;
  const float start = wrap(s.u[first], own_period);
  rotate_stroke(s, first);
  along = detail::arc_lengths(s);
  for (std::size_t j = 0; j < s.u.size(); ++j) s.u[j] = start + scale * along[j];
}

}  // namespace

void number_strokes(std::vector<Stroke>& strokes, std::uint32_t& next_id) {
  for (Stroke& s : strokes) {
    s.id = next_id++;
    s.u = detail::arc_lengths(s);
  }
}

void StrokeTracker::track(std::vector<Stroke>& strokes, const Camera& camera,
                          const std::vector<glm::vec3>* positions, const DepthRaster* depth) {
  stats_ = TrackingStats{};
  stats_.strokes = strokes.size();
  if (!previous_) {
    number_strokes(strokes, next_id_);
    stats_.fresh = strokes.size();
    previous_ = Frame{strokes, camera};
    return;
  }
  const std::vector<Stroke>& previous = previous_->strokes;
  std::vector<std::vector<glm::vec2>> moved(previous.size());
  parallel_for(std::size_t{0}, previous.size(), [&](std::size_t k) {
    moved[k] = detail::moved_points(previous[k], previous_->camera, camera, positions);
  });
  const SegmentGrid grid(detail::stroke_segments(previous, moved, true), settings_.match_pixels);
  std::vector<std::vector<Claim>> claims(strokes.size());
  parallel_for(std::size_t{0}, strokes.size(), [&](std::size_t i) {
    claims[i] = votes_of(strokes[i], previous, grid, settings_.match_pixels);
  });
  // Each new stroke's parent: the previous stroke with most of its votes. A parent's identity goes to the
  // new stroke that voted for it most; the others with that parent keep its parameter under a new id.
  std::vector<int> parent_claim(strokes.size(), -1);
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    for (std::size_t c = 0; c < claims[i].size(); ++c)
      if (parent_claim[i] < 0 || claims[i][c].weight > claims[i][std::size_t(parent_claim[i])].weight)
        parent_claim[i] = int(c);
    if (parent_claim[i] >= 0) order.emplace_back(claims[i][std::size_t(parent_claim[i])].weight, i);
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<bool> taken(previous.size(), false);
  for (const auto& [weight, i] : order) {
    Claim& claim = claims[i][std::size_t(parent_claim[i])];
    Stroke& s = strokes[i];
    inherit_parameter(s, claim, previous[claim.parent]);
    if (!taken[claim.parent]) {
      taken[claim.parent] = true;
      s.id = previous[claim.parent].id;
      ++stats_.kept;
    } else {
      s.id = next_id_++;
      ++stats_.inherited;
    }
  }
  for (std::size_t i = 0; i < strokes.size(); ++i)
    if (parent_claim[i] < 0) {
      strokes[i].id = next_id_++;
      strokes[i].u = detail::arc_lengths(strokes[i]);
      ++stats_.fresh;
    }
  if (settings_.persist_frames > 0) persist(previous, taken, camera, positions, depth, strokes);
  previous_ = Frame{strokes, camera};
}

void StrokeTracker::persist(const std::vector<Stroke>& previous, const std::vector<bool>& taken,
                            const Camera& camera, const std::vector<glm::vec3>* positions,
                            const DepthRaster* depth, std::vector<Stroke>& strokes) {
  const auto age_of = [&](std::uint32_t id) {
    for (const auto& [i, age] : ages_)
      if (i == id) return age;
    return 0;
  };
  std::vector<std::pair<std::uint32_t, int>> ages;
  const float tolerance = settings_.depth_tolerance * camera.radius;
  const auto visible = [&](const glm::vec3& q) {
    if (!std::isfinite(q.x + q.y + q.z)) return false;
    if (!depth) return true;
    const int x = int(std::floor(q.x)), y = int(std::floor(q.y));
    if (x < 1 || y < 1 || x >= depth->width - 1 || y >= depth->height - 1) return x >= 0 && y >= 0;
    float farthest = 0.0f;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) farthest = std::max(farthest, depth->at(x + dx, y + dy));
    return farthest >= q.z - tolerance;
  };
  for (std::size_t k = 0; k < previous.size(); ++k) {
    const Stroke& p = previous[k];
    const int age = age_of(p.id) + 1;
    if (taken[k] || !p.visible || age > settings_.persist_frames) continue;
    // The longest run of its points that stay in view, moved with the figure.
    const std::vector<glm::vec3> moved =
        detail::moved_points_with_depth(p, previous_->camera, camera, positions);
    std::size_t best = 0, best_length = 0;
    for (std::size_t i = 0; i < moved.size();) {
      std::size_t j = i;
      while (j < moved.size() && visible(moved[j])) ++j;
      if (j - i > best_length) best = i, best_length = j - i;
      i = j + 1;
    }
    if (best_length < 2) continue;
    Stroke ghost = p;
    ghost.closed = p.closed && best_length == moved.size();
    const auto keep = [&](auto& v) {
      if (v.size() == moved.size())
        v = std::vector<typename std::decay_t<decltype(v)>::value_type>(
            v.begin() + std::ptrdiff_t(best), v.begin() + std::ptrdiff_t(best + best_length));
    };
    for (std::size_t i = 0; i < moved.size(); ++i)
      ghost.points[i] = glm::vec4(moved[i].x, moved[i].y, moved[i].z, p.points[i].w);
    if (ghost.fade.empty()) ghost.fade.assign(p.points.size(), 1.0f);
    // Fading from what it was by one step a frame, to nothing after persist_frames.
    const float kept = 1.0f - float(age) / float(settings_.persist_frames + 1);
    const float before = 1.0f - float(age - 1) / float(settings_.persist_frames + 1);
    for (float& f : ghost.fade) f *= kept / before;
    keep(ghost.points), keep(ghost.fade), keep(ghost.surface), keep(ghost.u);
    if (best > 0) ghost.cut_start = true;
    if (best + best_length < moved.size()) ghost.cut_end = true;
    strokes.push_back(std::move(ghost));
    ages.emplace_back(p.id, age);
    ++stats_.persisted;
  }
  ages_ = std::move(ages);
}

}  // namespace airbrush
