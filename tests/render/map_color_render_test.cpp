// Maps that take a color, rendered: two-layer maps (diffuse * color + specular), RGBK maps, the mesh's own
// vertex colors and base color texture applied per pixel, and the depth cue.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "../test_support.h"
#include "airbrush/image/color.h"
#include "airbrush/image/image_io.h"
#include "airbrush/image/srgb8.h"
#include "airbrush/render/portrait.h"
#include "airbrush/shading/map_color.h"
#include "airbrush/shading/map_file.h"
#include "airbrush/shading/palette.h"
#include "render_support.h"

namespace airbrush {
namespace {

// A picture of the mesh shaded by `map` alone: no lines, no blur, over a transparent background.
Image picture(const std::shared_ptr<const MeshData>& mesh, const SphereMap* map,
              const Look& look = default_look(), bool perspective = false) {
  PortraitRequest request;
  request.width = request.height = 96;
  request.lines = request.blur = false;
  request.background = std::optional<glm::vec3>();
  request.camera.orthographic = !perspective;
  return PortraitRenderer().render(mesh, look, request, GivenMap(map));
}

// The worst difference, in linear light and premultiplied, between `got` and sum_k weight_k * part_k.
float worst_against(const Image& got, const std::vector<std::pair<glm::vec3, const Image*>>& parts) {
  float worst = 0.0f;
  for (std::size_t i = 0; i < got.pixels.size(); ++i) {
    glm::vec3 want(0.0f);
    for (const auto& [w, image] : parts) want += w * glm::vec3(image->pixels[i]) * image->pixels[i].w;
    const glm::vec3 have = glm::vec3(got.pixels[i]) * got.pixels[i].w;
    for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(have[k] - want[k]));
  }
  return worst;
}

SphereMap layer_alone(const SphereMap& map, std::size_t layer) {
  return SphereMap{map.layer(layer), map.parameterization};
}

// The builtin sphere with every vertex colored `color` (linear).
std::shared_ptr<const MeshData> colored_sphere(const glm::vec4& color) {
  Mesh mesh = load_mesh("builtin:sphere:32");
  mesh.colors.assign(mesh.positions.size(), color);
  return make_mesh_data(build_topology(mesh), "colored sphere");
}

SphereMap two_layer_palette() {
  return from_palette(preset_palette("monk-5", "test"), glm::normalize(glm::vec3(-1, 1, 1)), 256,
                      Parameterization::equal_area, "test", MapLayers::diffuse_specular);
}

TEST(MapColor, ASphereWithATwoLayerMapIsColorTimesDiffusePlusSpecular) {
  const SphereMap map = two_layer_palette();
  ASSERT_EQ(map.layers(), MapLayers::diffuse_specular);
  const SphereMap diffuse = layer_alone(map, 0), specular = layer_alone(map, 1);
  const glm::vec3 c(0.25f, 0.55f, 0.9f);
  const SphereMap baked = colored_map(map, {SurfaceColor::Source::constant, c, {}});
  const auto sphere = test::mesh_of("builtin:sphere:32");
  const auto painted = colored_sphere(glm::vec4(c, 1.0f));
  Look by_vertex = default_look();
  by_vertex.color.source = SurfaceColor::Source::vertex;
  for (const bool perspective : {false, true}) {
    SCOPED_TRACE(perspective ? "perspective" : "orthographic");
    const Image d = picture(sphere, &diffuse, default_look(), perspective);
    const Image s = picture(sphere, &specular, default_look(), perspective);
    const std::vector<std::pair<glm::vec3, const Image*>> want = {{c, &d}, {glm::vec3(1.0f), &s}};
    EXPECT_LE(worst_against(picture(sphere, &baked, default_look(), perspective), want), 1.0f / 255.0f)
        << "the color applied to the map";
    EXPECT_LE(worst_against(picture(painted, &map, by_vertex, perspective), want), 1.0f / 255.0f)
        << "the color from the mesh, applied per pixel";
  }
}

TEST(MapColor, AOneLayerMapTintedPerPixelMatchesTheTintAppliedToTheMap) {
  // The shade pass's OKLab rule against colored_map's (which also brings colors into gamut).
  const auto path = test::shared_data() / "matcaps" / "blender" / "skin.png";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "needs ../shared/data (" << path << ")";
  const SphereMap skin = read_map(path.string(), Parameterization::orthographic);
  SphereMap finished = skin;
  finish_disk(finished);
  const auto sphere = test::mesh_of("builtin:sphere:32");
  Look by_vertex = default_look();
  by_vertex.color.source = SurfaceColor::Source::vertex;
  for (const std::string tint : {"monk-7", "#5078b0"}) {
    SCOPED_TRACE(tint);
    const SurfaceColor c = parse_surface_color(tint, "test");
    const SphereMap baked = colored_map(finished, c);
    const Image want = picture(sphere, &baked);
    const Image got = picture(colored_sphere(glm::vec4(c.color, 1.0f)), &finished, by_vertex);
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < want.pixels.size(); ++i)
      if (want.pixels[i].w > 0.99f)
        for (int k = 0; k < 3; ++k)
          sum += std::abs(linear_to_srgb(got.pixels[i][k]) - linear_to_srgb(want.pixels[i][k])), ++n;
    EXPECT_LT(sum / double(n), 2.0 / 255.0) << "mean difference, sRGB";
  }
}

TEST(MapColor, AnRgbkMapMixesItsFourLayersByTheColor) {
  // Four made-up layers: K dark grey, R, G and B each lit in its own color.
  SphereMap map = make_sphere_map(128, Parameterization::orthographic,
                                  [](const glm::vec3& n) { return glm::vec3(0.1f + 0.1f * n.z); });
  for (int k = 0; k < 3; ++k) {
    glm::vec3 tint(0.05f);
    tint[k] = 0.9f;
    map.extra_layers.push_back(make_sphere_map(128, Parameterization::orthographic, [&](const glm::vec3& n) {
                                 return tint * n.z;
                               }).image);
  }
  ASSERT_EQ(map.layers(), MapLayers::rgbk);
  const glm::vec3 c(0.7f, 0.2f, 0.1f);
  const auto sphere = test::mesh_of("builtin:sphere:32");
  std::vector<Image> alone;
  for (std::size_t l = 0; l < 4; ++l) {
    const SphereMap one = layer_alone(map, l);
    alone.push_back(picture(sphere, &one));
  }
  const std::vector<std::pair<glm::vec3, const Image*>> want = {
      {glm::vec3(1.0f - c.r - c.g - c.b), &alone[0]},
      {glm::vec3(c.r), &alone[1]},
      {glm::vec3(c.g), &alone[2]},
      {glm::vec3(c.b), &alone[3]}};
  const SphereMap baked = colored_map(map, {SurfaceColor::Source::constant, c, {}});
  EXPECT_LE(worst_against(picture(sphere, &baked), want), 1.0f / 255.0f);
  Look by_vertex = default_look();
  by_vertex.color.source = SurfaceColor::Source::vertex;
  EXPECT_LE(worst_against(picture(colored_sphere(glm::vec4(c, 1.0f)), &map, by_vertex), want), 1.0f / 255.0f);
}

TEST(MapColor, WhiteWithNoSpecularIsTodaysPictureByteForByte) {
  const SphereMap map = two_layer_palette();
  const SphereMap diffuse = layer_alone(map, 0);
  SphereMap no_specular = map;
  std::fill(no_specular.extra_layers[0].pixels.begin(), no_specular.extra_layers[0].pixels.end(),
            glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  const auto sphere = test::mesh_of("builtin:sphere:32");
  const auto srgb = [](const Image& image) {
    std::vector<std::uint8_t> px(image.pixels.size() * 4);
    pack_srgb8(image, px.data());
    return px;
  };
  const auto today = srgb(picture(sphere, &diffuse));
  EXPECT_EQ(srgb(picture(sphere, &no_specular)), today) << "a look without a color";
  Look by_vertex = default_look();
  by_vertex.color.source = SurfaceColor::Source::vertex;
  EXPECT_EQ(srgb(picture(colored_sphere(glm::vec4(1.0f)), &no_specular, by_vertex)), today)
      << "white vertex colors, per pixel";
  // The default look itself, whose palette is one layer without a color.
  PortraitRequest request;
  request.width = request.height = 64;
  Look colorless = default_look();
  colorless.color = {};
  EXPECT_EQ(srgb(PortraitRenderer().render(sphere, colorless, request)),
            srgb(PortraitRenderer().render(sphere, default_look(), request)));
}

// Mean linear color of the figure's pixels in rows [y0, y1).
glm::vec3 mean_rows(const Image& image, int y0, int y1) {
  glm::dvec3 sum(0.0);
  double n = 0.0;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.at(x, y).w > 0.99f) sum += glm::dvec3(glm::vec3(image.at(x, y))), n += 1.0;
  return n > 0 ? glm::vec3(sum / n) : glm::vec3(0.0f);
}

TEST(MapColor, VertexColorsOfAPlyShowWhereTheyAre) {
  // A sphere written as ASCII PLY, red above its equator and blue below (8-bit sRGB, as scanners write).
  const Mesh sphere = load_mesh("builtin:sphere:24");
  std::string ply =
      "ply\nformat ascii 1.0\nelement vertex " + std::to_string(sphere.positions.size()) +
      "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar "
      "green\nproperty uchar blue\nelement face " +
      std::to_string(sphere.triangles.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const glm::vec3& p : sphere.positions)
    ply += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) +
           (p.y > 0.0f ? " 220 30 30\n" : " 30 40 220\n");
  for (const glm::uvec3& t : sphere.triangles)
    ply += "3 " + std::to_string(t.x) + " " + std::to_string(t.y) + " " + std::to_string(t.z) + "\n";
  const auto path = test::output_dir("map_color") / "two_tone.ply";
  test::write_file(path, ply);
  const Mesh loaded = load_mesh(path.string());
  ASSERT_EQ(loaded.colors.size(), loaded.positions.size());
  EXPECT_NEAR(loaded.colors.front().r,
              srgb_to_linear(loaded.positions.front().y > 0 ? 220 / 255.0f : 30 / 255.0f), 1e-5f);
  PortraitRequest request;
  request.width = request.height = 96;
  request.lines = false;
  request.background = std::optional<glm::vec3>();  // the figure's pixels alone are opaque
  request.color = SurfaceColor{SurfaceColor::Source::vertex, glm::vec3(1.0f), {}};
  const Image image = PortraitRenderer().render(test::mesh_of(path.string()), default_look(), request);
  const glm::vec3 top = mean_rows(image, 20, 40), bottom = mean_rows(image, 56, 76);
  EXPECT_GT(top.r, 2.0f * top.b) << "red above";
  EXPECT_GT(bottom.b, 2.0f * bottom.r) << "blue below";
}

std::string base64(const std::string& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto at = [&](std::size_t i) {
    return i < bytes.size() ? std::uint32_t(std::uint8_t(bytes[i])) : 0u;
  };
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t v = at(i) << 16 | at(i + 1) << 8 | at(i + 2);
    out += digits[(v >> 18) & 63];
    out += digits[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? digits[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? digits[v & 63] : '=';
  }
  return out;
}

TEST(MapColor, AGltfBaseColorTextureShowsItsColors) {
  // A square facing the camera, its texture red on the left and green on the right, all in one .gltf.
  const float positions[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
  const float uvs[] = {0, 1, 1, 1, 1, 0, 0, 0};
  const std::uint16_t indices[] = {0, 1, 2, 0, 2, 3};
  std::string buffer(reinterpret_cast<const char*>(positions), sizeof positions);
  buffer.append(reinterpret_cast<const char*>(uvs), sizeof uvs);
  buffer.append(reinterpret_cast<const char*>(indices), sizeof indices);
  Image texture(2, 1);
  texture.at(0, 0) = glm::vec4(0.8f, 0.02f, 0.02f, 1.0f);
  texture.at(1, 0) = glm::vec4(0.02f, 0.8f, 0.02f, 1.0f);
  const std::string png = encode_png_srgb(texture, "test");
  const std::string gltf = R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0, "name": "card"}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2, "material": 0}]}],
    "materials": [{"name": "paper", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
    "textures": [{"source": 0, "sampler": 0}],
    "samplers": [{"magFilter": 9728, "minFilter": 9728}],
    "images": [{"uri": "data:image/png;base64,)" +
                           base64(png) + R"("}],
    "buffers": [{"byteLength": )" +
                           std::to_string(buffer.size()) +
                           R"(, "uri": "data:application/octet-stream;base64,)" + base64(buffer) + R"("}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 32},
                    {"buffer": 0, "byteOffset": 80, "byteLength": 12}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-1, -1, 0], "max": [1, 1, 0]},
                  {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC2"},
                  {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}]})";
  const auto path = test::output_dir("map_color") / "card.gltf";
  test::write_file(path, gltf);
  const Mesh loaded = load_mesh(path.string());
  ASSERT_EQ(loaded.textures.size(), 1u);
  ASSERT_EQ(loaded.uvs.size(), loaded.positions.size());
  PortraitRequest request;
  request.width = request.height = 96;
  request.lines = false;
  request.camera.eye = glm::vec3(0, 0, 4);
  request.color = SurfaceColor{SurfaceColor::Source::texture, glm::vec3(1.0f), {}};
  const Image image = PortraitRenderer().render(test::mesh_of(path.string()), default_look(), request);
  glm::dvec3 left(0.0), right(0.0);
  for (int y = 40; y < 56; ++y) {
    left += glm::dvec3(glm::vec3(image.at(30, y)));
    right += glm::dvec3(glm::vec3(image.at(66, y)));
  }
  EXPECT_GT(left.r, 3.0 * left.g) << "red on the left";
  EXPECT_GT(right.g, 3.0 * right.r) << "green on the right";
  // Without the look's color the texture is not used: the card is the map's skin.
  request.color.reset();
  const Image plain = PortraitRenderer().render(test::mesh_of(path.string()), default_look(), request);
  EXPECT_GT(plain.at(66, 48).r, plain.at(66, 48).g);
}

TEST(MapColor, AskingForColorsTheMeshHasNotIsAnError) {
  PortraitRequest request;
  request.width = request.height = 32;
  request.color = SurfaceColor{SurfaceColor::Source::vertex, glm::vec3(1.0f), {}};
  try {
    PortraitRenderer().render(test::mesh_of("builtin:sphere:8"), default_look(), request);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no vertex colors"), std::string::npos) << e.what();
  }
}

// A long box along the view's depth, seen from above and in front: its near end low in the picture, its
// far end high.
std::shared_ptr<const MeshData> long_box() {
  Mesh box = load_mesh("builtin:cube");
  for (glm::vec3& p : box.positions) p *= glm::vec3(0.5f, 0.5f, 4.0f);
  return make_mesh_data(build_topology(box), "long box");
}

// The standard deviation of lightness over the figure's pixels in rows [y0, y1).
double contrast(const Image& image, int y0, int y1) {
  double sum = 0.0, sum2 = 0.0, n = 0.0;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.at(x, y).w > 0.99f) {
        const double l = linear_to_oklab(glm::vec3(image.at(x, y))).x;
        sum += l, sum2 += l * l, n += 1.0;
      }
  return n > 1 ? std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n))) : 0.0;
}

TEST(DepthCue, AtZeroStrengthTheCueChangesNothing) {
  const auto box = long_box();
  PortraitRequest request;
  request.width = request.height = 96;
  request.camera.eye = glm::vec3(2.0f, 3.0f, 7.0f);
  const Image today = PortraitRenderer().render(box, default_look(), request);
  Look look = default_look();
  look.depth_cue = {DepthCue::By::focus, 0.0f, 0.1f, 0.6f, 0.4f};
  const Image cued = PortraitRenderer().render(box, look, request);
  ASSERT_EQ(cued.pixels.size(), today.pixels.size());
  EXPECT_TRUE(std::equal(cued.pixels.begin(), cued.pixels.end(), today.pixels.begin()));
}

TEST(DepthCue, AtFullStrengthTheFarHalfLosesContrast) {
  const auto box = long_box();
  PortraitRequest request;
  request.width = request.height = 128;
  request.lines = false;
  request.camera.eye = glm::vec3(3.0f, 6.0f, 9.0f);
  Look look = default_look();
  look.background.reset();
  const Image plain = PortraitRenderer().render(box, look, request);
  look.depth_cue = {DepthCue::By::depth, 1.0f, 0.3f, 0.8f, 0.0f};
  const Image cued = PortraitRenderer().render(box, look, request);
  // Rows of the figure, split at its middle: the upper half is the far one.
  int top = cued.height, bottom = 0;
  for (int y = 0; y < plain.height; ++y)
    for (int x = 0; x < plain.width; ++x)
      if (plain.at(x, y).w > 0.99f) top = std::min(top, y), bottom = std::max(bottom, y);
  const int middle = (top + bottom) / 2;
  const double far_plain = contrast(plain, top, middle), far_cued = contrast(cued, top, middle);
  const double near_plain = contrast(plain, middle, bottom), near_cued = contrast(cued, middle, bottom);
  EXPECT_LT(far_cued, 0.6 * far_plain) << "far half " << far_cued << " vs " << far_plain;
  EXPECT_GT(near_cued, 0.5 * near_plain) << "near half " << near_cued << " vs " << near_plain;
  EXPECT_LT(far_cued / far_plain, near_cued / near_plain) << "the far half loses more than the near one";
}

}  // namespace
}  // namespace airbrush
