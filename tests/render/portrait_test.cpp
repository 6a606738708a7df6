// PortraitRenderer, the one way to render a picture: the CLI draws exactly what it draws, and it keeps the
// mesh's GPU copy and the map while consecutive frames share them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../test_support.h"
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
  const Image facade = portrait.render(test::topology_of("builtin:torus"), default_look(), request);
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
  const auto torus = test::topology_of("builtin:torus"), cube = test::topology_of("builtin:cube");
  PortraitRequest request;
  request.width = 64, request.height = 64;
  Look look = default_look();
  Image frame;
  portrait.render_into(torus, look, request, frame);
  Renderer* const first = &portrait.renderer();
  for (const float degrees : {30.0f, 60.0f, 90.0f}) {
    request.turntable_degrees = degrees;
    portrait.render_into(torus, look, request, frame);
  }
  EXPECT_EQ(&portrait.renderer(), first) << "one upload of the mesh for a turntable";
  EXPECT_EQ(portrait.maps_built(), 1) << "and one map";
  look.line(LineKind::ridge).width += 1.0f;  // a line style is not what the map is made from
  portrait.render_into(torus, look, request, frame);
  EXPECT_EQ(portrait.maps_built(), 1);
  request.light = glm::normalize(glm::vec3(1, 1, 1));  // the key light is
  portrait.render_into(torus, look, request, frame);
  EXPECT_EQ(portrait.maps_built(), 2);
  portrait.render_into(cube, look, request, frame);
  EXPECT_EQ(portrait.renderer().topology().face_count(), cube->face_count()) << "another mesh, uploaded";
  EXPECT_EQ(portrait.maps_built(), 2) << "with the same map";
}

}  // namespace
}  // namespace airbrush
