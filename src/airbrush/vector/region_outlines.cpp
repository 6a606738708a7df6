#include "airbrush/vector/region_outlines.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <utility>

#include <glm/geometric.hpp>

#include "airbrush/core/error.h"

namespace airbrush {
namespace {

// Why not potrace (Debian's libpotrace-dev): it traces the boundary of a two-color bitmap. Regions traced
// one at a time each get a curve of their own along a boundary they share with a neighbour, and the two
// curves differ by up to a pixel: hairline gaps and overlaps along every shared edge, which an illustrator
// sees as white seams. Here each shared piece of boundary is smoothed once and both sides use it.

constexpr std::array<int, 4> kDx = {1, 0, -1, 0}, kDy = {0, 1, 0, -1};  // right, down, left, up (y down)

class LabelGrid {
 public:
  LabelGrid(const std::vector<std::uint32_t>& labels, int width, int height)
      : labels_(labels), width_(width), height_(height) {}

  std::uint32_t at(int x, int y) const {
    return x < 0 || y < 0 || x >= width_ || y >= height_ ? 0u : labels_[std::size_t(y) * width_ + x];
  }
  // The pixel on the right (left) of the pixel edge from corner (x, y) in direction d, walking it on screen.
  std::uint32_t right_of(int x, int y, int d) const {
    static constexpr std::array<std::array<int, 2>, 4> kRight = {{{0, 0}, {-1, 0}, {-1, -1}, {0, -1}}};
    return at(x + kRight[d][0], y + kRight[d][1]);
  }
  std::uint32_t left_of(int x, int y, int d) const {
    static constexpr std::array<std::array<int, 2>, 4> kLeft = {{{0, -1}, {0, 0}, {-1, 0}, {-1, -1}}};
    return at(x + kLeft[d][0], y + kLeft[d][1]);
  }
  // Whether the edge from (x, y) in direction d bounds the region on its right.
  bool boundary(int x, int y, int d) const {
    const std::uint32_t r = right_of(x, y, d);
    return r != 0 && r != left_of(x, y, d);
  }
  // Whether three or more regions (none counting as one) meet at corner (x, y), or two meet corner to
  // corner, or a corner of the image: where a piece of boundary between two regions ends.
  bool junction(int x, int y) const {
    if ((x == 0 || x == width_) && (y == 0 || y == height_)) return true;  // the image's corners stay square
    std::array<std::uint32_t, 4> p = {at(x - 1, y - 1), at(x, y - 1), at(x - 1, y), at(x, y)};
    const bool diagonal = p[0] == p[3] && p[1] == p[2] && p[0] != p[1];
    std::sort(p.begin(), p.end());
    return diagonal || std::unique(p.begin(), p.end()) - p.begin() >= 3;
  }
  int width() const { return width_; }

 private:
  const std::vector<std::uint32_t>& labels_;
  int width_, height_;
};

// The point of p[a+1..b-1] farthest from the chord p[a] p[b] (from p[a] where the two are one), and its
// distance; (a, -1) where there is none.
std::pair<std::size_t, float> farthest_from_chord(const std::vector<glm::vec2>& p, std::size_t a,
                                                  std::size_t b) {
  const glm::vec2 chord = p[b] - p[a];
  const float length = glm::length(chord);
  std::pair<std::size_t, float> far{a, -1.0f};
  for (std::size_t m = a + 1; m < b; ++m) {
    const glm::vec2 d = p[m] - p[a];
    const float off = length > 0.0f ? std::abs(chord.x * d.y - chord.y * d.x) / length : glm::length(d);
    if (off > far.second) far = {m, off};
  }
  return far;
}

// Douglas-Peucker: marks in `keep` the points of p[i..j] that stay, to within `tolerance` (ends kept by
// the caller). With an explicit stack: a piece can be a whole image's boundary.
void simplify(const std::vector<glm::vec2>& p, std::size_t i, std::size_t j, float tolerance,
              std::vector<char>& keep) {
  std::vector<std::pair<std::size_t, std::size_t>> todo{{i, j}};
  while (!todo.empty()) {
    const auto [a, b] = todo.back();
    todo.pop_back();
    const auto [k, off] = farthest_from_chord(p, a, b);
    if (off <= tolerance) continue;
    keep[k] = 1;
    todo.push_back({a, k});
    todo.push_back({k, b});
  }
}

// The smoothed polyline of a piece of boundary (corner ids, both ends included; a loop ends where it
// starts, and a `free` loop, which meets no other region, has no corner that must stay: it goes through
// its edges' midpoints alone). The same for a piece and the piece backwards (reversed): each piece is worked
// in one direction whichever way round it is given, so that the two regions it divides get the same points.
std::vector<glm::vec2> smooth_piece(std::vector<std::uint32_t> ids, int corners_per_row, float tolerance,
                                    bool free) {
  const std::size_t n = ids.size();
  const bool loop = ids.front() == ids.back();
  const bool backwards = loop ? ids[1] > ids[n - 2] : ids.front() > ids.back();
  if (backwards) std::reverse(ids.begin(), ids.end());
  const auto corner = [&](std::uint32_t id) {
    return glm::vec2(static_cast<float>(id % corners_per_row), static_cast<float>(id / corners_per_row));
  };
  std::vector<glm::vec2> p;
  p.reserve(n + 1);
  if (!free) p.push_back(corner(ids.front()));
  for (std::size_t i = 0; i + 1 < n; ++i) p.push_back(0.5f * (corner(ids[i]) + corner(ids[i + 1])));
  p.push_back(free ? p.front() : corner(ids.back()));
  std::vector<char> keep(p.size(), 0);
  keep.front() = keep.back() = 1;
  if (loop) {
    // A loop keeps its farthest point from the start and, in the half that strays more, that half's
    // farthest from its chord, so that it never flattens to nothing.
    const std::size_t far = farthest_from_chord(p, 0, p.size() - 1).first;
    keep[far] = 1;
    const auto first = farthest_from_chord(p, 0, far), second = farthest_from_chord(p, far, p.size() - 1);
    keep[first.second >= second.second ? first.first : second.first] = 1;
    simplify(p, 0, far, tolerance, keep);
    simplify(p, far, p.size() - 1, tolerance, keep);
  } else {
    simplify(p, 0, p.size() - 1, tolerance, keep);
  }
  std::vector<glm::vec2> out;
  for (std::size_t m = 0; m < p.size(); ++m)
    if (keep[m]) out.push_back(p[m]);
  if (backwards) std::reverse(out.begin(), out.end());
  return out;
}

// The ring of corners (ids) round the region on the right of the edge from (x, y) in direction d, each
// edge marked done. Turning right first keeps to the region's own pixels (4-connected).
std::vector<std::uint32_t> trace_ring(const LabelGrid& grid, int x, int y, int d,
                                      std::vector<std::uint8_t>& done) {
  const int row = grid.width() + 1;
  const std::uint32_t label = grid.right_of(x, y, d);
  std::vector<std::uint32_t> ring;
  int cx = x, cy = y, cd = d;
  do {
    const std::uint32_t id = static_cast<std::uint32_t>(cy) * row + static_cast<std::uint32_t>(cx);
    if (done[id] & (1u << cd) || ring.size() > done.size() * 4)
      throw Error("region outlines", "a boundary does not close", Error::Kind::internal);
    done[id] |= static_cast<std::uint8_t>(1u << cd);
    ring.push_back(id);
    cx += kDx[cd], cy += kDy[cd];
    for (const int turn : {1, 0, 3}) {
      const int next = (cd + turn) % 4;
      if (grid.boundary(cx, cy, next) && grid.right_of(cx, cy, next) == label) {
        cd = next;
        break;
      }
    }
  } while (cx != x || cy != y || cd != d);
  return ring;
}

// The ring smoothed: split at its junctions into pieces, each smoothed on its own.
std::vector<glm::vec2> smooth_ring(const LabelGrid& grid, std::vector<std::uint32_t> ring, float tolerance) {
  const int row = grid.width() + 1;
  const std::size_t n = ring.size();
  std::vector<std::size_t> junctions;
  for (std::size_t i = 0; i < n; ++i)
    if (grid.junction(static_cast<int>(ring[i] % row), static_cast<int>(ring[i] / row)))
      junctions.push_back(i);
  const bool free = junctions.empty();
  if (free) {
    // A loop between two regions alone: it starts at its least corner, which both sides find.
    std::rotate(ring.begin(), std::min_element(ring.begin(), ring.end()), ring.end());
    junctions.push_back(0);
  }
  std::vector<glm::vec2> out;
  for (std::size_t k = 0; k < junctions.size(); ++k) {
    const std::size_t from = junctions[k], to = junctions[(k + 1) % junctions.size()];
    std::vector<std::uint32_t> piece;
    for (std::size_t i = from;; i = (i + 1) % n) {
      piece.push_back(ring[i]);
      if (piece.size() > 1 && i == to) break;
    }
    std::vector<glm::vec2> smooth = smooth_piece(std::move(piece), row, tolerance, free);
    out.insert(out.end(), smooth.begin(), smooth.end() - 1);  // its end is the next piece's start
  }
  return out;
}

}  // namespace

std::vector<RegionOutline> region_outlines(const std::vector<std::uint32_t>& labels, int width, int height,
                                           float tolerance) {
  if (width <= 0 || height <= 0 || labels.size() != std::size_t(width) * height) return {};
  const LabelGrid grid(labels, width, height);
  std::vector<std::uint8_t> done(std::size_t(width + 1) * (height + 1), 0);  // bit d: edge in direction d
  std::vector<RegionOutline> out;
  std::unordered_map<std::uint32_t, std::size_t> index;
  for (int y = 0; y <= height; ++y)
    for (int x = 0; x <= width; ++x)
      for (int d = 0; d < 4; ++d) {
        if (done[std::size_t(y) * (width + 1) + x] & (1u << d) || !grid.boundary(x, y, d)) continue;
        const std::uint32_t label = grid.right_of(x, y, d);
        std::vector<glm::vec2> ring = smooth_ring(grid, trace_ring(grid, x, y, d, done), tolerance);
        if (ring.size() < 3) continue;  // thinner than the tolerance: its neighbours meet along it
        const auto [at, added] = index.try_emplace(label, out.size());
        if (added) out.push_back({label, {}});
        out[at->second].rings.push_back(std::move(ring));
      }
  std::sort(out.begin(), out.end(),
            [](const RegionOutline& a, const RegionOutline& b) { return a.label < b.label; });
  return out;
}

}  // namespace airbrush
