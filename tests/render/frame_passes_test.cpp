// The frame's full-screen passes run on the tiles that the figure touches (ScreenTiles), compiled for the
// features the frame uses, and timed pass by pass where asked (FrameSettings::profile).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <string>

#include "airbrush/geometry/closed_surface.h"
#include "airbrush/geometry/procedural.h"
#include "airbrush/render/internal/screen_tiles.h"
#include "airbrush/render/portrait.h"
#include "render_support.h"

namespace airbrush {
namespace {

// Whether window pixel (x, y) lies in one of `rectangles`.
bool inside(const std::vector<glm::ivec4>& rectangles, int x, int y) {
  for (const glm::ivec4& r : rectangles)
    if (x >= r.x && x < r.z && y >= r.y && y < r.w) return true;
  return false;
}

// Small triangles scattered through a box about the origin.
struct Scatter {
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> triangles;
};
Scatter scatter(int count, float spread, float size, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> coordinate(-spread, spread), offset(-size, size);
  Scatter s;
  for (std::uint32_t t = 0; t < std::uint32_t(count); ++t) {
    const glm::vec3 c(coordinate(rng), coordinate(rng), coordinate(rng));
    for (int k = 0; k < 3; ++k) s.positions.push_back(c + glm::vec3(offset(rng), offset(rng), offset(rng)));
    s.triangles.push_back({3 * t, 3 * t + 1, 3 * t + 2});
  }
  return s;
}

TEST(ScreenTiles, EveryPixelATriangleTouchesIsInAMarkedRectangle) {
  const int w = 333, h = 250;
  for (const bool orthographic : {false, true})
    for (const float fov : {30.0f, 100.0f}) {
      const Scatter s = scatter(80, 0.7f, 0.03f, orthographic ? 3u : 5u);
      CameraParams params;
      params.orthographic = orthographic, params.fov_degrees = fov;
      params.framing = Framing::sphere;
      const Camera cam = frame_camera(params, BoundingSphere{glm::vec3(0.0f), 1.0f}, w, h);
      ScreenTiles tiles(w, h);
      for (const bool by_triangles : {false, true}) {
        tiles.reset(w, h);
        if (by_triangles)
          tiles.mark_triangles(s.positions, s.triangles, cam.projection * cam.view);
        else
          tiles.mark_vertex_balls(s.positions, ScreenTiles::longest_edges(s.positions, s.triangles), cam);
        const std::vector<glm::ivec4> rectangles = tiles.rectangles();
        EXPECT_GT(tiles.marked_fraction(), 0.02) << fov;
        if (fov < 90.0f) {
          EXPECT_LT(tiles.marked_fraction(), 0.6) << "scattered triangles leave most tiles unmarked";
        }
        // Points across each triangle: the pixel holding each is marked.
        std::mt19937 rng(11);
        std::uniform_real_distribution<float> unit(0.0f, 1.0f);
        int checked = 0;
        for (const glm::uvec3& t : s.triangles)
          for (int i = 0; i < 200; ++i) {
            float a = unit(rng), b = unit(rng);
            if (a + b > 1.0f) a = 1.0f - a, b = 1.0f - b;
            const glm::vec3 p = s.positions[t.x] + a * (s.positions[t.y] - s.positions[t.x]) +
                                b * (s.positions[t.z] - s.positions[t.x]);
            const glm::vec4 c = cam.projection * cam.view * glm::vec4(p, 1.0f);
            const int x = int(std::floor((c.x / c.w + 1.0f) * 0.5f * float(w))),
                      y = int(std::floor((c.y / c.w + 1.0f) * 0.5f * float(h)));
            if (x < 0 || y < 0 || x >= w || y >= h) continue;
            ++checked;
            ASSERT_TRUE(inside(rectangles, x, y))
                << x << "," << y << " fov " << fov << " ortho " << orthographic;
          }
        EXPECT_GT(checked, 4000);
        // The rectangles are disjoint, within the frame, and cover the marked tiles alone.
        long long area = 0, counted = 0;
        for (const glm::ivec4& r : rectangles) {
          EXPECT_TRUE(r.x >= 0 && r.y >= 0 && r.z <= w && r.w <= h && r.x < r.z && r.y < r.w);
          area += (long long)(r.z - r.x) * (r.w - r.y);
        }
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x) counted += inside(rectangles, x, y);
        EXPECT_EQ(area, counted) << "no pixel in two rectangles";
      }
    }
}

TEST(ScreenTiles, ABallAroundTheEyeOrAVertexBehindItMarksTheWholeFrame) {
  CameraParams params;
  params.framing = Framing::sphere;
  const Camera cam = frame_camera(params, BoundingSphere{glm::vec3(0.0f), 1.0f}, 64, 48);
  ScreenTiles tiles(64, 48);
  const std::vector<glm::vec3> positions{cam.eye + 0.01f * cam.forward};
  tiles.mark_vertex_balls(positions, {0.1f}, cam);
  EXPECT_EQ(tiles.marked_fraction(), 1.0);
  ASSERT_EQ(tiles.rectangles().size(), 3u) << "one run a row of tiles";
  tiles.reset(64, 48);
  const std::vector<glm::vec3> behind{cam.eye - cam.forward, cam.eye + cam.forward,
                                      cam.eye + 2.0f * cam.forward};
  tiles.mark_triangles(behind, {{0, 1, 2}}, cam.projection * cam.view);
  EXPECT_EQ(tiles.marked_fraction(), 1.0);
  tiles.reset(64, 48);
  EXPECT_EQ(tiles.marked_fraction(), 0.0);
  EXPECT_TRUE(tiles.rectangles().empty());
}

// Nine small spheres spread over the frame: each far from the others, in tiles of its own.
std::shared_ptr<const MeshData> scattered_spheres(float radius) {
  const Mesh one = make_sphere(48);
  Mesh all;
  for (int i = 0; i < 9; ++i) {
    const glm::vec3 centre(float(i % 3 - 1), float(i / 3 - 1), 0.0f);
    const auto base = static_cast<std::uint32_t>(all.positions.size());
    for (const glm::vec3& p : one.positions) all.positions.push_back(centre + radius * p);
    for (const glm::uvec3& t : one.triangles) all.triangles.push_back(t + base);
  }
  return make_mesh_data(build_topology(all));
}

TEST(FramePasses, ScatteredSpheresAreEachShadedAsDisksAndNothingElseIs) {
  test::gl();
  const float radius = 0.08f;
  const auto mesh = scattered_spheres(radius);
  PortraitRenderer portrait;
  Look look = default_look();
  look.background = std::nullopt;  // transparent: alpha is the coverage
  look.blur_pixels = 0.0f;
  PortraitRequest request;
  request.width = 400, request.height = 300;
  request.camera.orthographic = true;
  request.lines = false;
  const Image image = portrait.render(mesh, look, request);
  // Each sphere's coverage adds up to its disk's area, the disk measured by the camera itself.
  const Camera cam = portrait_frame(request, mesh->frame_bounds(), requested_look(look, request)).camera;
  const auto to_pixels = [&](const glm::vec3& p) {
    const glm::vec4 c = cam.projection * cam.view * glm::vec4(p, 1.0f);
    return glm::vec2((c.x / c.w + 1.0f) * 0.5f * 400.0f, (1.0f - c.y / c.w) * 0.5f * 300.0f);
  };
  double outside = 0.0;
  std::vector<double> coverage(9, 0.0);
  std::vector<glm::vec2> centres;
  for (int i = 0; i < 9; ++i)
    centres.push_back(to_pixels(glm::vec3(float(i % 3 - 1), float(i / 3 - 1), 0.0f)));
  const float pixel_radius = glm::length(to_pixels(glm::vec3(-1.0f + radius, -1.0f, 0.0f)) - centres[0]);
  ASSERT_GT(pixel_radius, 6.0f);
  for (int y = 0; y < 300; ++y)
    for (int x = 0; x < 400; ++x) {
      const float a = image.pixels[std::size_t(y) * 400 + x].w;
      bool near = false;
      for (int i = 0; i < 9; ++i)
        if (glm::length(glm::vec2(x + 0.5f, y + 0.5f) - centres[std::size_t(i)]) < pixel_radius + 2.0f) {
          coverage[std::size_t(i)] += a, near = true;
        }
      if (!near) outside += a;
    }
  const double disk = 3.14159265 * pixel_radius * pixel_radius;
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(coverage[std::size_t(i)] / disk, 1.0, 0.03) << "sphere " << i;
  EXPECT_EQ(outside, 0.0) << "nothing is drawn away from the spheres";
}

TEST(FramePasses, AFrameIsTheSameWhateverWasDrawnBeforeIt) {
  test::gl();
  const auto mesh = scattered_spheres(0.15f);
  Look look = default_look();
  PortraitRequest a, b;
  a.width = b.width = 160, a.height = b.height = 120;
  a.turntable = b.turntable = true;
  a.turntable_degrees = 0.0f, b.turntable_degrees = 40.0f;
  PortraitRenderer after, fresh;
  after.render(mesh, look, a);
  const Image second = after.render(mesh, look, b), alone = fresh.render(mesh, look, b);
  ASSERT_EQ(second.pixels.size(), alone.pixels.size());
  for (std::size_t i = 0; i < alone.pixels.size(); ++i)
    ASSERT_EQ(second.pixels[i], alone.pixels[i])
        << "pixel " << i << ": a layer or tile kept from the frame before";
}

TEST(FramePasses, AClosedSurfaceWithItsBackFacesCulledLooksAsWhenTheyAreDrawn) {
  test::gl();
  // The same sphere closed (culled) and opened by one face at its back, out of sight (drawn whole).
  const Mesh closed = make_sphere(48);
  Mesh open = closed;
  std::size_t back = 0;  // the face farthest from a camera looking down -z
  float best = 1e30f;
  for (std::size_t f = 0; f < open.triangles.size(); ++f) {
    const glm::vec3 c = open.positions[open.triangles[f].x] + open.positions[open.triangles[f].y] +
                        open.positions[open.triangles[f].z];
    if (c.z < best) best = c.z, back = f;
  }
  open.triangles.erase(open.triangles.begin() + std::ptrdiff_t(back));
  const auto closed_mesh = make_mesh_data(build_topology(closed)),
             open_mesh = make_mesh_data(build_topology(open));
  ASSERT_TRUE(is_closed_and_outward(closed_mesh->topology()));
  ASSERT_FALSE(is_closed_and_outward(open_mesh->topology()));
  PortraitRequest request;
  request.width = 160, request.height = 120;
  request.lines = false;  // the strokes come from the mesh on the CPU, and the hole adds a boundary to them
  for (const bool bare : {false, true}) {
    request.bare = bare;
    PortraitRenderer a, b;
    Look transparent = default_look();
    transparent.background = std::nullopt;  // alpha: the coverage
    const Image culled = a.render(closed_mesh, transparent, request),
                drawn = b.render(open_mesh, transparent, request);
    // The coverage is the same everywhere; the colors away from the outline. Near it, grazing front and back
    // faces lie close in depth and, pushed back by the polygon offset, a back face can win a sample when
    // drawn (its normal flipped): there the culled picture is the right one.
    const auto near_outline = [&](int x, int y) {
      for (int dy = -10; dy <= 10; ++dy)  // the outline's pixels and the blur's reach from them
        for (int dx = -10; dx <= 10; ++dx) {
          const int u = std::clamp(x + dx, 0, 159), v = std::clamp(y + dy, 0, 119);
          if (drawn.at(u, v).w < 0.999f) return true;
        }
      return false;
    };
    float worst_alpha = 0.0f, worst_inside = 0.0f;
    for (int y = 0; y < 120; ++y)
      for (int x = 0; x < 160; ++x) {
        worst_alpha = std::max(worst_alpha, std::abs(culled.at(x, y).w - drawn.at(x, y).w));
        if (!near_outline(x, y))
          worst_inside = std::max(worst_inside, glm::length(culled.at(x, y) - drawn.at(x, y)));
      }
    EXPECT_LT(worst_alpha, 1.0f / 255.0f) << (bare ? "bare" : "full look");
    EXPECT_LT(worst_inside, 1.0f / 255.0f) << (bare ? "bare" : "full look");
  }
  // From inside the sphere nothing is culled: its inside is what the camera sees.
  PortraitRequest inside;
  inside.width = 64, inside.height = 48;
  inside.camera.eye = glm::vec3(0.0f, 0.0f, 0.2f);
  inside.camera.target = glm::vec3(0.0f, 0.0f, -1.0f);
  inside.lines = false;
  Look look = default_look();
  look.background = glm::vec3(0.0f);
  PortraitRenderer c;
  const Image seen = c.render(closed_mesh, look, inside);
  EXPECT_GT(seen.at(32, 24).w, 0.99f) << "the far inside wall is drawn";
  EXPECT_GT(glm::length(glm::vec3(seen.at(32, 24))), 0.02f);
}

TEST(FramePasses, AProfiledFrameNamesItsPassesInOrder) {
  test::gl();
  const auto mesh = test::mesh_of("builtin:sphere:64");
  PortraitRenderer portrait;
  PortraitRequest request;
  request.width = 200, request.height = 160;
  Image out;
  FrameTiming plain = portrait.time_frames(mesh, default_look(), request, 2, out);
  EXPECT_TRUE(plain.passes.empty()) << "nothing is timed unless asked";
  request.profile = true;
  const FrameTiming timed = portrait.time_frames(mesh, default_look(), request, 3, out);
  std::vector<std::string> names;
  for (const auto& [name, ms] : timed.passes) {
    names.push_back(name);
    ASSERT_EQ(ms.size(), 3u) << name;
    for (double t : ms) EXPECT_GE(t, 0.0) << name;
  }
  const std::vector<std::string> expected{"clear",
                                          "surface",
                                          "shade: clear",
                                          "shade",
                                          "strokes: read depth",
                                          "strokes: find, chain, track",
                                          "strokes: draw, lay over",
                                          "read back",
                                          "blur, un-premultiply, flip"};
  EXPECT_EQ(names, expected);
  double sum = 0.0;
  for (const auto& [name, ms] : timed.passes) sum += ms[2];
  EXPECT_LE(sum, timed.frame_ms[2] * 1.05 + 0.5) << "the passes are parts of the frame";
  // The edge methods resolve the depth for their hidden lines; the strokes read the shade pass's.
  request.method = LineMethod::cpu;
  std::set<std::string> cpu_names;
  for (const auto& [name, ms] : portrait.time_frames(mesh, default_look(), request, 1, out).passes)
    cpu_names.insert(name);
  EXPECT_TRUE(cpu_names.count("resolve depth") && cpu_names.count("lines") &&
              !cpu_names.count("strokes: read depth"));
  request.method = LineMethod::strokes;
  request.bare = true;
  const FrameTiming bare = portrait.time_frames(mesh, default_look(), request, 1, out);
  std::set<std::string> bare_names;
  for (const auto& [name, ms] : bare.passes) bare_names.insert(name);
  EXPECT_TRUE(bare_names.count("resolve color") && !bare_names.count("shade"));
}

}  // namespace
}  // namespace airbrush
