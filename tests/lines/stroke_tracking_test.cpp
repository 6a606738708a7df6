// Strokes tracked through sequences: surface points that project onto their stroke, identities kept while a
// stroke persists, u carried along with the figure's motion (pop and drift measured as the CLI does).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "airbrush/geometry/procedural.h"
#include "airbrush/geometry/topology.h"
#include "airbrush/lines/depth_raster.h"
#include "airbrush/lines/mesh_data.h"
#include "airbrush/lines/stroke_coherence.h"
#include "airbrush/lines/stroke_tracking.h"
#include "airbrush/lines/view_request.h"
#include "airbrush/lines/view_strokes.h"

namespace airbrush {
namespace {

StrokeSettings tracked_kinds(std::initializer_list<StrokeKind> kinds) {
  StrokeSettings s;
  s.kinds.fill(false);
  for (StrokeKind k : kinds) s.kinds[static_cast<std::size_t>(k)] = true;
  s.surface_points = true;
  return s;
}

// Frame `degrees` of a turntable of `mesh` at 400x400, framed as render frames it.
Camera turntable_camera(const MeshData& mesh, float degrees, int size = 400) {
  ViewRequest r;
  r.width = r.height = size;
  return frame_view(r, mesh.frame_bounds(), degrees, true);
}

std::vector<Stroke> strokes_of(const MeshData& mesh, const Camera& camera, const StrokeSettings& settings) {
  std::vector<Stroke> out;
  find_view_strokes(mesh, camera, glm::vec3(0, 0, 1), settings, nullptr, SearchMethod::hierarchy, out);
  return out;
}

// The length of a loop's u from its first point around to it again.
float u_period_of(const Stroke& s) {
  float closing = glm::length(glm::vec2(s.points.front()) - glm::vec2(s.points.back()));
  float along = 0.0f;
  for (std::size_t i = 1; i < s.points.size(); ++i)
    along += glm::length(glm::vec2(s.points[i]) - glm::vec2(s.points[i - 1]));
  return (s.u.back() - s.u.front()) * (along + closing) / along;
}

glm::vec2 project(const Camera& c, const glm::vec3& p) {
  const glm::vec4 clip = c.projection * (c.view * glm::vec4(p, 1.0f));
  return {(clip.x / clip.w * 0.5f + 0.5f) * float(c.width),
          (0.5f - clip.y / clip.w * 0.5f) * float(c.height)};
}

TEST(StrokeTracking, SurfacePointsProjectOntoTheirStrokes) {
  const auto mesh = make_mesh_data(build_topology(make_torus()));
  const Camera camera = turntable_camera(*mesh, 30.0f);
  StrokeSettings settings = tracked_kinds({StrokeKind::contour, StrokeKind::silhouette, StrokeKind::ridge});
  settings.crease_degrees = settings.crease_low_degrees = 5.0f;
  const std::vector<Stroke> strokes = strokes_of(*mesh, camera, settings);
  ASSERT_FALSE(strokes.empty());
  std::size_t checked = 0;
  for (const Stroke& s : strokes) {
    ASSERT_EQ(s.surface.size(), s.points.size()) << stroke_kind_name(s.kind);
    for (std::size_t i = 0; i < s.points.size(); ++i, ++checked) {
      float sum = 0.0f;
      for (float w : s.surface[i].weight) sum += w;
      EXPECT_NEAR(sum, 1.0f, 1e-5f);
      const glm::vec2 q = project(camera, s.surface[i].on(mesh->topology().positions));
      EXPECT_LT(glm::length(q - glm::vec2(s.points[i])), 0.02f) << stroke_kind_name(s.kind) << " point " << i;
    }
  }
  EXPECT_GT(checked, 200u);
  // Without the setting, no surface points are kept.
  settings.surface_points = false;
  for (const Stroke& s : strokes_of(*mesh, camera, settings)) EXPECT_TRUE(s.surface.empty());
}

TEST(StrokeTracking, ASphereTurningKeepsOneContourStrokeWithOneIdAndNoDrift) {
  // Orthographic, turning about the vertical: the contour stays a circle on screen, and the surface points
  // on it barely move (in perspective they slide along it near its top and bottom, the opposite ways: u
  // in pixels along a loop cannot follow both; the head's measures in the CLI's test hold there).
  const auto mesh = make_mesh_data(build_topology(make_sphere(64)));
  const StrokeSettings settings = tracked_kinds({StrokeKind::contour});
  StrokeTracker tracker;
  CoherenceMeter meter;
  std::uint32_t id = 0;
  glm::vec2 seam(0.0f);
  for (int frame = 0; frame < 40; ++frame) {
    ViewRequest r;
    r.width = r.height = 400;
    r.camera.orthographic = true;
    const Camera camera = frame_view(r, mesh->frame_bounds(), float(frame), true);
    std::vector<Stroke> strokes = strokes_of(*mesh, camera, settings);
    ASSERT_EQ(strokes.size(), 1u) << "frame " << frame;
    tracker.track(strokes, camera);
    meter.add(strokes, camera);
    const Stroke& s = strokes[0];
    ASSERT_TRUE(s.closed);
    ASSERT_EQ(s.u.size(), s.points.size());
    EXPECT_TRUE(std::is_sorted(s.u.begin(), s.u.end())) << "u grows along the stroke, frame " << frame;
    if (frame == 0) {
      id = s.id;
      seam = glm::vec2(s.points[0]);
      continue;
    }
    EXPECT_EQ(s.id, id) << "frame " << frame;
    // The loop starts where its u wraps, which stays put on the figure: here, on screen too (at one end or
    // the other of the segment that crosses it, 8.5 px long over the pole).
    EXPECT_LT(glm::length(glm::vec2(s.points[0]) - seam), 9.0f) << "frame " << frame;
  }
  EXPECT_EQ(meter.steps(), 39u);
  EXPECT_LT(meter.pop(), 0.002);
  EXPECT_LT(meter.drift(), 0.05);
}

TEST(StrokeTracking, ASphereSpinningAboutTheViewKeepsItsParameterOnTheSurface) {
  // Spun about the line of sight, 1 degree a frame (a mesh sequence): the contour stays put on screen while
  // the surface slides along it, about 2.6 pixels a frame, and u goes with the surface.
  const Mesh sphere = make_sphere(64);
  const auto start = make_mesh_data(build_topology(sphere));
  ViewRequest r;
  r.width = r.height = 400;
  const Camera camera = frame_view(r, start->frame_bounds());
  const glm::vec3 axis = glm::normalize(glm::vec3(glm::inverse(camera.view) * glm::vec4(0, 0, 1, 0)));
  const StrokeSettings settings = tracked_kinds({StrokeKind::contour});
  StrokeTracker tracker;
  CoherenceMeter meter;
  std::uint32_t id = 0;
  float u_at_top = 0.0f;
  for (int frame = 0; frame < 20; ++frame) {
    Mesh turned = sphere;
    const glm::mat4 spin = glm::rotate(glm::mat4(1.0f), glm::radians(float(frame)), axis);
    for (glm::vec3& p : turned.positions) p = glm::vec3(spin * glm::vec4(p, 1.0f));
    const auto mesh = make_mesh_data(build_topology(turned));
    std::vector<Stroke> strokes = strokes_of(*mesh, camera, settings);
    ASSERT_EQ(strokes.size(), 1u);
    tracker.track(strokes, camera, &mesh->topology().positions);
    meter.add(strokes, camera, &mesh->topology().positions);
    // u where the contour crosses the vertical through the centre, above it.
    const Stroke& s = strokes[0];
    float u = -1.0f;
    for (std::size_t i = 0; i + 1 < s.points.size(); ++i) {
      const glm::vec4 a = s.points[i], b = s.points[i + 1];
      if (a.y < 200.0f && (a.x - 200.0f) * (b.x - 200.0f) <= 0.0f && a.x != b.x)
        u = s.u[i] + (s.u[i + 1] - s.u[i]) * (200.0f - a.x) / (b.x - a.x);
    }
    ASSERT_GE(u, 0.0f) << "frame " << frame;
    if (frame == 0) {
      id = s.id, u_at_top = u;
      continue;
    }
    EXPECT_EQ(s.id, id);
    EXPECT_EQ(tracker.stats().kept, 1u);
    const float moved = std::abs(std::remainder(u - u_at_top, u_period_of(s)));
    // The surface there moves 174 px x 1 degree = 3.0 px a frame along the contour.
    EXPECT_NEAR(moved, 3.0f, 0.3f) << "u slides with the surface, frame " << frame;
    u_at_top = u;
  }
  EXPECT_LT(meter.pop(), 0.002);
  EXPECT_LT(meter.drift(), 0.1);
}

// An orthographic camera looking down -z at the unit square, 200 pixels across.
Camera flat_camera() {
  Camera c;
  c.view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
  c.projection = glm::ortho(-1.0f, 1.0f, -1.0f, 1.0f, 0.1f, 10.0f);
  c.orthographic = true;
  c.width = c.height = 200;
  return c;
}

// A straight ridge stroke on screen from x0 to x1 at row y, a point a pixel.
Stroke line(float x0, float x1, float y = 100.0f) {
  Stroke s;
  s.kind = StrokeKind::ridge;
  for (float x = x0; x <= x1 + 1e-3f; x += 1.0f) s.points.emplace_back(x, y, 5.0f, 1.0f);
  return s;
}

TEST(StrokeTracking, AStrokeRunningTheOtherWayIsTurnedBackWithItsParameter) {
  const Camera camera = flat_camera();
  StrokeTracker tracker;
  std::vector<Stroke> first = {line(20, 150)};
  tracker.track(first, camera);
  std::vector<Stroke> second = {line(20, 150)};
  std::reverse(second[0].points.begin(), second[0].points.end());
  tracker.track(second, camera);
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(second[0].id, first[0].id);
  EXPECT_EQ(second[0].points.front().x, 20.0f) << "turned back to run as before";
  for (std::size_t i = 0; i < first[0].u.size(); ++i) EXPECT_NEAR(second[0].u[i], first[0].u[i], 1e-3f);
  EXPECT_EQ(tracker.stats().kept, 1u);
}

TEST(StrokeTracking, ASplitStrokeKeepsItsIdOnTheLargerPieceAndItsParameterOnBoth) {
  const Camera camera = flat_camera();
  StrokeTracker tracker;
  std::vector<Stroke> first = {line(10, 190)};
  tracker.track(first, camera);
  std::vector<Stroke> second = {line(150, 190), line(10, 140)};
  tracker.track(second, camera);
  EXPECT_EQ(second[1].id, first[0].id) << "the larger piece";
  EXPECT_NE(second[0].id, first[0].id);
  EXPECT_NE(second[0].id, 0u);
  EXPECT_NEAR(second[0].u.front(), 140.0f, 1e-3f) << "the smaller piece goes on with its parent's u";
  EXPECT_NEAR(second[1].u.front(), 0.0f, 1e-3f);
  EXPECT_EQ(tracker.stats().kept, 1u);
  EXPECT_EQ(tracker.stats().inherited, 1u);
  // A stroke far from any of the last frame's is new, with u from 0.
  std::vector<Stroke> third = {line(10, 190), line(10, 190, 20.0f)};
  tracker.track(third, camera);
  EXPECT_EQ(third[0].id, first[0].id);
  EXPECT_EQ(tracker.stats().fresh, 1u);
  EXPECT_EQ(third[1].u.front(), 0.0f);
}

TEST(StrokeTracking, AStrokeThatVanishesForAFrameIsKeptFadingAndComesBackWithItsId) {
  const Camera camera = flat_camera();
  for (const int persist : {0, 2}) {
    StrokeTracker tracker(TrackingSettings{3.0f, persist, 0.015f});
    std::vector<Stroke> first = {line(20, 150), line(20, 150, 40.0f)};
    tracker.track(first, camera);
    std::vector<Stroke> second = {line(20, 150, 40.0f)};  // the first line crosses a threshold: gone
    tracker.track(second, camera);
    EXPECT_EQ(tracker.stats().persisted, persist > 0 ? 1u : 0u);
    std::vector<Stroke> third = {line(20, 150), line(20, 150, 40.0f)};
    tracker.track(third, camera);
    if (persist == 0) {
      EXPECT_EQ(second.size(), 1u);
      EXPECT_NE(third[0].id, first[0].id) << "back as a new stroke";
      continue;
    }
    ASSERT_EQ(second.size(), 2u) << "kept on";
    EXPECT_EQ(second[1].id, first[0].id);
    EXPECT_EQ(second[1].points.size(), first[0].points.size());
    for (float f : second[1].fade) EXPECT_NEAR(f, 2.0f / 3.0f, 1e-5f) << "fading";
    EXPECT_EQ(third.size(), 2u) << "found again: no copy left";
    EXPECT_EQ(third[0].id, first[0].id) << "with its identity";
    // Gone for good: kept persist frames, fading to a third, then dropped.
    std::vector<float> fades;
    for (int frame = 0; frame < 4; ++frame) {
      std::vector<Stroke> none;
      tracker.track(none, camera);
      for (const Stroke& s : none)
        if (s.id == first[0].id) fades.push_back(s.fade.front());
    }
    ASSERT_EQ(fades.size(), 2u);
    EXPECT_NEAR(fades[0], 2.0f / 3.0f, 1e-5f);
    EXPECT_NEAR(fades[1], 1.0f / 3.0f, 1e-5f);
  }
}

TEST(StrokeTracking, AKeptStrokeIsCutWhereSomethingNowHidesIt) {
  const Camera camera = flat_camera();
  StrokeTracker tracker(TrackingSettings{3.0f, 2, 0.015f});
  std::vector<Stroke> first = {line(20, 150)};
  tracker.track(first, camera);
  // Something nearer than the line (depth 5) covers x < 80 now.
  DepthRaster depth;
  depth.width = depth.height = 200;
  depth.depth.assign(200 * 200, DepthRaster::kEmpty);
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 80; ++x) depth.depth[std::size_t(y) * 200 + x] = 3.0f;
  std::vector<Stroke> second;
  tracker.track(second, camera, nullptr, &depth);
  ASSERT_EQ(second.size(), 1u);
  EXPECT_GE(second[0].points.front().x, 79.0f);
  EXPECT_EQ(second[0].points.back().x, 150.0f);
  EXPECT_TRUE(second[0].cut_start);
}

TEST(StrokeTracking, AMovingMeshIsFollowedThroughItsVertices) {
  // The sphere moves 0.05 (about 9 pixels) a frame under a fixed orthographic camera: only its surface
  // points tell how; taken as still, the tracker matches what crosses the old circle, and u slides.
  const Mesh sphere = make_sphere(48);
  const auto start = make_mesh_data(build_topology(sphere));
  ViewRequest r;
  r.width = r.height = 400;
  r.camera.orthographic = true;
  const Camera camera = frame_view(r, start->frame_bounds());
  const StrokeSettings settings = tracked_kinds({StrokeKind::contour});
  StrokeTracker with_motion, without;
  CoherenceMeter meter, blind_meter;
  for (int frame = 0; frame < 8; ++frame) {
    Mesh moved = sphere;
    for (glm::vec3& p : moved.positions) p += glm::vec3(0.05f * float(frame), 0.0f, 0.0f);
    const auto mesh = make_mesh_data(build_topology(moved));
    std::vector<Stroke> strokes = strokes_of(*mesh, camera, settings);
    ASSERT_EQ(strokes.size(), 1u);
    std::vector<Stroke> blind = strokes;
    with_motion.track(strokes, camera, &mesh->topology().positions);
    without.track(blind, camera);
    meter.add(strokes, camera, &mesh->topology().positions);
    blind_meter.add(blind, camera, &mesh->topology().positions);
    if (frame > 0) {
      EXPECT_EQ(with_motion.stats().kept, 1u) << "frame " << frame;
    }
  }
  EXPECT_LT(meter.pop(), 0.002);
  EXPECT_LT(meter.drift(), 0.05);
  EXPECT_GT(blind_meter.drift(), 1.0) << "the motion matters";
}

TEST(StrokeTracking, ATurningTorusKeepsItsParameterOnTheSurface) {
  const auto mesh = make_mesh_data(build_topology(make_torus(1.0f, 0.35f, 96, 48)));
  StrokeSettings settings = tracked_kinds({StrokeKind::contour});
  StrokeTracker tracker;
  CoherenceMeter tracked, reset;
  std::uint32_t ids = 1;
  std::vector<Stroke> last;
  Camera last_camera;
  std::vector<float> changes;
  for (int frame = 0; frame < 30; ++frame) {
    // Tilted, so that the inner contour shows.
    ViewRequest r;
    r.width = r.height = 400;
    r.camera.view_dir = glm::vec3(0.0f, -0.6f, -1.0f);
    const Camera camera = frame_view(r, mesh->frame_bounds(), float(frame), true);
    std::vector<Stroke> strokes = strokes_of(*mesh, camera, settings);
    std::vector<Stroke> fresh = strokes;
    number_strokes(fresh, ids);
    reset.add(fresh, camera);
    tracker.track(strokes, camera);
    if (frame > 0) {
      const CoherenceStep step = coherence_step(last, last_camera, strokes, camera);
      changes.insert(changes.end(), step.u_changes.begin(), step.u_changes.end());
    }
    tracked.add(strokes, camera);
    last = strokes, last_camera = camera;
  }
  // Dashes (or any texture) by u stay on the same surface points within a pixel, nearly everywhere.
  ASSERT_GT(changes.size(), 1000u);
  std::sort(changes.begin(), changes.end());
  EXPECT_LT(changes[changes.size() * 95 / 100], 1.0f);
  EXPECT_LT(tracked.pop(), 0.01);
  EXPECT_LT(tracked.drift(), 0.5);
  EXPECT_GT(reset.drift(), 4.0 * tracked.drift()) << "u from each stroke's start slides";
}

}  // namespace
}  // namespace airbrush
