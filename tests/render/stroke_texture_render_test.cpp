// Textured strokes: a look's pattern drawn along each stroke by its parameter u, dashes as gaps in a
// drawing's outlines, and u carried through a sequence so that the pattern stays on the figure.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "airbrush/geometry/procedural.h"
#include "airbrush/geometry/topology.h"
#include "airbrush/lines/view_request.h"
#include "airbrush/look/look.h"
#include "airbrush/shading/sphere_map.h"
#include "airbrush/vector/vector_drawing.h"
#include "render_support.h"

namespace airbrush {
namespace {

using test::luminance;

using test::bounding_sphere;
using test::mesh_of;

// Black lines on a light grey sphere, no blur or rim, the strokes textured by `texture`.
Look dashed_look(const std::string& texture, float period) {
  Look look = default_look();
  look.post.rim.reset();
  look.blur_pixels = 0.0f;
  look.background = glm::vec3(1.0f);
  for (LineStyle& s : look.lines) s = LineStyle{true, glm::vec3(0.0f), 3.0f, 0.9f, 0.3f};
  look.strokes.texture = texture;
  look.strokes.texture_period_pixels = period;
  return look;
}

// The number of dark runs met going once around the circle of `radius` about the picture's centre (the
// darkest pixel within 3 px of it at each of 4096 angles, dark below half way from the ground to the
// darkest).
int dark_runs_around(const Image& picture, float radius) {
  const float c = 0.5f * float(picture.width);
  std::vector<float> darkest(4096, 1.0f);
  for (std::size_t k = 0; k < darkest.size(); ++k) {
    const double a = 2.0 * M_PI * double(k) / double(darkest.size());
    for (float r = radius - 3.0f; r <= radius + 3.0f; r += 0.5f) {
      const int x = int(c + r * float(std::cos(a))), y = int(c + r * float(std::sin(a)));
      darkest[k] = std::min(darkest[k], luminance(picture.at(x, y)));
    }
  }
  const float lo = *std::min_element(darkest.begin(), darkest.end());
  const float threshold = 0.5f * (lo + 0.8f);
  int runs = 0;
  for (std::size_t k = 0; k < darkest.size(); ++k)
    runs += darkest[k] < threshold && !(darkest[(k + darkest.size() - 1) % darkest.size()] < threshold);
  return runs;
}

Image render_sphere(Renderer& r, const MeshTopology& t, int size) {
  FrameSettings f;
  f.blur = false;
  CameraParams cp;
  cp.orthographic = true;
  f.camera = frame_camera(cp, bounding_sphere(t), size, size);
  return r.render(f);
}

TEST(StrokeTextureRender, ADashedContourHasADashAPeriod) {
  test::gl();
  auto sphere = mesh_of("builtin:sphere:128");
  Renderer r(sphere);
  r.set_map(
      make_sphere_map(64, Parameterization::orthographic, [](const glm::vec3&) { return glm::vec3(0.8f); }));
  const int size = 512;
  const float radius = 0.5f * size / 1.15f;  // the default margin
  const double circumference = 2.0 * M_PI * radius;
  for (const float period : {16.0f, 40.0f}) {
    r.set_style(dashed_look("dashes", period));
    const int runs = dark_runs_around(render_sphere(r, sphere->topology(), size), radius);
    EXPECT_NEAR(runs, circumference / period, 2.0) << "period " << period;
  }
  r.set_style(dashed_look("", 16.0f));
  EXPECT_EQ(dark_runs_around(render_sphere(r, sphere->topology(), size), radius), 0) << "untextured: no gap";
}

TEST(StrokeTextureRender, ADrawingsOutlinesHaveTheDashesGaps) {
  test::gl();
  auto sphere = mesh_of("builtin:sphere:128");
  const Look look = dashed_look("dashes", 20.0f);
  Renderer r(sphere);
  r.set_style(look);
  FrameSettings f;
  CameraParams cp;
  cp.orthographic = true;
  f.camera = frame_camera(cp, bounding_sphere(sphere->topology()), 400, 400);
  f.strokes_as_vectors = true;
  r.render(f);
  ASSERT_EQ(r.view_strokes().size(), 1u);
  const float length = r.view_strokes()[0].screen_length();
  VectorOptions options;
  options.shading = VectorShading::none;
  const VectorDrawing dashed = make_vector_drawing(r.view_strokes(), look, 1.0f, 400, 400, options);
  const VectorDrawing solid =
      make_vector_drawing(r.view_strokes(), dashed_look("", 20.0f), 1.0f, 400, 400, options);
  std::size_t dashed_paths = 0, solid_paths = 0;
  for (const VectorLayer& l : dashed.layers) dashed_paths += l.paths.size();
  for (const VectorLayer& l : solid.layers) solid_paths += l.paths.size();
  // Each dash is a piece of its own (three nested outlines and the warm/cool pieces of each).
  EXPECT_GE(dashed_paths, solid_paths + std::size_t(length / 20.0f) - 2);
}

TEST(StrokeTextureRender, ASequencesStrokesKeepTheirIdsAndParameter) {
  test::gl();
  auto torus = mesh_of("builtin:torus");
  Renderer r(torus);
  r.set_style(dashed_look("dashes", 12.0f));
  std::set<std::uint32_t> before;
  StrokeTracker tracker;
  for (int frame = 0; frame < 4; ++frame) {
    FrameSettings f;
    ViewRequest v;
    v.width = v.height = 300;
    v.camera.view_dir = glm::vec3(0.0f, -0.6f, -1.0f);
    FrameBounds bounds{bounding_sphere(torus->topology()), torus->topology().positions};
    f.camera = frame_view(v, bounds, float(frame), true);
    f.tracker = &tracker;
    r.render(f);
    std::set<std::uint32_t> ids;
    for (const Stroke& s : r.view_strokes()) {
      EXPECT_EQ(s.u.size(), s.points.size()) << "tracked in a sequence";
      ids.insert(s.id);
    }
    if (frame > 0) {
      std::size_t kept = 0;
      for (std::uint32_t id : ids) kept += before.count(id);
      EXPECT_GE(2 * kept, ids.size()) << "frame " << frame;
    }
    before = ids;
  }
  // A picture alone: no tracking.
  FrameSettings still;
  still.camera = frame_camera(CameraParams{}, bounding_sphere(torus->topology()), 300, 300);
  r.render(still);
  for (const Stroke& s : r.view_strokes()) EXPECT_TRUE(s.u.empty());
}

TEST(StrokeTextureRender, AStrokeThatVanishesIsKeptFadingThroughTheNextFrames) {
  test::gl();
  // Frame 0 folded (a ridge stroke), frames 1 and 2 flat (none): a mesh sequence, a renderer each frame, as
  // PortraitRenderer draws one, the tracker carried across.
  Look look = dashed_look("", 16.0f);
  look.strokes.persist_frames = 2;
  const auto sharp = test::folded_sheet(0.7f, 41), flat = test::folded_sheet(0.0f, 41);
  const auto camera = frame_camera(CameraParams{}, bounding_sphere(sharp->topology()), 200, 200);
  StrokeTracker tracker;
  std::vector<float> fades;
  for (int frame = 0; frame < 4; ++frame) {
    Renderer r(frame == 0 ? sharp : flat);
    r.set_style(look);
    FrameSettings f;
    f.camera = camera;
    f.tracker = &tracker;
    r.render(f);
    float fade = 0.0f;
    for (const Stroke& s : r.view_strokes())
      if (s.kind == StrokeKind::ridge) fade = std::max(fade, s.fade.empty() ? 1.0f : s.fade.front());
    fades.push_back(fade);
  }
  ASSERT_EQ(fades.size(), 4u);
  EXPECT_EQ(fades[0], 1.0f) << "the ridge";
  EXPECT_NEAR(fades[1], 2.0f / 3.0f, 1e-4f) << "kept, fading";
  EXPECT_NEAR(fades[2], 1.0f / 3.0f, 1e-4f);
  EXPECT_EQ(fades[3], 0.0f) << "gone after persist_frames";
  // Without a tracker (a picture alone) the flat sheet has no ridge.
  Renderer alone(flat);
  alone.set_style(look);
  FrameSettings f;
  f.camera = camera;
  alone.render(f);
  for (const Stroke& s : alone.view_strokes()) EXPECT_NE(s.kind, StrokeKind::ridge);
}

}  // namespace
}  // namespace airbrush
