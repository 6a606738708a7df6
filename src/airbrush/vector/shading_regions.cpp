#include "airbrush/vector/shading_regions.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "airbrush/core/error.h"
#include "airbrush/image/color.h"
#include "airbrush/vector/region_outlines.h"

namespace airbrush {
namespace {

// A label image's size, and its pixels' 4-neighbours.
struct Raster {
  int width, height;
  std::size_t size() const { return std::size_t(width) * height; }
  template <typename Fn>
  void for_neighbours(std::size_t i, Fn&& fn) const {
    const int x = static_cast<int>(i % width), y = static_cast<int>(i / width);
    if (x > 0) fn(i - 1);
    if (x + 1 < width) fn(i + 1);
    if (y > 0) fn(i - width);
    if (y + 1 < height) fn(i + width);
  }
};

// The 4-connected pieces of pixels of one non-zero key: 1.. in scan order, 0 where the key is 0. Returns
// how many there are.
std::uint32_t label_pieces(const Raster& r, const std::vector<std::uint32_t>& key,
                           std::vector<std::uint32_t>& piece) {
  piece.assign(r.size(), 0);
  std::uint32_t count = 0;
  std::vector<std::size_t> todo;
  for (std::size_t seed = 0; seed < r.size(); ++seed) {
    if (key[seed] == 0 || piece[seed] != 0) continue;
    piece[seed] = ++count;
    todo.assign(1, seed);
    while (!todo.empty()) {
      const std::size_t i = todo.back();
      todo.pop_back();
      r.for_neighbours(i, [&](std::size_t j) {
        if (piece[j] == 0 && key[j] == key[i]) piece[j] = count, todo.push_back(j);
      });
    }
  }
  return count;
}

// Each piece of under `min_area` pixels joins, smallest first, the neighbour of the same group
// (group_of[piece]) that it shares the most pixel edges with, if it has one. Pieces are then renumbered
// 1.. in order of their first pixel.
void merge_small_pieces(const Raster& r, std::vector<std::uint32_t>& piece, std::uint32_t count,
                        const std::vector<std::uint32_t>& group_of, std::size_t min_area) {
  std::vector<std::size_t> area(count + 1, 0);
  for (const std::uint32_t p : piece) ++area[p];
  std::unordered_map<std::uint64_t, std::uint32_t> shared;  // (smaller piece, larger piece): edges
  for (std::size_t i = 0; i < r.size(); ++i)
    r.for_neighbours(i, [&](std::size_t j) {
      const std::uint32_t a = piece[i], b = piece[j];
      if (j > i && a != b && a != 0 && b != 0) ++shared[std::uint64_t(std::min(a, b)) << 32 | std::max(a, b)];
    });
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> next_to(count + 1);
  for (const auto& [pair, edges] : shared) {
    const auto a = static_cast<std::uint32_t>(pair >> 32), b = static_cast<std::uint32_t>(pair);
    next_to[a].push_back({b, edges}), next_to[b].push_back({a, edges});
  }
  std::vector<std::uint32_t> parent(count + 1);
  for (std::uint32_t p = 0; p <= count; ++p) parent[p] = p;
  const auto root = [&](std::uint32_t p) {
    while (parent[p] != p) p = parent[p] = parent[parent[p]];
    return p;
  };
  std::vector<std::uint32_t> small;
  for (std::uint32_t p = 1; p <= count; ++p)
    if (area[p] < min_area) small.push_back(p);
  std::stable_sort(small.begin(), small.end(), [&](auto a, auto b) { return area[a] < area[b]; });
  std::unordered_map<std::uint32_t, std::uint32_t> edges_to;
  for (const std::uint32_t p : small) {
    if (root(p) != p || area[p] >= min_area) continue;
    edges_to.clear();
    for (const auto& [q, edges] : next_to[p])
      if (const std::uint32_t rq = root(q); rq != p && group_of[rq] == group_of[p]) edges_to[rq] += edges;
    std::uint32_t best = 0, most = 0;
    for (const auto& [q, edges] : edges_to)
      if (edges > most || (edges == most && q < best)) best = q, most = edges;
    if (best == 0) continue;
    parent[p] = best;
    area[best] += area[p];
    next_to[best].insert(next_to[best].end(), next_to[p].begin(), next_to[p].end());
  }
  std::vector<std::uint32_t> renumbered(count + 1, 0);
  std::uint32_t n = 0;
  for (std::uint32_t& p : piece)
    if (p != 0) {
      std::uint32_t& to = renumbered[root(p)];
      if (to == 0) to = ++n;
      p = to;
    }
}

// Marks the pixels the visible region-dividing strokes pass through (sampled every half pixel, so a line
// is 8-connected, which no 4-connected region crosses).
std::vector<char> dividing_lines(const Raster& r, const std::vector<Stroke>& strokes) {
  std::vector<char> on(r.size(), 0);
  const auto mark = [&](glm::vec2 p) {
    const int x = static_cast<int>(std::floor(p.x)), y = static_cast<int>(std::floor(p.y));
    if (x >= 0 && y >= 0 && x < r.width && y < r.height) on[std::size_t(y) * r.width + x] = 1;
  };
  for (const Stroke& s : strokes) {
    if (!s.visible || !(s.kind == StrokeKind::contour || s.kind == StrokeKind::silhouette ||
                        s.kind == StrokeKind::boundary))
      continue;
    const std::size_t n = s.points.size(), segments = s.closed ? n : n - 1;
    for (std::size_t i = 0; n > 0 && i < segments; ++i) {
      const glm::vec2 a(s.points[i]), b(s.points[(i + 1) % n]);
      const float length = glm::distance(a, b);
      if (!std::isfinite(length)) continue;
      const int steps = static_cast<int>(std::min(std::ceil(2.0f * length), 1.0e5f));
      for (int k = 0; k <= steps; ++k) mark(glm::mix(a, b, steps ? static_cast<float>(k) / steps : 0.0f));
    }
  }
  return on;
}

// Lloyd's 1-D k-means on values in [0, 1] given as a histogram: `k` centers, started at the quantiles.
std::vector<float> tone_centers(const std::vector<std::uint32_t>& histogram, int k) {
  const std::size_t bins = histogram.size();
  std::vector<double> cumulative(bins + 1, 0.0);
  for (std::size_t b = 0; b < bins; ++b) cumulative[b + 1] = cumulative[b] + histogram[b];
  const auto value = [&](std::size_t b) { return (static_cast<float>(b) + 0.5f) / static_cast<float>(bins); };
  std::vector<float> center(k);
  for (int c = 0; c < k; ++c) {
    const double want = cumulative[bins] * (c + 0.5) / k;
    const std::size_t b =
        std::lower_bound(cumulative.begin() + 1, cumulative.end(), want) - cumulative.begin() - 1;
    center[c] = value(std::min(b, bins - 1));
  }
  for (int iteration = 0; iteration < 20; ++iteration) {
    std::vector<double> sum(k, 0.0), weight(k, 0.0);
    std::size_t c = 0;
    for (std::size_t b = 0; b < bins; ++b) {
      if (!histogram[b]) continue;
      while (c + 1 < center.size() && std::abs(value(b) - center[c + 1]) < std::abs(value(b) - center[c]))
        ++c;
      sum[c] += double(value(b)) * histogram[b], weight[c] += histogram[b];
    }
    bool moved = false;
    for (int i = 0; i < k; ++i)
      if (weight[i] > 0.0) {
        const auto mean = static_cast<float>(sum[i] / weight[i]);
        moved |= std::abs(mean - center[i]) > 1e-5f;
        center[i] = mean;
      }
    std::sort(center.begin(), center.end());
    if (!moved) break;
  }
  return center;
}

// A region's rings as one closed path.
VectorPath filled_path(const RegionOutline& region) {
  VectorPath path;
  path.closed = true;
  for (const std::vector<glm::vec2>& ring : region.rings) {
    if (!path.points.empty()) path.ring_starts.push_back(static_cast<std::uint32_t>(path.points.size()));
    path.points.insert(path.points.end(), ring.begin(), ring.end());
  }
  return path;
}

}  // namespace

std::vector<std::uint32_t> figure_regions(const Image& picture, const std::vector<std::uint32_t>& part_ids,
                                          const std::vector<Stroke>& strokes, std::size_t min_area) {
  const Raster r{picture.width, picture.height};
  std::vector<std::uint32_t> part(r.size(), 0);
  const bool have_parts = part_ids.size() == r.size();
  // The figure is where the picture covers at least half of a pixel, as a PNG of it shows (the parts are
  // sampled at pixel centers, a little off the antialiased coverage); over an opaque background, where the
  // parts are.
  const bool opaque = std::all_of(picture.pixels.begin(), picture.pixels.end(),
                                  [](const glm::vec4& p) { return p.w >= 0.5f; });
  for (std::size_t i = 0; i < r.size(); ++i) {
    const bool figure = opaque && have_parts ? part_ids[i] != 0 : picture.pixels[i].w >= 0.5f;
    part[i] = !figure ? 0u : (have_parts ? part_ids[i] : 1u);
  }
  if (have_parts) {  // covered pixels the parts missed take the part beside them
    std::deque<std::size_t> todo;
    for (std::size_t i = 0; i < r.size(); ++i)
      if (part[i] && part_ids[i]) todo.push_back(i);
    std::vector<std::uint8_t> known(r.size(), 0);
    for (const std::size_t i : todo) known[i] = 1;
    while (!todo.empty()) {
      const std::size_t i = todo.front();
      todo.pop_front();
      r.for_neighbours(i, [&](std::size_t j) {
        if (part[j] && !known[j]) part[j] = part[i], known[j] = 1, todo.push_back(j);
      });
    }
    for (std::size_t i = 0; i < r.size(); ++i)
      if (!known[i]) part[i] = 0;  // covered, but no part anywhere near: a speck of antialiasing
  }
  const std::vector<char> line = dividing_lines(r, strokes);
  std::vector<std::uint32_t> key(r.size());
  for (std::size_t i = 0; i < r.size(); ++i) key[i] = line[i] ? 0 : part[i];
  std::vector<std::uint32_t> region;
  std::uint32_t count = label_pieces(r, key, region);
  // The pixels under the lines go to the regions beside them, nearest first (breadth first).
  std::deque<std::size_t> todo;
  for (std::size_t i = 0; i < r.size(); ++i)
    if (region[i]) todo.push_back(i);
  while (!todo.empty()) {
    const std::size_t i = todo.front();
    todo.pop_front();
    r.for_neighbours(i, [&](std::size_t j) {
      if (region[j] == 0 && part[j] == part[i]) region[j] = region[i], todo.push_back(j);
    });
  }
  // What is left (a part drawn only as lines) is regions of its own.
  for (std::size_t i = 0; i < r.size(); ++i) key[i] = region[i] ? 0 : part[i];
  std::vector<std::uint32_t> rest;
  const std::uint32_t more = label_pieces(r, key, rest);
  for (std::size_t i = 0; i < r.size(); ++i)
    if (rest[i]) region[i] = count + rest[i];
  count += more;
  std::vector<std::uint32_t> group_of(count + 1, 0);
  for (std::size_t i = 0; i < r.size(); ++i) group_of[region[i]] = part[i];
  merge_small_pieces(r, region, count, group_of, min_area);
  return region;
}

std::vector<std::uint32_t> tone_bands(const Image& picture, const std::vector<std::uint32_t>& regions,
                                      int levels, std::size_t min_area) {
  if (levels < 1 || levels > 64)
    throw Error("tone bands", "expected 1 to 64 tone levels", Error::Kind::internal);
  const Raster r{picture.width, picture.height};
  // Each pixel's OKLab lightness, averaged over its 3x3 neighbours in its region (so that a painted map's
  // grain does not speckle the bands).
  std::vector<float> lightness(r.size(), 0.0f), smooth(r.size(), 0.0f);
  for (std::size_t i = 0; i < r.size(); ++i)
    if (regions[i])
      lightness[i] = std::clamp(linear_to_oklab(glm::max(glm::vec3(picture.pixels[i]), 0.0f)).x, 0.0f, 1.0f);
  std::uint32_t count = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    count = std::max(count, regions[i]);
    if (!regions[i]) continue;
    float sum = lightness[i];
    int n = 1;
    const int x = static_cast<int>(i % r.width), y = static_cast<int>(i / r.width);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if ((dx || dy) && nx >= 0 && ny >= 0 && nx < r.width && ny < r.height) {
          const std::size_t j = std::size_t(ny) * r.width + nx;
          if (regions[j] == regions[i]) sum += lightness[j], ++n;
        }
      }
    smooth[i] = sum / static_cast<float>(n);
  }
  constexpr std::size_t kBins = 512;
  std::vector<std::vector<std::uint32_t>> histogram(count + 1);
  for (std::size_t i = 0; i < r.size(); ++i)
    if (regions[i]) {
      auto& h = histogram[regions[i]];
      if (h.empty()) h.assign(kBins, 0);
      ++h[std::min<std::size_t>(kBins - 1, static_cast<std::size_t>(smooth[i] * kBins))];
    }
  std::vector<std::vector<float>> centers(count + 1);
  for (std::uint32_t g = 1; g <= count; ++g)
    if (!histogram[g].empty()) centers[g] = tone_centers(histogram[g], levels);
  std::vector<std::uint32_t> key(r.size(), 0);
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (!regions[i]) continue;
    const std::vector<float>& c = centers[regions[i]];
    const auto nearest = std::min_element(c.begin(), c.end(), [&](float a, float b) {
      return std::abs(a - smooth[i]) < std::abs(b - smooth[i]);
    });
    key[i] = (regions[i] - 1) * static_cast<std::uint32_t>(levels) +
             static_cast<std::uint32_t>(nearest - c.begin()) + 1;
  }
  std::vector<std::uint32_t> band;
  const std::uint32_t bands = label_pieces(r, key, band);
  std::vector<std::uint32_t> region_of(bands + 1, 0);
  for (std::size_t i = 0; i < r.size(); ++i) region_of[band[i]] = regions[i];
  merge_small_pieces(r, band, bands, region_of, min_area);
  return band;
}

VectorLayer shading_region_layer(const Image& picture, const std::vector<std::uint32_t>& labels,
                                 const std::string& name) {
  VectorLayer layer;
  layer.label = "0 " + name;
  layer.name = name;
  std::uint32_t count = 0;
  for (const std::uint32_t l : labels) count = std::max(count, l);
  std::vector<glm::dvec4> sum(count + 1, glm::dvec4(0.0));  // alpha-weighted sRGB, and the weight
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (!labels[i]) continue;
    const glm::vec4& c = picture.pixels[i];
    const double a = std::clamp(c.w, 0.0f, 1.0f) + 1e-6;
    const glm::vec3 s = linear_to_srgb(glm::clamp(glm::vec3(c), 0.0f, 1.0f));
    sum[labels[i]] += glm::dvec4(glm::dvec3(s) * a, a);
  }
  for (RegionOutline& region : region_outlines(labels, picture.width, picture.height)) {
    VectorPath& path = layer.paths.emplace_back(filled_path(region));
    path.edge = true;
    const glm::dvec4& s = sum[region.label];
    path.color = srgb_to_linear(glm::vec3(glm::dvec3(s) / s.w));
  }
  // The figure's own outline, traced alone, for the clip.
  std::vector<std::uint32_t> figure(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) figure[i] = labels[i] != 0;
  const std::vector<RegionOutline> outline = region_outlines(figure, picture.width, picture.height);
  if (!outline.empty()) layer.clip = filled_path(outline.front());
  return layer;
}

}  // namespace airbrush
