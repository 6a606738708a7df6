// Merging, cleaning and ordering polylines for pen plotters.
#include "airbrush/vector/pen_paths.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <glm/geometric.hpp>

namespace airbrush {
namespace {

VectorPath line(glm::vec2 a, glm::vec2 b) {
  VectorPath p;
  p.points = {a, 0.5f * (a + b), b};
  p.width = 1.0f;
  return p;
}

// A plain nearest-neighbour tour from the origin, written here independently: from the pen, the nearest end
// of any path not yet drawn (a closed path is entered and left at its first point).
double nearest_neighbour_travel(const std::vector<VectorPath>& paths) {
  std::vector<bool> done(paths.size(), false);
  glm::vec2 pen(0.0f);
  double travel = 0.0;
  for (std::size_t step = 0; step < paths.size(); ++step) {
    double best = 1e30;
    std::size_t bi = 0;
    bool back = false;
    for (std::size_t i = 0; i < paths.size(); ++i) {
      if (done[i]) continue;
      const double f = glm::length(pen - paths[i].points.front());
      const double b = glm::length(pen - paths[i].points.back());
      if (f < best) best = f, bi = i, back = false;
      if (!paths[i].closed && b < best) best = b, bi = i, back = true;
    }
    done[bi] = true;
    travel += best;
    const VectorPath& p = paths[bi];
    pen = p.closed ? p.points.front() : (back ? p.points.front() : p.points.back());
  }
  return travel;
}

TEST(MergePaths, JoinsEndsWithinTheToleranceEitherWayRound) {
  // Three pieces of one line, the middle one reversed, with gaps of 0.5 px; a fourth piece 5 px away.
  std::vector<VectorPath> paths = {line({0, 0}, {10, 0}), line({20.5f, 0}, {10.5f, 0}),
                                   line({21, 0}, {30, 0}), line({35, 0}, {40, 0})};
  merge_paths(paths, 1.0f);
  ASSERT_EQ(paths.size(), 2u);
  std::size_t longest = paths[0].points.size() > paths[1].points.size() ? 0 : 1;
  const VectorPath& joined = paths[longest];
  EXPECT_EQ(joined.points.size(), 9u);
  EXPECT_FALSE(joined.closed);
  // One run from one end to the other, monotone in x.
  const float dir = joined.points.back().x > joined.points.front().x ? 1.0f : -1.0f;
  for (std::size_t i = 1; i < joined.points.size(); ++i)
    EXPECT_GE(dir * (joined.points[i].x - joined.points[i - 1].x), 0.0f) << i;
  EXPECT_NEAR(path_length(joined), 30.0, 1.01);
}

TEST(MergePaths, NothingWithinToleranceStaysAsItIsAndALoopCloses) {
  std::vector<VectorPath> apart = {line({0, 0}, {10, 0}), line({12, 0}, {20, 0})};
  merge_paths(apart, 1.0f);
  EXPECT_EQ(apart.size(), 2u);
  // Four sides of a square, as four paths, their corners 0.3 px apart: one closed path.
  std::vector<VectorPath> square = {line({0, 0}, {10, 0}), line({10, 0.3f}, {10, 10}),
                                    line({10, 10.3f}, {0, 10.3f}), line({0, 10}, {0, 0.3f})};
  merge_paths(square, 1.0f);
  ASSERT_EQ(square.size(), 1u);
  EXPECT_TRUE(square[0].closed);
  EXPECT_NEAR(path_length(square[0]), 40.0, 1.5);
}

// Every turn of every path, and whether a point repeats the one before it (closed paths round the seam).
void expect_no_reversal_or_repeat(const std::vector<VectorPath>& paths) {
  for (const VectorPath& path : paths) {
    const std::vector<glm::vec2>& p = path.points;
    ASSERT_GE(p.size(), 2u);
    const std::size_t n = p.size();
    for (std::size_t i = 1; i < n; ++i)
      EXPECT_GT(glm::length(p[i] - p[i - 1]), 0.1f) << "repeated point " << i;
    for (std::size_t i = path.closed ? 0 : 1; i < (path.closed ? n : n - 1); ++i)
      EXPECT_FALSE(turns_back(p[(i + n - 1) % n], p[i], p[(i + 1) % n])) << "reversal at " << i;
  }
}

TEST(CleanPolylines, SpursAreCutRepeatsDroppedAndLongReversalsSplit) {
  VectorPath spurs;  // a spur at the start, a repeated point, a spur inside, a spur at the end
  spurs.points = {{10, 2}, {10, 0}, {10, 0.05f}, {10, 20}, {10, 40}, {12, 37}, {10, 60}, {10, 80}, {10, 77}};
  VectorPath back;  // out 30 px and back 20 px: split where it turns
  back.points = {{0, 0}, {30, 0}, {10, 0.5f}};
  VectorPath loop;  // a closed square with a 2 px spur on a corner, across the seam
  loop.points = {{0, 0}, {-1.4f, -1.4f}, {0, 0.05f}, {20, 0}, {20, 20}, {0, 20}};
  loop.closed = true;
  std::vector<VectorPath> paths = {spurs, back, loop};
  clean_polylines(paths);
  expect_no_reversal_or_repeat(paths);
  ASSERT_EQ(paths.size(), 4u);
  EXPECT_EQ(paths[0].points.front(), glm::vec2(10, 0)) << "the start's spur cut off";
  EXPECT_EQ(paths[0].points.back(), glm::vec2(10, 80)) << "the end's spur cut off";
  EXPECT_EQ(paths[0].points.size(), 5u) << "inner spur and repeat gone";
  EXPECT_EQ(paths[1].points, (std::vector<glm::vec2>{{0, 0}, {30, 0}}));
  EXPECT_EQ(paths[2].points, (std::vector<glm::vec2>{{30, 0}, {10, 0.5f}}));
  EXPECT_TRUE(paths[3].closed);
  EXPECT_EQ(paths[3].points.size(), 4u) << "the square's corners";
}

TEST(CleanPolylines, AHairpinAtEveryPointLeavesASegmentAndStylesStay) {
  VectorPath zigzag;
  for (int i = 0; i < 40; ++i) zigzag.points.push_back({static_cast<float>(i % 2) * 3.0f, 0.01f * i});
  zigzag.color = glm::vec3(0.2f, 0.3f, 0.4f), zigzag.width = 2.5f, zigzag.opacity = 0.7f;
  std::vector<VectorPath> paths = {zigzag};
  clean_polylines(paths);
  expect_no_reversal_or_repeat(paths);
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(paths[0].color, zigzag.color);
  EXPECT_EQ(paths[0].width, 2.5f);
  EXPECT_EQ(paths[0].opacity, 0.7f);
}

TEST(OrderPaths, NeverLongerThanNearestNeighbourAndShorterWhereItIsPoor) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 1000.0f);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<VectorPath> paths;
    for (int i = 0; i < 60; ++i) {
      const glm::vec2 a(u(rng), u(rng));
      paths.push_back(line(a, a + glm::vec2(u(rng), u(rng)) * 0.05f));
    }
    const double nn = nearest_neighbour_travel(paths);
    std::vector<VectorPath> ordered = paths;
    order_paths(ordered);
    ASSERT_EQ(ordered.size(), paths.size());
    EXPECT_LE(pen_up_travel(ordered), nn + 1e-6) << "trial " << trial;
    double down = 0, down_ordered = 0;
    for (const auto& p : paths) down += path_length(p);
    for (const auto& p : ordered) down_ordered += path_length(p);
    EXPECT_NEAR(down, down_ordered, 1e-3) << "every path is still drawn, whole";
  }
  // Dashes on a line at 5, -6 and 12: nearest neighbour from the origin goes 5, 12, -6 (29.5 px up); going
  // to -6 first saves 6.5 (a move that reversing runs of paths alone cannot reach without a longer tour).
  std::vector<VectorPath> row;
  for (float x : {5.0f, -6.0f, 12.0f}) row.push_back(line({x, 0}, {x + 0.5f, 0}));
  EXPECT_NEAR(nearest_neighbour_travel(row), 29.5, 1e-3);
  std::vector<VectorPath> ordered = row;
  order_paths(ordered);
  EXPECT_NEAR(pen_up_travel(ordered), 23.0, 1e-3);
}

// The order is 2-optimal: no reversal of a run of paths (each open one in it turned round) shortens the
// pen-up travel, checked here by trying every run.
TEST(OrderPaths, NoReversalOfARunOfPathsShortensTheTour) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0.0f, 1000.0f);
  for (int trial = 0; trial < 8; ++trial) {
    std::vector<VectorPath> paths;
    for (int i = 0; i < 50; ++i) {
      const glm::vec2 a(u(rng), u(rng));
      paths.push_back(line(a, a + glm::vec2(u(rng) - 500.0f, u(rng) - 500.0f) * 0.1f));
    }
    order_paths(paths);
    const double travel = pen_up_travel(paths);
    for (std::size_t i = 0; i < paths.size(); ++i)
      for (std::size_t j = i + 1; j <= paths.size(); ++j) {
        std::vector<VectorPath> turned = paths;
        std::reverse(turned.begin() + i, turned.begin() + j);
        for (std::size_t k = i; k < j; ++k) std::reverse(turned[k].points.begin(), turned[k].points.end());
        ASSERT_GE(pen_up_travel(turned), travel - 0.01)
            << "trial " << trial << ": reversing " << i << ".." << j - 1;
      }
  }
}

TEST(OrderPaths, ClosedPathsAreEnteredAndLeftAtTheirStart) {
  VectorPath ring;
  for (int i = 0; i < 16; ++i)
    ring.points.emplace_back(100 + 10 * std::cos(i * 0.3927f), 100 + 10 * std::sin(i * 0.3927f));
  ring.closed = true;
  std::vector<VectorPath> paths = {ring, line({0, 5}, {0, 50})};
  order_paths(paths);
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_FALSE(paths[0].closed) << "the open path near the origin comes first";
  EXPECT_NEAR(pen_up_travel(paths), 5.0 + glm::length(glm::vec2(0, 50) - ring.points.front()), 1e-3);
}

}  // namespace
}  // namespace airbrush
