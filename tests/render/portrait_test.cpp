// PortraitRenderer, the one way to render a picture: the CLI draws exactly what it draws, it keeps the
// mesh's GPU copy and the map while consecutive frames share them, and it draws into the caller's context
// (the studio's window) what it renders in its own.
#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../test_support.h"
#include "airbrush/geometry/simplify.h"
#include "airbrush/image/color.h"
#include "airbrush/image/image_io.h"
#include "airbrush/render/portrait.h"
#include "render_support.h"

namespace airbrush {
namespace {

TEST(PortraitRenderer, TheCliRendersWhatTheFacadeRenders) {
  const auto dir = test::output_dir("portrait_cli");
  const std::string out = (dir / "torus.png").string();
  const auto r = test::run_cli("render builtin:torus --size 96x80 --eye 0.5,2,3 -o '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Image cli = read_image(out);

  PortraitRenderer portrait;
  PortraitRequest request;
  request.width = 96, request.height = 80;
  request.camera.eye = glm::vec3(0.5f, 2.0f, 3.0f);
  const Image facade = portrait.render(test::mesh_of("builtin:torus"), default_look(), request);
  ASSERT_EQ(facade.width, cli.width);
  ASSERT_EQ(facade.height, cli.height);
  float worst = 0.0f;
  std::size_t lit = 0;
  for (std::size_t i = 0; i < cli.pixels.size(); ++i) {
    for (int k = 0; k < 3; ++k)
      worst =
          std::max(worst, std::abs(linear_to_srgb(facade.pixels[i][k]) - linear_to_srgb(cli.pixels[i][k])));
    lit += facade.pixels[i].w > 0.5f;
  }
  EXPECT_LE(worst, 1.01f / 255.0f) << "the PNG holds the facade's picture, to its 8-bit rounding";
  EXPECT_GT(lit, 96u * 80u / 10u) << "and the picture is not empty";
}

TEST(PortraitRenderer, KeepsTheMeshAndTheMapWhileFramesShareThem) {
  PortraitRenderer portrait;
  const auto torus = test::mesh_of("builtin:torus"), cube = test::mesh_of("builtin:cube");
  PortraitRequest request;
  request.width = 64, request.height = 64;
  Look look = default_look();
  Image frame;
  portrait.render_into(torus, look, request, frame);
  EXPECT_EQ(portrait.meshes_uploaded(), 1);
  for (const float degrees : {30.0f, 60.0f, 90.0f}) {
    request.turntable_degrees = degrees;
    portrait.render_into(torus, look, request, frame);
  }
  EXPECT_EQ(portrait.meshes_uploaded(), 1) << "one upload of the mesh for a turntable";
  EXPECT_EQ(portrait.maps_built(), 1) << "and one map";
  look.line(LineKind::ridge).width += 1.0f;  // a line style is not what the map is made from
  portrait.render_into(torus, look, request, frame);
  EXPECT_EQ(portrait.maps_built(), 1);
  request.light = glm::normalize(glm::vec3(1, 1, 1));  // the key light is
  portrait.render_into(torus, look, request, frame);
  EXPECT_EQ(portrait.maps_built(), 2);
  portrait.render_into(cube, look, request, frame);
  EXPECT_EQ(portrait.meshes_uploaded(), 2) << "another mesh, uploaded";
  EXPECT_EQ(portrait.mesh(), cube);
  EXPECT_EQ(portrait.maps_built(), 2) << "with the same map";
}

TEST(PortraitRenderer, DrawsIntoTheCallersFramebufferWhatItRendersInItsOwnContext) {
  const auto torus = test::mesh_of("builtin:torus");
  PortraitRequest request;
  request.width = 64, request.height = 48;
  request.camera.eye = glm::vec3(0.5f, 2.0f, 3.0f);
  request.blur = false;                             // a window's picture is not blurred
  request.background = std::optional<glm::vec3>();  // transparent: the window's background shows
  const Image own = PortraitRenderer().render(torus, default_look(), request);

  test::gl();  // the caller's context, with a framebuffer larger than the picture
  constexpr int kW = 80, kH = 60, kX = 9, kY = 5;
  GLuint texture = 0, framebuffer = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kW, kH, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  glViewport(0, 0, kW, kH);
  glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  const glm::vec3 background(0.2f, 0.4f, 0.1f);
  std::vector<std::uint8_t> px(std::size_t(kW) * kH * 4);
  {
    PortraitRenderer caller(PortraitContext::caller);
    EXPECT_THROW(caller.gl(), Error) << "it has no context of its own";
    caller.render_to(torus, default_look(), request, framebuffer, kX, kY, background);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  }  // destroyed in the caller's context
  glDeleteFramebuffers(1, &framebuffer);
  glDeleteTextures(1, &texture);

  float worst = 0.0f;
  std::size_t outside_untouched = 0, outside = 0, lit = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const std::uint8_t* p = &px[(std::size_t(y) * kW + x) * 4];
      const int ix = x - kX, iy = request.height - 1 - (y - kY);  // the picture's rows run top down
      if (ix < 0 || ix >= request.width || iy < 0 || iy >= request.height) {
        ++outside;
        outside_untouched += p[0] == 255 && p[1] == 0 && p[2] == 0;
        continue;
      }
      const glm::vec4 c = own.at(ix, iy);  // straight alpha, over the background as the window shows it
      lit += c.w > 0.5f;
      for (int k = 0; k < 3; ++k)
        worst = std::max(worst, std::abs(linear_to_srgb(c[k] * c.w + (1.0f - c.w) * background[k]) -
                                         static_cast<float>(p[k]) / 255.0f));
    }
  EXPECT_LE(worst, 2.5f / 255.0f) << "the same picture, to 8-bit rounding";
  EXPECT_EQ(outside_untouched, outside) << "and nothing drawn outside its rectangle";
  EXPECT_GT(lit, std::size_t(request.width * request.height / 10)) << "the torus is in the picture";
}

TEST(PortraitRenderer, UploadsAGivenMapAgainOnlyWhenItsVersionChanges) {
  const auto sphere = test::mesh_of("builtin:sphere");
  PortraitRequest request;
  request.width = request.height = 32;
  request.lines = false;
  const auto gray = [](float v) {
    return make_sphere_map(16, Parameterization::orthographic,
                           [v](const glm::vec3&) { return glm::vec3(v); });
  };
  const auto centre = [&](const Image& image) { return image.at(16, 16).x; };
  PortraitRenderer portrait;
  SphereMap map = gray(0.2f);
  const float dark = centre(portrait.render(sphere, default_look(), request, {map, 1}));
  map = gray(0.8f);
  EXPECT_EQ(centre(portrait.render(sphere, default_look(), request, {map, 1})), dark)
      << "the same version: the map the renderer has";
  const float light = centre(portrait.render(sphere, default_look(), request, {map, 2}));
  EXPECT_GT(light, dark + 0.2f) << "a new version: the new map";
  map = gray(0.2f);
  EXPECT_LT(centre(portrait.render(sphere, default_look(), request, &map)), light - 0.2f)
      << "without a version: uploaded on every call";
  EXPECT_EQ(portrait.maps_built(), 0) << "and no map built from the look";
}

TEST(PortraitRenderer, FramesAStandInAsTheMeshItStandsFor) {
  const auto head = test::mesh_of("builtin:head");
  const auto stand_in = make_mesh_data(build_topology(simplified_mesh(head->topology(), 3000)));
  PortraitRequest request;
  request.width = 64, request.height = 80;
  request.turntable_degrees = 40.0f;
  PortraitRenderer full, proxy;
  for (const bool eye : {false, true}) {  // turned about the sphere's centre, from a view direction or an eye
    request.framed_to.reset();
    if (eye) request.camera.eye = glm::vec3(0.4f, 0.3f, 2.5f);
    const Camera expected = full.prepare(head, default_look(), request).camera;
    const Camera own_framing = proxy.prepare(stand_in, default_look(), request).camera;
    request.framed_to = head->frame_bounds();
    const Camera framed = proxy.prepare(stand_in, default_look(), request).camera;
    EXPECT_EQ(framed.view, expected.view) << eye;
    EXPECT_EQ(framed.projection, expected.projection) << eye;
    EXPECT_NE(own_framing.view, expected.view) << "the stand-in's own sphere is another one";
  }
}

// The studio's wheel and drag: a zoom scales the picture about its centre and a pan slides the camera
// across it, after the framing, so zooming in goes on past the margin and the view never jumps.
TEST(PortraitFrame, ZoomScalesAboutTheCentreAndPanSlidesAlongThePicture) {
  const std::shared_ptr<const MeshData> mesh = test::mesh_of("builtin:sphere");
  PortraitRequest request;
  request.width = 200, request.height = 100;
  const Camera framed = portrait_frame(request, mesh->frame_bounds(), default_look()).camera;
  const auto on_screen = [](const Camera& cam, glm::vec3 p) {
    const glm::vec4 clip = cam.projection * cam.view * glm::vec4(p, 1.0f);
    return glm::vec2(clip) / clip.w;
  };
  const glm::vec3 centre = mesh->bounds().center, top = centre + glm::vec3(0, 1, 0);
  for (float zoom : {0.5f, 3.0f, 8.0f}) {
    request.zoom = zoom;
    const Camera zoomed = portrait_frame(request, mesh->frame_bounds(), default_look()).camera;
    EXPECT_NEAR(on_screen(zoomed, top).y, zoom * on_screen(framed, top).y, 1e-4f) << zoom;
    EXPECT_LT(glm::length(on_screen(zoomed, centre) - on_screen(framed, centre)), 1e-5f) << zoom;
  }
  request.zoom = 1.0f;
  request.pan = glm::vec2(0.5f, 0.0f);
  const Camera panned = portrait_frame(request, mesh->frame_bounds(), default_look()).camera;
  EXPECT_LT(on_screen(panned, centre).x, on_screen(framed, centre).x - 0.05f) << "the figure moves left";
  EXPECT_NEAR(on_screen(panned, centre).y, on_screen(framed, centre).y, 1e-5f);
  EXPECT_NEAR(glm::length(panned.eye - framed.eye), 0.5f * framed.radius, 1e-4f);
}

}  // namespace
}  // namespace airbrush
