// Region outlines: rings that give back their pixels, and neighbours that share their boundaries exactly;
// the figure's regions and tone bands they are traced from.
#include "airbrush/vector/region_outlines.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>
#include <tuple>

#include <glm/geometric.hpp>

#include "airbrush/image/color.h"
#include "airbrush/vector/shading_regions.h"

namespace airbrush {
namespace {

using Labels = std::vector<std::uint32_t>;

double signed_area(const std::vector<glm::vec2>& ring) {
  double a = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const glm::vec2 p = ring[i], q = ring[(i + 1) % ring.size()];
    a += double(p.x) * q.y - double(q.x) * p.y;
  }
  return 0.5 * a;  // y down: positive is clockwise on screen
}

// The winding number of `rings` round point p (non-zero: inside).
int winding(const std::vector<std::vector<glm::vec2>>& rings, glm::vec2 p) {
  int w = 0;
  for (const auto& ring : rings)
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const glm::vec2 a = ring[i], b = ring[(i + 1) % ring.size()];
      const float cross = (b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y);
      if (a.y <= p.y && b.y > p.y && cross > 0) ++w;
      if (a.y > p.y && b.y <= p.y && cross < 0) --w;
    }
  return w;
}

// Labels of w x h from a function of the pixel.
template <typename Fn>
Labels make_labels(int w, int h, Fn&& label_at) {
  Labels l(std::size_t(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) l[std::size_t(y) * w + x] = label_at(x, y);
  return l;
}

// Each label's rings hold (by the non-zero rule) all but a sliver of its pixel centers and none of the
// others'.
void expect_rings_give_back_pixels(const Labels& labels, int w, int h, double at_least) {
  const auto outlines = region_outlines(labels, w, h);
  std::map<std::uint32_t, const RegionOutline*> of;
  for (const RegionOutline& o : outlines) of[o.label] = &o;
  std::size_t right = 0, total = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint32_t l = labels[std::size_t(y) * w + x];
      if (!l) continue;
      ++total;
      ASSERT_TRUE(of.count(l)) << "label " << l << " has no outline";
      right += winding(of[l]->rings, glm::vec2(x + 0.5f, y + 0.5f)) != 0;
    }
  EXPECT_GE(double(right), at_least * double(total));
}

// Every piece of boundary not on the image's frame is used by exactly two regions, once each way, and the
// regions' areas add up to the image's: they tile it with no gap or overlap.
void expect_exact_tiling(const Labels& labels, int w, int h) {
  const auto outlines = region_outlines(labels, w, h);
  std::multiset<std::tuple<float, float, float, float>> edges;
  double area = 0.0;
  for (const RegionOutline& o : outlines)
    for (const auto& ring : o.rings) {
      area += signed_area(ring);
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const glm::vec2 a = ring[i], b = ring[(i + 1) % ring.size()];
        edges.insert({a.x, a.y, b.x, b.y});
      }
    }
  EXPECT_NEAR(area, double(w) * h, 1e-6 * w * h);
  std::size_t unmatched_inside = 0;
  for (const auto& [ax, ay, bx, by] : edges) {
    if (edges.count({bx, by, ax, ay}) == 1) continue;
    const bool on_frame =
        (ax == bx && (ax == 0.0f || ax == float(w))) || (ay == by && (ay == 0.0f || ay == float(h)));
    unmatched_inside += !on_frame;
  }
  EXPECT_EQ(unmatched_inside, 0u) << "a boundary piece that only one region has";
}

TEST(RegionOutlines, ARectangleTurnsClockwiseWithItsCornersTakenOff) {
  const Labels l =
      make_labels(30, 20, [](int x, int y) { return x >= 4 && x < 24 && y >= 3 && y < 15 ? 7u : 0u; });
  const auto outlines = region_outlines(l, 30, 20);
  ASSERT_EQ(outlines.size(), 1u);
  EXPECT_EQ(outlines[0].label, 7u);
  ASSERT_EQ(outlines[0].rings.size(), 1u);
  const auto& ring = outlines[0].rings[0];
  EXPECT_GT(signed_area(ring), 0.0) << "clockwise on screen, y down";
  // Through the midpoints of the pixel edges: each corner loses a triangle of an eighth of a pixel, and
  // the simplification (0.4 px) may shave a little more near the corners.
  EXPECT_LE(signed_area(ring), 240.0 - 0.5 + 1e-6);
  EXPECT_GE(signed_area(ring), 240.0 - 2.0);
  EXPECT_LE(ring.size(), 12u) << "straight sides are one segment each";
  expect_rings_give_back_pixels(l, 30, 20, 1.0);
}

TEST(RegionOutlines, AnAnnulusHasAHoleTurningTheOtherWay) {
  const int n = 40;
  const Labels l = make_labels(n, n, [&](int x, int y) {
    const float r = std::hypot(x + 0.5f - n / 2.0f, y + 0.5f - n / 2.0f);
    return r < 8.0f ? 2u : (r < 16.0f ? 1u : 0u);
  });
  const auto outlines = region_outlines(l, n, n);
  ASSERT_EQ(outlines.size(), 2u);
  ASSERT_EQ(outlines[0].rings.size(), 2u) << "the annulus: outside and hole";
  ASSERT_EQ(outlines[1].rings.size(), 1u) << "the disk";
  const double outer = signed_area(outlines[0].rings[0]), hole = signed_area(outlines[0].rings[1]);
  EXPECT_GT(std::max(outer, hole), 0.0);
  EXPECT_LT(std::min(outer, hole), 0.0);
  EXPECT_NEAR(std::min(outer, hole), -signed_area(outlines[1].rings[0]), 1e-6)
      << "the hole is the disk's own boundary, backwards";
  EXPECT_NEAR(outer + hole, M_PI * (16 * 16 - 8 * 8), 0.03 * M_PI * 16 * 16);
  expect_rings_give_back_pixels(l, n, n, 0.99);
}

TEST(RegionOutlines, RandomBlobsTileTheImageExactly) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 4; ++trial) {
    const int w = 61, h = 47;
    // Blobs: the nearest of a dozen random sites (some corner to corner, some one pixel wide), then noise.
    std::vector<glm::vec2> sites(12);
    for (auto& s : sites)
      s = {std::uniform_real_distribution<float>(0, w)(rng),
           std::uniform_real_distribution<float>(0, h)(rng)};
    Labels l = make_labels(w, h, [&](int x, int y) {
      std::uint32_t best = 0;
      for (std::uint32_t i = 1; i < sites.size(); ++i)
        if (glm::distance(sites[i], glm::vec2(x, y)) < glm::distance(sites[best], glm::vec2(x, y))) best = i;
      return best + 1;
    });
    for (int k = 0; k < 150; ++k) l[rng() % l.size()] = 1 + rng() % 14;
    expect_exact_tiling(l, w, h);
    expect_rings_give_back_pixels(l, w, h, 0.97);
  }
}

TEST(RegionOutlines, ACheckerboardAndEmptyInputsDoNotBreakIt) {
  const Labels checker = make_labels(9, 7, [](int x, int y) { return (x + y) % 2 ? 1u : 2u; });
  expect_exact_tiling(checker, 9, 7);
  EXPECT_TRUE(region_outlines({}, 0, 0).empty());
  EXPECT_TRUE(region_outlines(Labels(12, 0), 4, 3).empty());
  EXPECT_TRUE(region_outlines(Labels(5, 1), 4, 3).empty()) << "the wrong size";
}

// A disk of two parts (left and right halves) with a contour stroke across its top half.
struct SplitDisk {
  static constexpr int kSize = 64;
  Image picture{kSize, kSize};
  std::vector<std::uint32_t> parts = std::vector<std::uint32_t>(std::size_t(kSize) * kSize, 0);
  std::vector<Stroke> strokes;
  SplitDisk() {
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        if (std::hypot(x + 0.5f - 32.0f, y + 0.5f - 32.0f) >= 28.0f) continue;
        const float t = float(x) / kSize;
        picture.at(x, y) = glm::vec4(glm::vec3(srgb_to_linear(0.2f + 0.7f * t)), 1.0f);
        parts[std::size_t(y) * kSize + x] = x < 32 ? 1 : 2;
      }
    Stroke s;
    s.kind = StrokeKind::contour;
    s.points = {{0.0f, 20.3f, 0.0f, 0.0f}, {64.0f, 20.7f, 0.0f, 0.0f}};
    strokes.push_back(s);
  }
};

TEST(FigureRegions, PartsAndContoursSplitTheFigureAndNothingIsLeftOut) {
  const SplitDisk disk;
  const auto regions = figure_regions(disk.picture, disk.parts, disk.strokes);
  std::set<std::uint32_t> labels;
  for (std::size_t i = 0; i < regions.size(); ++i) {
    EXPECT_EQ(regions[i] != 0, disk.parts[i] != 0) << "pixel " << i;
    labels.insert(regions[i]);
  }
  EXPECT_EQ(labels.size(), 5u) << "none, and each half above and below the line";
  // A pixel above and one below the line, in one part: different regions; the two parts: different.
  const auto at = [&](int x, int y) { return regions[std::size_t(y) * SplitDisk::kSize + x]; };
  EXPECT_NE(at(20, 12), at(20, 40));
  EXPECT_NE(at(20, 40), at(44, 40));
  // A stroke that is not a contour divides nothing.
  std::vector<Stroke> ridge = disk.strokes;
  ridge[0].kind = StrokeKind::ridge;
  const auto whole = figure_regions(disk.picture, disk.parts, ridge);
  EXPECT_EQ(std::set<std::uint32_t>(whole.begin(), whole.end()).size(), 3u);
  // Without parts, the picture's alpha is the figure, of one part.
  const auto by_alpha = figure_regions(disk.picture, {}, {});
  for (std::size_t i = 0; i < by_alpha.size(); ++i)
    ASSERT_EQ(by_alpha[i], disk.parts[i] != 0 ? 1u : 0u) << "pixel " << i;
}

TEST(ToneBands, AGradientFallsIntoBandsOfRisingLightnessAndTheLayerTilesTheFigure) {
  const SplitDisk disk;
  const auto regions = figure_regions(disk.picture, disk.parts, {});
  const auto bands = tone_bands(disk.picture, regions, 4);
  const VectorLayer layer = shading_region_layer(disk.picture, bands, "tones");
  EXPECT_EQ(layer.label, "0 tones");
  EXPECT_EQ(layer.paths.size(), 8u) << "four tones in each part";
  double area = 0.0;
  for (const VectorPath& p : layer.paths) {
    EXPECT_TRUE(p.closed);
    EXPECT_TRUE(p.edge);
    EXPECT_EQ(p.width, 0.0f);
    std::size_t start = 0;
    for (std::size_t r = 0; r <= p.ring_starts.size(); ++r) {
      const std::size_t end = r < p.ring_starts.size() ? p.ring_starts[r] : p.points.size();
      area += signed_area({p.points.begin() + start, p.points.begin() + end});
      start = end;
    }
  }
  std::size_t figure = 0;
  for (const std::uint32_t part : disk.parts) figure += part != 0;
  EXPECT_NEAR(area, double(figure), 0.02 * figure);
  // Along a row, the band changes only where the tone steps up: each band's pixels are lighter than the
  // last one's.
  float last = -1.0f;
  std::uint32_t band = 0;
  for (int x = 6; x < 58; ++x) {
    const std::size_t i = 32 * SplitDisk::kSize + x;
    if (bands[i] == band) continue;
    band = bands[i];
    const float lightness = linear_to_oklab(glm::vec3(disk.picture.pixels[i])).x;
    EXPECT_GT(lightness, last) << "x " << x;
    last = lightness;
  }
  EXPECT_THROW(tone_bands(disk.picture, regions, 0), Error);
}

}  // namespace
}  // namespace airbrush
