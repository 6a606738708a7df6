#include "airbrush/vector/pen_paths.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace airbrush {
namespace {

float distance(glm::vec2 a, glm::vec2 b) {
  return glm::length(a - b);
}

struct UnionFind {
  std::vector<std::size_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
};

}  // namespace

double path_length(const VectorPath& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.points.size(); ++i) length += distance(path.points[i - 1], path.points[i]);
  if (path.closed && path.points.size() > 2) length += distance(path.points.back(), path.points.front());
  return length;
}

double pen_up_travel(const std::vector<VectorPath>& paths, glm::vec2 start) {
  double travel = 0.0;
  glm::vec2 pen = start;
  for (const VectorPath& p : paths) {
    if (p.points.empty()) continue;
    travel += distance(pen, p.points.front());
    pen = p.closed ? p.points.front() : p.points.back();
  }
  return travel;
}

void merge_paths(std::vector<VectorPath>& paths, float tolerance) {
  std::vector<VectorPath> closed, open;
  for (VectorPath& p : paths) (p.closed || p.points.size() < 2 ? closed : open).push_back(std::move(p));
  paths.clear();
  // Endpoint 2i is the start of open path i, 2i + 1 its end. Candidate joins within the tolerance, found
  // through a grid of tolerance-sized cells.
  const std::size_t ends = open.size() * 2;
  auto point_of = [&](std::size_t e) {
    return e % 2 ? open[e / 2].points.back() : open[e / 2].points.front();
  };
  const float cell = std::max(tolerance, 1e-3f);
  auto key = [](long long x, long long y) { return (x << 32) ^ (y & 0xffffffffLL); };
  std::unordered_map<long long, std::vector<std::size_t>> grid;
  for (std::size_t e = 0; e < ends; ++e) {
    const glm::vec2 p = point_of(e);
    grid[key(std::llround(std::floor(p.x / cell)), std::llround(std::floor(p.y / cell)))].push_back(e);
  }
  struct Join {
    float d;
    std::size_t a, b;
  };
  std::vector<Join> joins;
  for (std::size_t e = 0; e < ends; ++e) {
    const glm::vec2 p = point_of(e);
    const long long cx = std::llround(std::floor(p.x / cell)), cy = std::llround(std::floor(p.y / cell));
    for (long long dy = -1; dy <= 1; ++dy)
      for (long long dx = -1; dx <= 1; ++dx) {
        const auto it = grid.find(key(cx + dx, cy + dy));
        if (it == grid.end()) continue;
        for (std::size_t f : it->second) {
          if (f <= e) continue;
          const bool same_path = f / 2 == e / 2;
          if (same_path && open[e / 2].points.size() < 3) continue;
          const float d = distance(p, point_of(f));
          if (d <= tolerance) joins.push_back({d, e, f});
        }
      }
  }
  std::sort(joins.begin(), joins.end(), [](const Join& x, const Join& y) {
    return x.d != y.d ? x.d < y.d : (x.a != y.a ? x.a < y.a : x.b < y.b);
  });
  constexpr std::size_t kNone = ~std::size_t(0);
  std::vector<std::size_t> partner(ends, kNone);
  UnionFind chains(open.size());
  for (const Join& j : joins) {
    if (partner[j.a] != kNone || partner[j.b] != kNone) continue;
    const std::size_t ra = chains.find(j.a / 2), rb = chains.find(j.b / 2);
    if (ra != rb) chains.parent[ra] = rb;  // else the join closes a chain into a loop
    partner[j.a] = j.b, partner[j.b] = j.a;
  }
  // Walk each chain from a free end (or, for a loop, from any of its paths).
  std::vector<bool> used(open.size(), false);
  auto walk = [&](std::size_t entry) {
    VectorPath out;
    out.color = open[entry / 2].color, out.opacity = open[entry / 2].opacity,
    out.width = open[entry / 2].width;
    std::size_t e = entry;
    while (e != kNone && !used[e / 2]) {
      used[e / 2] = true;
      const std::vector<glm::vec2>& pts = open[e / 2].points;
      if (e % 2 == 0)
        out.points.insert(out.points.end(), pts.begin(), pts.end());
      else
        out.points.insert(out.points.end(), pts.rbegin(), pts.rend());
      const std::size_t exit = e ^ 1;
      e = partner[exit];
      if (e != kNone && used[e / 2]) out.closed = true;  // back at the first path: a loop
    }
    if (out.closed && out.points.size() > 1 && distance(out.points.front(), out.points.back()) <= 1e-4f)
      out.points.pop_back();
    paths.push_back(std::move(out));
  };
  for (std::size_t e = 0; e < ends; ++e)
    if (partner[e] == kNone && !used[e / 2]) walk(e);
  for (std::size_t i = 0; i < open.size(); ++i)
    if (!used[i]) walk(2 * i);
  for (VectorPath& p : closed) paths.push_back(std::move(p));
}

bool turns_back(glm::vec2 a, glm::vec2 b, glm::vec2 c, float degrees) {
  const glm::vec2 u = b - a, v = c - b;
  const float lu = glm::length(u), lv = glm::length(v);
  return lu > 0.0f && lv > 0.0f && glm::dot(u, v) < std::cos(glm::radians(degrees)) * lu * lv;
}

namespace {

constexpr float kSamePointPixels = 0.1f, kSpurPixels = 4.0f;

// The points of `p` without any within kSamePointPixels of the one kept before it (and, closed, of the
// first).
std::vector<glm::vec2> without_repeats(const VectorPath& p) {
  std::vector<glm::vec2> kept;
  for (glm::vec2 q : p.points)
    if (kept.empty() || distance(kept.back(), q) > kSamePointPixels) kept.push_back(q);
  while (p.closed && kept.size() > 1 && distance(kept.front(), kept.back()) <= kSamePointPixels)
    kept.pop_back();
  return kept;
}

// Erases point i of p, and the point after it too where the two around it now repeat each other.
void erase_point(std::vector<glm::vec2>& p, std::size_t i, bool closed) {
  p.erase(p.begin() + static_cast<std::ptrdiff_t>(i));
  const std::size_t n = p.size();
  if (n < 2 || (!closed && (i == 0 || i >= n))) return;
  const std::size_t before = (i + n - 1) % n, after = i % n;
  if (distance(p[before], p[after]) <= kSamePointPixels)
    p.erase(p.begin() + static_cast<std::ptrdiff_t>(after));
}

// Undoes a path's reversals one at a time, from the start (earlier turns are left as they were, so each
// scan goes on from just before the last change); appends what is left to `out`, in pieces where a long
// reversal split it.
void clean_path(VectorPath path, std::vector<VectorPath>& out) {
  std::vector<glm::vec2>& p = path.points;
  p = without_repeats(path);
  std::size_t from = 0;
  for (;;) {
    const std::size_t n = p.size();
    if (n < 2) return;
    if (path.closed && n < 3) path.closed = false;  // one segment, drawn once
    const std::size_t first = path.closed ? 0 : 1, last = path.closed ? n : n - 1;
    std::size_t at = n;
    for (std::size_t i = std::max(first, from); i < last && at == n; ++i)
      if (turns_back(p[(i + n - 1) % n], p[i], p[(i + 1) % n])) at = i;
    if (at == n) break;
    const float in = distance(p[(at + n - 1) % n], p[at]), on = distance(p[at], p[(at + 1) % n]);
    from = at >= 2 ? at - 2 : 0;
    if (!path.closed && at == 1 && in <= kSpurPixels && in <= on) {
      p.erase(p.begin());  // a spur at the start: the path starts where it turns
    } else if (!path.closed && at == n - 2 && on <= kSpurPixels && on <= in) {
      p.pop_back();  // at the end
    } else if (std::min(in, on) <= kSpurPixels) {
      erase_point(p, at, path.closed);
    } else if (path.closed) {
      std::rotate(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(at), p.end());
      p.push_back(p.front());
      path.closed = false, from = 0;
    } else {
      VectorPath head = path;
      head.points.assign(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(at) + 1);
      out.push_back(std::move(head));
      p.erase(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(at));
      from = 0;
    }
  }
  out.push_back(std::move(path));
}

}  // namespace

void clean_polylines(std::vector<VectorPath>& paths) {
  std::vector<VectorPath> out;
  out.reserve(paths.size());
  for (VectorPath& path : paths) clean_path(std::move(path), out);
  paths = std::move(out);
}

namespace {

// A tour through the paths: the order they are drawn in, each open one either way round, and the moves that
// shorten its pen-up travel.
class PathTour {
 public:
  PathTour(const std::vector<VectorPath>& paths, glm::vec2 start) : paths_(paths), start_(start) {}

  // Nearest neighbour: from the pen, the nearest entry next (either end of an open path).
  void nearest_neighbour() {
    const std::size_t n = paths_.size();
    order_.reserve(n), flipped_.reserve(n);
    std::vector<char> taken(n, 0);
    glm::vec2 pen = start_;
    for (std::size_t step = 0; step < n; ++step) {
      float best = INFINITY;
      std::size_t best_i = 0;
      bool best_flip = false;
      for (std::size_t i = 0; i < n; ++i) {
        if (taken[i]) continue;
        const float to_front = distance(pen, paths_[i].points.front());
        if (to_front < best) best = to_front, best_i = i, best_flip = false;
        if (!paths_[i].closed) {
          const float to_back = distance(pen, paths_[i].points.back());
          if (to_back < best) best = to_back, best_i = i, best_flip = true;
        }
      }
      taken[best_i] = 1;
      order_.push_back(best_i), flipped_.push_back(best_flip);
      const VectorPath& p = paths_[best_i];
      pen = p.closed || best_flip ? p.points.front() : p.points.back();
    }
  }

  // 2-opt: reversing the run of positions i..j (each path in it turned round) changes two links only.
  bool two_opt_pass() {
    const std::size_t n = order_.size();
    bool improved = false;
    for (std::size_t i = 0; i < n; ++i) {
      const glm::vec2 before = i == 0 ? start_ : exit(i - 1);
      for (std::size_t j = i; j < n; ++j) {
        const glm::vec2 ei = entry(i), xj = exit(j);
        float delta = distance(before, xj) - distance(before, ei);
        if (j + 1 < n) delta += distance(ei, entry(j + 1)) - distance(xj, entry(j + 1));
        if (delta < -1e-3f) {
          std::reverse(order_.begin() + i, order_.begin() + j + 1);
          std::reverse(flipped_.begin() + i, flipped_.begin() + j + 1);
          for (std::size_t k = i; k <= j; ++k) flipped_[k] = !flipped_[k];
          improved = true;
        }
      }
    }
    return improved;
  }

  // Or-opt: moving one path elsewhere in the order (either way round), which 2-opt alone cannot do without
  // first making the tour longer.
  bool or_opt_pass() {
    const std::size_t n = order_.size();
    bool improved = false;
    for (std::size_t i = 0; i < n; ++i) {
      const glm::vec2 before = i == 0 ? start_ : exit(i - 1);
      float removed = distance(before, entry(i));  // what taking path i out saves
      if (i + 1 < n) removed += distance(exit(i), entry(i + 1)) - distance(before, entry(i + 1));
      float best = -1e-3f;
      std::size_t best_k = n + 1;  // none
      bool best_flip = false;
      for (std::size_t k1 = 0; k1 <= n; ++k1) {  // insert after position k1 - 1 (0: first)
        if (k1 == i + 1) continue;
        const glm::vec2 from = k1 == 0 ? start_ : exit(k1 - 1);
        const std::size_t next = k1 == i ? i + 1 : k1;
        for (bool flip : {false, true}) {
          if (flip && paths_[order_[i]].closed) continue;
          const bool turned = flip != static_cast<bool>(flipped_[i]);
          float added = distance(from, entry_as(i, turned));
          if (next < n) added += distance(exit_as(i, turned), entry(next)) - distance(from, entry(next));
          if (added - removed < best) best = added - removed, best_k = k1, best_flip = turned;
        }
      }
      if (best_k > n) continue;
      const std::size_t path = order_[i];
      order_.erase(order_.begin() + i), flipped_.erase(flipped_.begin() + i);
      const std::size_t at = best_k <= i ? best_k : best_k - 1;
      order_.insert(order_.begin() + at, path), flipped_.insert(flipped_.begin() + at, best_flip);
      improved = true;
    }
    return improved;
  }

  // The paths in tour order, each turned as it is drawn.
  std::vector<VectorPath> take(std::vector<VectorPath>& paths) const {
    std::vector<VectorPath> out;
    out.reserve(order_.size());
    for (std::size_t pos = 0; pos < order_.size(); ++pos) {
      VectorPath p = std::move(paths[order_[pos]]);
      if (flipped_[pos] && !p.closed) std::reverse(p.points.begin(), p.points.end());
      out.push_back(std::move(p));
    }
    return out;
  }

 private:
  glm::vec2 entry_as(std::size_t pos, bool flip) const {
    const VectorPath& p = paths_[order_[pos]];
    return flip && !p.closed ? p.points.back() : p.points.front();
  }
  glm::vec2 exit_as(std::size_t pos, bool flip) const {
    const VectorPath& p = paths_[order_[pos]];
    return p.closed || flip ? p.points.front() : p.points.back();
  }
  glm::vec2 entry(std::size_t pos) const { return entry_as(pos, flipped_[pos]); }
  glm::vec2 exit(std::size_t pos) const { return exit_as(pos, flipped_[pos]); }

  const std::vector<VectorPath>& paths_;
  glm::vec2 start_;
  std::vector<std::size_t> order_;
  std::vector<char> flipped_;
};

}  // namespace

void order_paths(std::vector<VectorPath>& paths, glm::vec2 start) {
  std::erase_if(paths, [](const VectorPath& p) { return p.points.empty(); });
  const std::size_t n = paths.size();
  if (n == 0) return;
  PathTour tour(paths, start);
  tour.nearest_neighbour();
  // Bounded work: a pass of either kind costs about n^2 link checks.
  const std::size_t max_passes = n <= 1000 ? 20 : (n <= 4000 ? 4 : 1);
  for (std::size_t pass = 0; pass < max_passes; ++pass) {
    const bool reversed = tour.two_opt_pass();
    const bool moved = tour.or_opt_pass();
    if (!reversed && !moved) break;
  }
  paths = tour.take(paths);
}
}  // namespace airbrush
