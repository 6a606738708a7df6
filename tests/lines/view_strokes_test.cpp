// Strokes: chaining, the CPU depth raster, visibility, and the strokes of analytic shapes.
#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "../test_support.h"
#include "airbrush/core/error.h"
#include "airbrush/geometry/load_mesh.h"
#include "airbrush/geometry/procedural.h"
#include "airbrush/geometry/topology.h"
#include "airbrush/lines/chains.h"
#include "airbrush/lines/extract_lines.h"
#include "airbrush/lines/line_hierarchy.h"
#include "airbrush/lines/view_strokes.h"

namespace airbrush {
namespace {

// A camera at distance `distance` on the +z axis (perspective, field of view `fov` across the image) or
// looking down -z (orthographic, the image spanning [-half, half]).
StrokeCamera z_camera(bool orthographic, int size, float distance = 4.0f, float fov_degrees = 40.0f,
                      float half = 1.25f) {
  StrokeCamera c;
  c.width = c.height = size;
  c.view = glm::lookAt(glm::vec3(0, 0, distance), glm::vec3(0), glm::vec3(0, 1, 0));
  c.projection = orthographic ? glm::ortho(-half, half, -half, half, 0.1f, 2.0f * distance)
                              : glm::perspective(glm::radians(fov_degrees), 1.0f, 0.1f, 2.0f * distance);
  c.line_view = orthographic ? View::ortho({0, 0, -1}) : View::perspective({0, 0, distance});
  c.light = glm::normalize(glm::vec3(-0.5f, 0.6f, 0.6f));
  return c;
}

StrokeSettings only(std::initializer_list<StrokeKind> kinds) {
  StrokeSettings s;
  s.kinds.fill(false);
  for (StrokeKind k : kinds) s.kinds[static_cast<std::size_t>(k)] = true;
  return s;
}

std::vector<Stroke> strokes_of(const MeshTopology& t, const StrokeCamera& c, const StrokeSettings& s,
                               StrokeStats* stats = nullptr, bool hierarchy = false) {
  DepthRaster depth;
  rasterize_depth(t.positions, t.triangles, c.view, c.projection, c.width, c.height, depth);
  std::vector<Stroke> out;
  const LineHierarchy h = hierarchy ? LineHierarchy(t, true) : LineHierarchy();
  build_view_strokes(LineSearch(t, hierarchy ? &h : nullptr), c, s, &depth, nullptr, out, stats);
  return out;
}

TEST(ChainEdges, EveryEdgeOnceAndStraightestAtJunctions) {
  // A plus sign (a 4-way junction at vertex 0) and a separate triangle loop.
  const std::vector<glm::vec3> p = {{0, 0, 0},  {1, 0, 0}, {-1, 0, 0}, {0, 1, 0},
                                    {0, -1, 0}, {5, 0, 0}, {6, 0, 0},  {5, 1, 0}};
  const std::vector<glm::uvec2> edges = {{0, 1}, {0, 3}, {2, 0}, {4, 0}, {5, 6}, {6, 7}, {7, 5}};
  std::vector<EdgeChain> chains;
  chain_edges(edges, p, chains);
  ASSERT_EQ(chains.size(), 3u);
  std::vector<int> seen(edges.size(), 0);
  for (const EdgeChain& c : chains) {
    ASSERT_EQ(c.edges.size() + (c.closed ? 0 : 1), c.vertices.size());
    for (std::size_t i = 0; i < c.edges.size(); ++i) {
      ++seen[c.edges[i]];
      const glm::uvec2 e = edges[c.edges[i]];
      const std::uint32_t a = c.vertices[i], b = c.vertices[(i + 1) % c.vertices.size()];
      EXPECT_TRUE((e.x == a && e.y == b) || (e.x == b && e.y == a));
    }
    if (!c.closed) {
      // The straight-through pairs: {1, 0, 2} and {3, 0, 4} in some direction.
      std::vector<std::uint32_t> v = c.vertices;
      std::sort(v.begin(), v.end());
      EXPECT_TRUE(v == std::vector<std::uint32_t>({0, 1, 2}) || v == std::vector<std::uint32_t>({0, 3, 4}));
    }
  }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), long(edges.size()));
  EXPECT_EQ(std::count_if(chains.begin(), chains.end(), [](const EdgeChain& c) { return c.closed; }), 1);
}

TEST(ChainEdges, EveryPolygonalSilhouetteEdgeOfEverySharedMeshIsInExactlyOneChain) {
  AIRBRUSH_REQUIRE_SHARED_DATA();
  int meshes = 0;
  for (const auto& path : test::shared_meshes()) {
    Mesh mesh;
    try {
      mesh = load_mesh(path.string());
    } catch (const Error&) {
      continue;  // the awkward set has files that are meant to fail
    }
    const MeshTopology t = build_topology(mesh);
    if (t.face_count() == 0) continue;
    ++meshes;
    const Bounds b = compute_bounds(t.positions);
    const View view =
        View::perspective(b.center() + glm::vec3(0.3f, 0.2f, 1.0f) * 3.0f * glm::length(b.max - b.min));
    const FeatureLines lines = extract_lines(t, view, LineParams{});
    std::vector<glm::uvec2> edges = lines[LineKind::contour_warm];
    edges.insert(edges.end(), lines[LineKind::contour_cool].begin(), lines[LineKind::contour_cool].end());
    std::vector<EdgeChain> chains;
    chain_edges(edges, t.positions, chains);
    std::vector<int> seen(edges.size(), 0);
    for (const EdgeChain& c : chains)
      for (std::uint32_t e : c.edges) ++seen[e];
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), long(edges.size())) << path;
    // Chaining joins: far fewer chains than edges on a real mesh.
    if (edges.size() > 100) {
      EXPECT_LT(chains.size(), edges.size() / 2) << path;
    }
  }
  EXPECT_GT(meshes, 5);
}

TEST(ChainContours, ASpheresContourIsOneClosedLoop) {
  const MeshTopology t = build_topology(make_sphere(48));
  std::vector<ContourSegment> segments;
  ContourScratch scratch;
  extract_contours(t, View::perspective({0.3f, 0.2f, 5.0f}), segments, scratch);
  std::vector<ContourChain> chains;
  chain_contours(segments, chains);
  ASSERT_EQ(chains.size(), 1u);
  EXPECT_TRUE(chains[0].closed);
  EXPECT_EQ(chains[0].points.size(), segments.size());
}

// Chaining by stepping across faces gives exactly the chains of the table of start edges, on closed,
// open, non-manifold and badly oriented meshes alike.
TEST(ChainContours, AcrossFacesGivesTheChainsOfTheTableOnEveryMesh) {
  std::vector<std::pair<std::string, Mesh>> meshes = {{"sphere", make_sphere(40)},
                                                      {"head", load_mesh("builtin:head")},
                                                      {"torus", load_mesh("builtin:torus")}};
  // Three sheets on one edge, a fan of unequal pages: a non-manifold edge the contour ends on.
  Mesh book;
  book.positions = {{0, -1, 0}, {0, 1, 0}, {1, 0, 0.3f}, {-1, 0, 0.2f}, {0.2f, 0, -1}};
  book.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  meshes.emplace_back("book", book);
  if (!test::shared_data().empty())
    for (const auto& path : test::shared_meshes()) {
      try {
        Mesh mesh = load_mesh(path.string());
        if (mesh.triangles.size() < 300000) meshes.emplace_back(path.filename().string(), std::move(mesh));
      } catch (const Error&) {
        // the awkward set has files that are meant to fail
      }
    }
  std::size_t ending_on_nonmanifold = 0;
  for (const auto& [name, mesh] : meshes) {
    const MeshTopology t = build_topology(mesh);
    if (t.face_count() == 0) continue;
    const FaceAdjacency adjacency = face_adjacency(t);
    const Bounds b = compute_bounds(t.positions);
    const float size = glm::length(b.max - b.min);
    for (const glm::vec3 d :
         {glm::vec3(0.3f, 0.2f, 1.0f), glm::vec3(-1.0f, 0.4f, 0.1f), glm::vec3(0, -1, 0.3f)}) {
      std::vector<ContourSegment> segments;
      ContourScratch scratch;
      extract_contours(t, View::perspective(b.center() + 3.0f * size * d), segments, scratch);
      std::vector<ContourChain> by_table, across;
      chain_contours(segments, by_table);
      ChainScratch reused;
      for (int twice = 0; twice < 2; ++twice)  // the face map is left clean for the next call
        chain_contours(segments, ContourSurface{t, adjacency}, across, &reused);
      ASSERT_EQ(across.size(), by_table.size()) << name;
      for (std::size_t c = 0; c < by_table.size(); ++c) {
        EXPECT_EQ(across[c].points, by_table[c].points) << name << " chain " << c;
        EXPECT_EQ(across[c].segments, by_table[c].segments) << name << " chain " << c;
        EXPECT_EQ(across[c].closed, by_table[c].closed) << name << " chain " << c;
      }
      for (const ContourSegment& s : segments) {
        const int k = edge_of_triangle(t.triangles[s.face], s.to.edge);
        ASSERT_LT(k, 3);
        const std::uint32_t a = adjacency.across[3 * std::size_t(s.face) + k];
        ending_on_nonmanifold += a != kBoundaryEdge && (a & FaceAdjacency::kNonmanifoldBit);
      }
    }
  }
  EXPECT_GT(ending_on_nonmanifold, 0u) << "the non-manifold case was met";
}

TEST(DepthRaster, ASpheresDepthAtTheCentreAndOutside) {
  const MeshTopology t = build_topology(make_sphere(64));
  for (bool ortho : {false, true}) {
    const StrokeCamera c = z_camera(ortho, 65);
    DepthRaster d;
    rasterize_depth(t.positions, t.triangles, c.view, c.projection, c.width, c.height, d);
    EXPECT_NEAR(d.at(32, 32), 3.0f, 2e-3f) << ortho;  // the nearest point of the sphere, 4 - 1
    EXPECT_EQ(d.at(0, 0), DepthRaster::kEmpty);
  }
}

// The analytic contour's radius on screen, in pixels from the image centre.
float analytic_contour_radius(const StrokeCamera& c, bool ortho, float distance) {
  // Orthographic: the unit circle z = 0. Perspective: the circle where the eye's tangent cone touches the
  // sphere, at z = 1/d with radius sqrt(1 - 1/d^2).
  const glm::vec3 p = ortho ? glm::vec3(1, 0, 0)
                            : glm::vec3(std::sqrt(1.0f - 1.0f / (distance * distance)), 0, 1.0f / distance);
  const glm::vec4 clip = c.projection * c.view * glm::vec4(p, 1.0f);
  return clip.x / clip.w * 0.5f * float(c.width);
}

TEST(ViewStrokes, ASpheresSmoothContourIsOneClosedStrokeOnTheAnalyticCircle) {
  const MeshTopology t = build_topology(make_sphere(256));
  for (bool ortho : {true, false}) {
    const StrokeCamera c = z_camera(ortho, 1024);
    const std::vector<Stroke> strokes = strokes_of(t, c, only({StrokeKind::contour}));
    ASSERT_EQ(strokes.size(), 1u) << ortho;
    const Stroke& s = strokes[0];
    EXPECT_TRUE(s.closed);
    EXPECT_TRUE(s.visible);
    const float r = analytic_contour_radius(c, ortho, 4.0f);
    float worst = 0.0f;
    for (const glm::vec4& p : s.points)
      worst = std::max(worst, std::abs(glm::length(glm::vec2(p) - glm::vec2(512.0f)) - r));
    EXPECT_LT(worst, 0.05f) << (ortho ? "orthographic" : "perspective") << ", radius " << r;
    // Warm towards the light (upper left), cool away from it, and both along the one stroke.
    float warm_max = 0.0f, warm_min = 1.0f;
    for (const glm::vec4& p : s.points)
      warm_max = std::max(warm_max, p.w), warm_min = std::min(warm_min, p.w);
    EXPECT_EQ(warm_max, 1.0f);
    EXPECT_EQ(warm_min, 0.0f);
    // The hierarchy's search gives the same stroke.
    const std::vector<Stroke> again = strokes_of(t, c, only({StrokeKind::contour}), nullptr, true);
    ASSERT_EQ(again.size(), 1u);
    EXPECT_EQ(again[0].points, s.points);
  }
}

TEST(ViewStrokes, ATorusFaceOnHasTwoClosedLoopsAndFromAboveAPartlyHiddenInnerOne) {
  // An odd number of sides, and the view a hundredth of a radian off the axis: no ring of vertices lies
  // exactly on the contour (where g is 0 at every vertex of the ring).
  const MeshTopology t = build_topology(make_torus(1.0f, 0.35f, 128, 63));
  // Face on: along the axis (y), two circles of radius R + r and R - r.
  StrokeCamera c = z_camera(true, 800, 4.0f, 40.0f, 1.5f);
  const glm::vec3 above(0.0f, 4.0f, 0.04f);
  c.view = glm::lookAt(above, glm::vec3(0), glm::vec3(0, 0, -1));
  c.line_view = View::ortho(-above);
  std::vector<Stroke> strokes = strokes_of(t, c, only({StrokeKind::contour}));
  ASSERT_EQ(strokes.size(), 2u);
  std::vector<float> radii;
  for (const Stroke& s : strokes) {
    EXPECT_TRUE(s.closed);
    float mean = 0.0f;
    for (const glm::vec4& p : s.points) mean += glm::length(glm::vec2(p) - glm::vec2(400.0f));
    radii.push_back(mean / float(s.points.size()) / (400.0f / 1.5f));
  }
  std::sort(radii.begin(), radii.end());
  EXPECT_NEAR(radii[0], 0.65f, 0.01f);
  EXPECT_NEAR(radii[1], 1.35f, 0.01f);

  // From 25 degrees above the ring's plane: the outer loop whole, the inner one cut by the near tube.
  const glm::vec3 eye = 4.0f * glm::vec3(0, std::sin(glm::radians(25.0f)), std::cos(glm::radians(25.0f)));
  c.view = glm::lookAt(eye, glm::vec3(0), glm::vec3(0, 1, 0));
  c.line_view = View::ortho(-eye);
  StrokeStats stats;
  strokes = strokes_of(t, c, only({StrokeKind::contour}), &stats);
  EXPECT_EQ(stats.chains[0], 2u);
  const auto closed = std::count_if(strokes.begin(), strokes.end(), [](const Stroke& s) { return s.closed; });
  EXPECT_EQ(closed, 1);
  EXPECT_GE(strokes.size(), 2u);  // the outer loop, and the inner loop's visible part(s)
  StrokeSettings with_hidden = only({StrokeKind::contour});
  with_hidden.keep_hidden = true;
  const std::vector<Stroke> all = strokes_of(t, c, with_hidden);
  EXPECT_TRUE(std::any_of(all.begin(), all.end(), [](const Stroke& s) { return !s.visible; }));
}

// A folded sheet: two planes meeting at a convex ridge along x, each sloping down at `slope`, with the ridge
// vertices' heights jittered so the dihedral angle wanders along it.
Mesh noisy_ridge(float jitter) {
  Mesh m;
  const int nx = 81, nu = 9;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> noise(-jitter, jitter);
  const float slope = std::tan(glm::radians(22.5f));  // a 45 degree crease
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nu; ++j) {
      const float u = -1.0f + 2.0f * float(j) / float(nu - 1);
      const float x = -2.0f + 4.0f * float(i) / float(nx - 1);
      const float z = -slope * std::abs(u) + (j == nu / 2 ? noise(rng) : 0.0f);
      m.positions.push_back({x, u, z});
    }
  auto at = [&](int i, int j) { return std::uint32_t(i * nu + j); };
  for (int i = 0; i + 1 < nx; ++i)
    for (int j = 0; j + 1 < nu; ++j) {
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return m;
}

TEST(ViewStrokes, ANoisyCreaseIsOneStrokeWithHysteresis) {
  const MeshTopology t = build_topology(noisy_ridge(0.02f));
  const StrokeCamera c = z_camera(true, 800, 4.0f, 40.0f, 2.5f);
  StrokeSettings s = only({StrokeKind::ridge});
  s.crease_degrees = 45.0f;
  s.crease_low_degrees = 25.0f;
  const std::vector<Stroke> with = strokes_of(t, c, s);
  ASSERT_EQ(with.size(), 1u);
  EXPECT_GT(with[0].screen_length(), 0.95f * 4.0f * 800.0f / 5.0f);  // the ridge's whole length
  for (const glm::vec4& p : with[0].points) EXPECT_EQ(p.w, 1.0f);    // ridges are warm
  // Without hysteresis the same crease falls apart into dashes.
  s.crease_low_degrees = s.crease_degrees;
  s.min_length_pixels = 0.0f;
  EXPECT_GT(strokes_of(t, c, s).size(), 3u);
}

TEST(ViewStrokes, AHiddenSphereBehindAnotherIsSplitAndShortStrokesAreDropped) {
  Mesh two = make_sphere(96), far = make_sphere(96);
  for (glm::vec3& p : far.positions) p = p * 0.8f + glm::vec3(0.9f, 0.0f, -2.5f);
  const auto base = std::uint32_t(two.positions.size());
  two.positions.insert(two.positions.end(), far.positions.begin(), far.positions.end());
  for (glm::uvec3 tri : far.triangles) two.triangles.push_back(tri + glm::uvec3(base));
  const MeshTopology t = build_topology(two);
  const StrokeCamera c = z_camera(false, 600, 6.0f, 50.0f);
  std::vector<Stroke> strokes = strokes_of(t, c, only({StrokeKind::contour}));
  // The near sphere's loop, closed; the far one's visible arc, open.
  ASSERT_EQ(strokes.size(), 2u);
  EXPECT_EQ(std::count_if(strokes.begin(), strokes.end(), [](const Stroke& s) { return s.closed; }), 1);
  // A minimum length longer than the far arc drops it.
  StrokeSettings s = only({StrokeKind::contour});
  s.min_length_pixels = 1e5f;
  StrokeStats stats;
  EXPECT_TRUE(strokes_of(t, c, s, &stats).empty());
  EXPECT_EQ(stats.dropped_short, 2u);
}

}  // namespace
}  // namespace airbrush

namespace airbrush {
namespace {

TEST(ViewStrokes, SuggestiveContoursAndCurvatureLinesBecomeFadedStrokes) {
  Mesh m = make_sphere(160);
  const glm::vec3 axis = glm::normalize(glm::vec3(1, 0, 1));
  for (glm::vec3& p : m.positions) {
    const float a = std::acos(std::clamp(glm::dot(glm::normalize(p), axis), -1.0f, 1.0f));
    p *= 1.0f + 0.5f * std::exp(-a * a / (2.0f * 0.25f * 0.25f));
  }
  const MeshTopology t = build_topology(m);
  StrokeCamera c = z_camera(true, 800, 4.0f, 40.0f, 1.8f);
  c.radius = 1.5f;
  StrokeStats stats;
  StrokeSettings s = only({StrokeKind::suggestive, StrokeKind::curvature_ridge});
  const std::vector<Stroke> strokes = strokes_of(t, c, s, &stats);
  EXPECT_GE(stats.strokes[static_cast<std::size_t>(StrokeKind::suggestive)], 1u);
  for (const Stroke& st : strokes) {
    ASSERT_EQ(st.fade.size(), st.points.size());
    for (float f : st.fade) {
      EXPECT_GE(f, 0.0f);
      EXPECT_LE(f, 1.0f);
    }
  }
  // None on a plain sphere.
  const MeshTopology sphere = build_topology(make_sphere(96));
  c.radius = 1.0f;
  EXPECT_TRUE(strokes_of(sphere, c, only({StrokeKind::suggestive})).empty());
}

TEST(ViewStrokes, VisibilityIsCutWithinHalfAPixelOfWhereItChanges) {
  // A fine sphere's contour, a circle of 40 px about (50, 50) with a few points a pixel, behind an occluder
  // over the rows above 50. A point is visible where some pixel of the 3x3 around it shows what is behind
  // it, so from y = 49 on; the contour crosses that row upright, so each cut, half-way between two samples
  // a pixel apart along the stroke, lies within half a pixel of it, and the points past it move over.
  const MeshTopology t = build_topology(make_sphere(256));
  const StrokeCamera c = z_camera(true, 100, 4.0f, 40.0f, 1.25f);
  DepthRaster depth;
  rasterize_depth(t.positions, t.triangles, c.view, c.projection, c.width, c.height, depth);
  for (int y = 0; y < 50; ++y)
    for (int x = 0; x < c.width; ++x) depth.depth[std::size_t(y) * c.width + x] = 0.01f;
  StrokeSettings s = only({StrokeKind::contour});
  s.keep_hidden = true;
  std::vector<Stroke> strokes;
  build_view_strokes(LineSearch(t, nullptr), c, s, &depth, nullptr, strokes);
  ASSERT_EQ(strokes.size(), 2u);
  const Stroke& seen = strokes[0].visible ? strokes[0] : strokes[1];
  const Stroke& hidden = strokes[0].visible ? strokes[1] : strokes[0];
  ASSERT_TRUE(seen.visible);
  ASSERT_FALSE(hidden.visible);
  EXPECT_FALSE(seen.closed);
  const float circle = 2.0f * glm::pi<float>() * 40.0f;
  EXPECT_GT(float(seen.points.size() + hidden.points.size()),
            2.0f * circle);  // points closer than the samples
  for (const glm::vec4& p : {seen.points.front(), seen.points.back()}) EXPECT_NEAR(p.y, 49.0f, 0.5f);
  for (const glm::vec4& p : seen.points) EXPECT_GE(p.y, 48.5f);
  for (const glm::vec4& p : hidden.points) EXPECT_LE(p.y, 49.5f);
  // The two pieces meet at the cuts, and together are the whole circle: its every point once, and the two
  // cuts in both.
  std::vector<Stroke> whole;
  build_view_strokes(LineSearch(t, nullptr), c, s, nullptr, nullptr, whole);
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_EQ(seen.points.size() + hidden.points.size(), whole[0].points.size() + 4);
  EXPECT_EQ(glm::vec2(seen.points.front()), glm::vec2(hidden.points.back()));
  EXPECT_EQ(glm::vec2(seen.points.back()), glm::vec2(hidden.points.front()));
  EXPECT_NEAR(seen.screen_length() + hidden.screen_length(), circle, 0.5f);
}

}  // namespace
}  // namespace airbrush
