// The renderer against analytic expectations, headless.
#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include <glm/geometric.hpp>

#include "../test_support.h"
#include "airbrush/core/error.h"
#include "airbrush/geometry/procedural.h"
#include "airbrush/image/color.h"
#include "airbrush/image/image_io.h"
#include "airbrush/look/look_map.h"
#include "airbrush/render/portrait.h"
#include "airbrush/shading/palette.h"
#include "render_support.h"

namespace airbrush {
namespace {

using test::bounding_sphere;
using test::mesh_of;

Look plain_look() {
  Look look = default_look();
  look.post.rim.reset();
  look.blur_pixels = 0.0f;
  look.background = glm::vec3(0.0f, 0.0f, 0.0f);
  return look;
}

// A map whose colors vary everywhere, so a wrong lookup shows.
SphereMap test_map(int size) {
  return make_sphere_map(size, Parameterization::orthographic, [](const glm::vec3& n) {
    return glm::vec3(0.5f + 0.5f * n.x, 0.5f + 0.5f * n.y, 0.25f + 0.75f * n.z * n.z);
  });
}

// The surface alone (no lines, no blur) of `mesh` with `map`, seen as `cp` says.
Image render_surface(const std::shared_ptr<const MeshData>& mesh, const SphereMap& map,
                     const CameraParams& cp, int size) {
  Renderer r(mesh);
  r.set_map(map);
  r.set_style(plain_look());
  FrameSettings f;
  f.lines = false;
  f.blur = false;
  f.camera = frame_camera(cp, bounding_sphere(*mesh), size, size);
  return r.render(f);
}

TEST(Renderer, SphereRoundTripGivesTheMapBack) {
  test::gl();
  auto sphere = mesh_of("builtin:sphere:160");
  for (const bool from_file : {false, true}) {
    SphereMap map = test_map(512);
    if (from_file && !test::shared_data().empty()) {
      map = SphereMap{read_image((test::shared_data() / "matcaps/blender/jade.png").string()),
                      Parameterization::orthographic};
      finish_disk(map);
    }
    CameraParams cp;
    cp.orthographic = true;
    cp.margin = 0.0f;
    const Image img = render_surface(sphere, map, cp, 512);
    double err = 0;
    int n = 0;
    for_each_disk_texel(512, Parameterization::orthographic, [&](int x, int y, const glm::vec3& normal) {
      if (normal.z < 0.12f) return;  // the outermost texels blend with the background
      const glm::vec3 want = linear_to_srgb(glm::vec3(map.image.at(x, y)));
      const glm::vec3 got = linear_to_srgb(glm::vec3(img.at(x, y)));
      err += (std::abs(want.x - got.x) + std::abs(want.y - got.y) + std::abs(want.z - got.z)) / 3.0;
      ++n;
    });
    EXPECT_LE(err / n, 2.0 / 255.0) << (from_file ? "jade.png" : "generated map");
  }
}

TEST(Renderer, OffCentreSphereAtWideAngleSamplesTheRimAllAround) {
  test::gl();
  auto sphere = mesh_of("builtin:sphere:128");
  // The map's red channel is the disk radius: 1 on the rim.
  const SphereMap map = make_sphere_map(512, Parameterization::orthographic, [](const glm::vec3& n) {
    return glm::vec3(std::sqrt(n.x * n.x + n.y * n.y), 0, 0);
  });
  CameraParams cp;
  cp.fov_degrees = 90.0f;
  // The view axis points 30 degrees away from the sphere, which fills 10 to 50 degrees off the axis.
  cp.eye = glm::vec3(0.0f, 0.0f, 3.0f);
  cp.target = glm::vec3(-1.4f, -1.0f, 0.0f);
  const Image img = render_surface(sphere, map, cp, 400);
  int rim = 0, low = 0;
  for (int y = 1; y < 399; ++y)
    for (int x = 1; x < 399; ++x) {
      if (img.at(x, y).x + img.at(x, y).y + img.at(x, y).z <= 0.0f) continue;  // background
      const bool edge = img.at(x - 1, y).x == 0 || img.at(x + 1, y).x == 0 || img.at(x, y - 1).x == 0 ||
                        img.at(x, y + 1).x == 0;
      if (!edge) continue;
      ++rim;
      // One pixel inside the silhouette the normal is within a few degrees of the rim.
      const float inward =
          std::max({img.at(x - 1, y).x, img.at(x + 1, y).x, img.at(x, y - 1).x, img.at(x, y + 1).x});
      if (inward < 0.9f) ++low;
    }
  ASSERT_GT(rim, 100);
  EXPECT_LT(low, rim / 50) << low << " of " << rim << " silhouette pixels did not sample the rim";
}

Image render_sphere_lines(Renderer& r, const MeshTopology& t, LineMethod method, bool lines, int size = 256) {
  FrameSettings f;
  f.lines = lines;
  f.blur = false;
  f.method = method;
  CameraParams cp;
  cp.view_dir = glm::normalize(glm::vec3(0.2f, -0.3f, -1.0f));
  f.camera = frame_camera(cp, bounding_sphere(t), size, size);
  return r.render(f);
}

TEST(Renderer, LinesAppearWhereTheCpuSilhouettesProject) {
  test::gl();
  auto sphere = mesh_of("builtin:sphere:48");
  Renderer r(sphere);
  r.set_map(test_map(256));
  r.set_style(plain_look());
  const Image with = render_sphere_lines(r, sphere->topology(), LineMethod::cpu, true);
  const Image without = render_sphere_lines(r, sphere->topology(), LineMethod::cpu, false);
  const auto mask = test::difference_mask(with, without);
  // Project the CPU silhouette edges' midpoints.
  FrameSettings f;
  CameraParams cp;
  cp.view_dir = glm::normalize(glm::vec3(0.2f, -0.3f, -1.0f));
  const Camera cam = frame_camera(cp, bounding_sphere(*sphere), 256, 256);
  LineParams p;
  const FeatureLines lines = extract_lines(sphere->topology(), cam.line_view(), p);
  int hit = 0, total = 0;
  for (LineKind k : {LineKind::contour_warm, LineKind::contour_cool})
    for (const auto& e : lines[k]) {
      const glm::vec3 mid = 0.5f * (sphere->topology().positions[e.x] + sphere->topology().positions[e.y]);
      const glm::vec4 c = cam.projection * cam.view * glm::vec4(mid, 1.0f);
      const int x = static_cast<int>((c.x / c.w * 0.5f + 0.5f) * 256),
                y = static_cast<int>((0.5f - 0.5f * c.y / c.w) * 256);
      ++total;
      if (x >= 0 && y >= 0 && x < 256 && y < 256 && mask[std::size_t(y) * 256 + x]) ++hit;
    }
  ASSERT_GT(total, 50);
  EXPECT_GE(hit, total * 95 / 100);
  // Far from the silhouette (the middle of the disk) there are no lines.
  EXPECT_FALSE(mask[128 * 256 + 128]);
}

TEST(Renderer, HiddenLinesAreRemoved) {
  test::gl();
  // A small sphere right behind a big one: its silhouette is hidden wherever the big one covers it.
  Mesh a = make_sphere(48), b = make_sphere(32);
  const auto base = static_cast<std::uint32_t>(a.positions.size());
  for (auto p : b.positions) a.positions.push_back(p * 0.5f + glm::vec3(0.3f, 0.2f, -2.0f));
  for (auto t : b.triangles) a.triangles.push_back(t + glm::uvec3(base));
  auto t = make_mesh_data(build_topology(a));
  Renderer r(t);
  r.set_map(test_map(256));
  r.set_style(plain_look());
  FrameSettings f;
  f.blur = false;
  CameraParams cp;
  cp.orthographic = true;
  const Camera cam = frame_camera(cp, bounding_sphere(*t), 256, 256);
  f.camera = cam;
  const Image with = r.render(f);
  f.lines = false;
  const auto mask = test::difference_mask(with, r.render(f));
  // The small sphere's silhouette projects to a circle of radius 0.5 around (0.3, 0.2) in view units: all of
  // it lies inside the big sphere's disk, so none of it may show.
  int shown = 0;
  for (int i = 0; i < 64; ++i) {
    const float a2 = 6.2831853f * i / 64;
    const glm::vec4 c = cam.projection * cam.view *
                        glm::vec4(0.3f + 0.5f * std::cos(a2), 0.2f + 0.5f * std::sin(a2), -2.0f, 1.0f);
    const int x = static_cast<int>((c.x * 0.5f + 0.5f) * 256),
              y = static_cast<int>((0.5f - 0.5f * c.y) * 256);
    shown += mask[std::size_t(y) * 256 + x];
  }
  EXPECT_EQ(shown, 0);
}

TEST(Renderer, GpuLineMethodsMatchTheCpuOne) {
  test::gl();
  for (const char* mesh : {"builtin:sphere:64", "builtin:torus:24"}) {
    auto t = mesh_of(mesh);
    Renderer r(t);
    r.set_map(test_map(256));
    Look look = plain_look();
    look.crease_degrees = 25.0f;
    r.set_style(look);
    const Image none = render_sphere_lines(r, t->topology(), LineMethod::cpu, false, 384);
    const auto cpu =
        test::difference_mask(render_sphere_lines(r, t->topology(), LineMethod::cpu, true, 384), none);
    const auto geometry =
        test::difference_mask(render_sphere_lines(r, t->topology(), LineMethod::geometry, true, 384), none);
    const double overlap = test::iou(cpu, geometry);
    std::cout << mesh << ": IoU(cpu, geometry) = " << overlap << "\n";
    EXPECT_GE(overlap, 0.9) << mesh << " geometry";
  }
  // The stencil method draws silhouettes only: compare with the CPU silhouettes.
  auto t = mesh_of("builtin:sphere:64");
  Renderer r(t);
  r.set_map(test_map(256));
  Look look = plain_look();
  for (LineKind k : {LineKind::ridge, LineKind::valley, LineKind::boundary, LineKind::nonmanifold})
    look.line(k).enabled = false;
  // Wide, hard lines: a sub-pixel difference in where two methods centre a line then costs little overlap.
  for (LineKind k : {LineKind::contour_warm, LineKind::contour_cool})
    look.line(k).softness = 0.0f, look.line(k).opacity = 1.0f, look.line(k).width = 8.0f;
  r.set_style(look);
  const Image none = render_sphere_lines(r, t->topology(), LineMethod::cpu, false, 384);
  // Hardware wide lines are aliased: compare the lines' cores, not their faint antialiased fringes.
  const auto cpu =
      test::difference_mask(render_sphere_lines(r, t->topology(), LineMethod::cpu, true, 384), none, 0.2f);
  const auto stencil = test::difference_mask(
      render_sphere_lines(r, t->topology(), LineMethod::stencil, true, 384), none, 0.2f);
  const double overlap = test::iou(cpu, stencil);
  std::cout << "builtin:sphere:64: IoU(cpu, stencil) = " << overlap << "\n";
  EXPECT_GE(overlap, 0.9) << "stencil";
}

TEST(Renderer, TransparentBackgroundAndBareFloor) {
  test::gl();
  auto t = mesh_of("builtin:cube");
  Renderer r(t);
  r.set_map(test_map(128));
  Look look = plain_look();
  look.background.reset();
  r.set_style(look);
  FrameSettings f;
  f.camera = frame_camera(CameraParams{}, bounding_sphere(*t), 64, 64);
  const Image img = r.render(f);
  EXPECT_EQ(img.at(0, 0).w, 0.0f);
  EXPECT_NEAR(img.at(32, 32).w, 1.0f, 1e-3f);
  f.bare = true;
  const Image bare = r.render(f);
  EXPECT_NEAR(bare.at(32, 32).x, 0.7f, 0.01f);
}

TEST(Renderer, OneLookupPerPixelMatchesTheSurfaceWhereverTheCameraIs) {
  // The lookup runs only inside the screen rectangle of the mesh's bounding box (the rest is background):
  // a sphere framed off-centre, close up with the eye inside that box, and far off to one side.
  test::gl();
  auto sphere = mesh_of("builtin:sphere:96");
  const SphereMap map = test_map(256);
  Renderer r(sphere);
  r.set_map(map);
  Look look = plain_look();
  look.background = glm::vec3(0.2f, 0.3f, 0.4f);
  r.set_style(look);
  for (const glm::vec3 eye :
       {glm::vec3(0.6f, 0.3f, 3.0f), glm::vec3(0.2f, 0.1f, 1.2f), glm::vec3(5.0f, 0.0f, 1.0f)}) {
    CameraParams cp;
    cp.eye = eye;
    cp.target = glm::vec3(0.0f);
    FrameSettings f;
    f.lines = false;
    f.blur = false;
    f.camera = frame_camera(cp, bounding_sphere(*sphere), 96, 64);
    const Image img = r.render(f);
    f.bare = true;
    const Image bare = r.render(f);  // the same coverage, with no lookup at all
    int surface = 0;
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 96; ++x) {
        const bool covered = glm::length(glm::vec3(bare.at(x, y)) - look.background.value()) > 0.02f;
        const glm::vec4 p = img.at(x, y);
        if (!covered) continue;
        ++surface;
        EXPECT_GT(p.z, 0.2f) << x << "," << y;  // the test map's blue is at least 0.25 on the sphere
        EXPECT_GT(glm::length(glm::vec3(p) - look.background.value()), 0.02f) << x << "," << y;
      }
    EXPECT_GT(surface, 200) << eye.x << "," << eye.y << "," << eye.z;
  }
}

TEST(Renderer, RealAndAwkwardMeshesRenderWithoutNaN) {
  AIRBRUSH_REQUIRE_SHARED_DATA();
  const auto data = test::shared_data() / "meshes";
  PortraitRenderer portrait;  // as users render them: one facade, one mesh after another
  const Look look = default_look();
  for (const char* name :
       {"human/leeperrysmith_head.glb", "human/cgal_head.off", "human/makehuman_base_hm08.obj",
        "classic/spot.obj", "awkward/cgal_elephant-with-holes.off", "awkward/cgal_boeing.off",
        "awkward/stanford_dragon_vrip_res4.ply.gz", "awkward/assimp_spider/spider.obj",
        "awkward/cgal_degtri_sliding.off"}) {
    auto t = mesh_of((data / name).string());
    for (LineMethod m : {LineMethod::cpu, LineMethod::geometry, LineMethod::strokes}) {
      PortraitRequest request;
      request.width = request.height = 160;
      request.method = m;
      const Image img = portrait.render(t, look, request);
      int covered = 0;
      for (const glm::vec4& p : img.pixels) {
        ASSERT_TRUE(std::isfinite(p.x + p.y + p.z + p.w)) << name;
        covered += glm::length(glm::vec3(p) - *look.background) > 0.05f;
      }
      EXPECT_GT(covered, 100) << name << " " << line_method_name(m);
    }
  }
  EXPECT_EQ(portrait.maps_built(), 1) << "one map for every mesh";
}

}  // namespace
}  // namespace airbrush

namespace airbrush {
namespace {

TEST(Renderer, AFrameLargerThanTheContextCanMakeIsRefusedBeforeAllocating) {
  test::gl();
  const auto mesh = test::mesh_of("builtin:cube");
  Renderer r(mesh);
  GLint max_texture = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture);
  FrameSettings f;
  f.camera = frame_camera({}, test::bounding_sphere(*mesh), max_texture + 1, 8);
  try {
    r.render(f);
    ADD_FAILURE() << "rendered " << max_texture + 1 << " pixels wide";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("more than this OpenGL can make"), std::string::npos) << e.what();
  }
  f.camera = frame_camera({}, test::bounding_sphere(*mesh), 32, 32);
  EXPECT_EQ(r.render(f).width, 32) << "the renderer still works after refusing";
}

}  // namespace
}  // namespace airbrush
