// Figures of parts drawn: parts chosen on the command line, a map per part, glTF instances where their
// nodes put them, lines where parts cross, and a layer per part in a drawing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "../part_meshes.h"
#include "../test_support.h"
#include "airbrush/geometry/load_mesh.h"
#include "airbrush/image/image_io.h"
#include "airbrush/render/portrait.h"
#include "render_support.h"

namespace airbrush {
namespace {

using test::q;

TEST(PartsRender, ASphereCrossingAPlaneHasOneClosedIntersectionStrokeOnTheAnalyticCircle) {
  const auto dir = test::output_dir("parts_circle");
  test::write_file(dir / "sp.obj", test::sphere_and_plane_obj(0.3f));
  const std::string view = " --size 1024x1024 --ortho --view-dir 0,0,-1 --margin 0";
  const auto r =
      test::run_cli("lines " + q(dir / "sp.obj") + view + " --strokes --kinds intersection --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["strokes"].size(), 1u) << r.out.substr(0, 400);
  const auto& s = j["strokes"][0];
  EXPECT_EQ(s["kind"], "intersection");
  EXPECT_TRUE(s["closed"].get<bool>());
  EXPECT_EQ(s["part"], "sphere");
  // Framed with no margin, the 3-wide plane spans the 1024 pixels: the circle of crossing has a radius of
  // sqrt(1 - 0.3^2) / 1.5 * 512 pixels about the centre.
  const float radius = std::sqrt(1.0f - 0.09f) / 1.5f * 512.0f;
  float worst = 0.0f;
  for (const auto& p : s["points"])
    worst = std::max(worst,
                     std::abs(std::hypot(p[0].get<float>() - 512.0f, p[1].get<float>() - 512.0f) - radius));
  EXPECT_LT(worst, 0.5f);
  // With the plane hidden: no intersection, and the plane's pixels are background.
  const auto hidden = test::run_cli("lines " + q(dir / "sp.obj") + view +
                                    " --strokes --kinds intersection --json --hide plane");
  ASSERT_EQ(hidden.exit_code, 0) << hidden.err;
  EXPECT_TRUE(nlohmann::json::parse(hidden.out)["strokes"].empty());
  const auto png = test::run_cli("render " + q(dir / "sp.obj") + view +
                                 " --hide plane --background transparent -o " + q(dir / "sphere.png"));
  ASSERT_EQ(png.exit_code, 0) << png.err;
  const Image sphere = read_image((dir / "sphere.png").string());
  // Framed to the sphere alone now: its corners, which the plane filled, are empty.
  EXPECT_EQ(sphere.at(20, 20).w, 0.0f);
  EXPECT_EQ(sphere.at(1000, 1000).w, 0.0f);
  EXPECT_GT(sphere.at(512, 512).w, 0.99f);
}

TEST(PartsRender, EachPartShadedByItsOwnMapWhereItShows) {
  const auto dir = test::output_dir("parts_maps");
  test::write_file(dir / "spheres.obj", test::two_spheres_obj(24));
  Look look = parse_look(nlohmann::json::parse(R"({"background": "transparent",
      "shading": {"palette": {"stops": [{"color": "#1030e0", "t": 0}, {"color": "#2040ff", "t": 1}], "highlight": null},
                  "rim": null},
      "parts": [{"match": "Red", "shading": {"palette": {"stops": [{"color": "#e01010", "t": 0},
                                                                 {"color": "#ff3020", "t": 1}]}}}]})"),
                         "look", "");
  PortraitRenderer portrait;
  PortraitRequest request;
  request.width = 300, request.height = 160;
  request.lines = false, request.blur = false;
  request.part_ids = true;
  const auto mesh = load_mesh_data((dir / "spheres.obj").string());
  const Image image = portrait.render(mesh, look, request);
  const std::vector<std::uint32_t> ids = portrait.part_ids();
  ASSERT_EQ(ids.size(), image.pixels.size());
  std::size_t red = 0, blue = 0;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const glm::vec4 c = image.pixels[i];
    if (c.w < 1.0f) continue;  // the parts' edges, where samples mix
    if (ids[i] == 1) {
      EXPECT_GT(c.r, 4.0f * c.b) << "the left sphere (material Red) is red at " << i;
      ++red;
    }
    if (ids[i] == 2) {
      EXPECT_GT(c.b, 4.0f * c.r) << "the right one is blue at " << i;
      ++blue;
    }
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(red, 2000u);
  EXPECT_GT(blue, 2000u);
  EXPECT_EQ(portrait.maps_built(), 2) << "one map per distinct shading";
  // Hiding the right sphere by a rule: none of its pixels, and the view framed to the left one.
  look.parts.push_back({"right", false, {}, {}});
  portrait.render(mesh, look, request);
  const std::vector<std::uint32_t> left_only = portrait.part_ids();
  EXPECT_EQ(std::count(left_only.begin(), left_only.end(), 2u), 0);
  EXPECT_GT(std::count(left_only.begin(), left_only.end(), 1u), 4 * (std::ptrdiff_t)red / 3);
}

TEST(PartsRender, GltfInstancesAreDrawnWhereTheirNodesPutThem) {
  const auto dir = test::output_dir("parts_instances");
  test::write_file(dir / "pair.gltf", test::instanced_cube_gltf());
  const auto mesh = load_mesh_data((dir / "pair.gltf").string());
  ASSERT_EQ(mesh->topology().parts.size(), 2u);
  PortraitRenderer portrait;
  PortraitRequest request;
  request.width = 400, request.height = 200;
  request.part_ids = true;
  request.lines = false;
  portrait.render(mesh, default_look(), request);
  const std::vector<std::uint32_t> ids = portrait.part_ids();
  // Project the nodes' placements of the cube's centre and corners with the camera the render used.
  const FrameSettings frame = portrait_frame(request, mesh->frame_bounds(), default_look());
  const auto pixel = [&](const glm::vec3& p) {
    const glm::vec4 c = frame.camera.projection * frame.camera.view * glm::vec4(p, 1.0f);
    return glm::ivec2(int((c.x / c.w * 0.5f + 0.5f) * 400), int((0.5f - c.y / c.w * 0.5f) * 200));
  };
  const auto id_at = [&](const glm::vec3& p) {
    const glm::ivec2 q = pixel(p);
    return ids[std::size_t(std::clamp(q.y, 0, 199)) * 400 + std::clamp(q.x, 0, 399)];
  };
  EXPECT_EQ(id_at({-2, 0, 0}), 1u) << "the left instance about (-2, 0, 0)";
  EXPECT_EQ(id_at({2, 0, 0}), 2u) << "the right one about (2, 0, 0)";
  EXPECT_EQ(id_at({2, 0.8f, 0}), 0u) << "scaled by half: nothing 0.8 above its centre";
  EXPECT_EQ(id_at({-2, 0.8f, 0}), 1u) << "the left one unscaled: still there";
  EXPECT_EQ(id_at({0, 0, 0}), 0u) << "nothing between them";
}

TEST(PartsRender, TheMakeHumanBodyAloneIsTheBodyAndHiddenJointsLeaveNoPixel) {
  AIRBRUSH_REQUIRE_SHARED_DATA();
  const auto source = test::shared_data() / "meshes/human/makehuman_base_hm08.obj";
  const auto dir = test::output_dir("parts_makehuman");
  // An OBJ of the body group's faces alone, written here from the loaded mesh.
  const Mesh all = load_mesh(source.string());
  const MeshPart& body = all.parts.front();
  ASSERT_EQ(body.name, "body");
  std::ostringstream obj;
  for (const glm::vec3& p : all.positions) obj << "v " << p.x << " " << p.y << " " << p.z << "\n";
  for (std::uint32_t f = body.first_face; f < body.end_face(); ++f)
    obj << "f " << all.triangles[f].x + 1 << " " << all.triangles[f].y + 1 << " " << all.triangles[f].z + 1
        << "\n";
  test::write_file(dir / "body.obj", obj.str());
  const std::string view = " --size 300x600 --no-lines --no-blur --background transparent";
  ASSERT_EQ(
      test::run_cli("render " + q(source) + " --parts body" + view + " -o " + q(dir / "parts.png")).exit_code,
      0);
  ASSERT_EQ(test::run_cli("render " + q(dir / "body.obj") + view + " -o " + q(dir / "body.png")).exit_code,
            0);
  const Image a = read_image((dir / "parts.png").string()), b = read_image((dir / "body.png").string());
  std::vector<std::uint8_t> ma(a.pixels.size()), mb(b.pixels.size());
  for (std::size_t i = 0; i < ma.size(); ++i) ma[i] = a.pixels[i].w > 0.5f, mb[i] = b.pixels[i].w > 0.5f;
  EXPECT_GE(test::iou(ma, mb), 0.99);
  // --hide 'joint-*': no pixel of any joint.
  PortraitRenderer portrait;
  PortraitRequest request;
  request.width = 300, request.height = 600;
  request.part_ids = true;
  const auto figure = load_mesh_data({source.string()}, {{}, {"joint-*"}});
  portrait.render(figure, default_look(), request);
  const std::vector<std::uint32_t> ids = portrait.part_ids();
  for (std::size_t p = 0; p < figure->topology().parts.size(); ++p)
    EXPECT_EQ(figure->topology().parts[p].name.rfind("joint-", 0), std::string::npos);
  const auto everything = load_mesh_data(source.string());
  portrait.render(everything, default_look(), request);
  std::size_t joint_pixels = 0;
  for (const std::uint32_t id : portrait.part_ids())
    joint_pixels += id > 0 && everything->topology().parts[id - 1].name.rfind("joint-", 0) == 0;
  EXPECT_GT(joint_pixels, 0u) << "shown, the joints do cover pixels";
  EXPECT_GT(std::count_if(ids.begin(), ids.end(), [](std::uint32_t id) { return id > 0; }), 10000);
}

TEST(PartsRender, ADrawingOfPartsHasALayerPerPartWithItsKindLayersInside) {
  const auto dir = test::output_dir("parts_svg");
  test::write_file(dir / "spheres.obj", test::two_spheres_obj(16));
  const auto r = test::run_cli("render " + q(dir / "spheres.obj") + " --size 300x160 -o " + q(dir / "d.svg"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string svg = test::read_file(dir / "d.svg");
  const std::size_t left = svg.find("id=\"part1-left\" inkscape:label=\"left\""),
                    right = svg.find("id=\"part2-right\" inkscape:label=\"right\"");
  ASSERT_NE(left, std::string::npos) << svg.substr(0, 2000);
  ASSERT_NE(right, std::string::npos);
  EXPECT_LT(left, right);
  EXPECT_NE(svg.find("inkscape:label=\"3 contour_cool\"", left), std::string::npos);
  // The kind layers are numbered on through the parts: the right part's first after the left's last.
  const std::size_t right_first = svg.find("inkscape:label=\"", right + 40);
  EXPECT_GT(std::stoi(svg.substr(right_first + 16)), 3);
}

// Every kind layer's id carries the number and the name its label shows ("layer3-contour_cool", "3
// contour_cool"), numbered 1, 2, 3, ... in document order through the parts, so tools that read either agree.
TEST(PartsRender, SvgLayerIdsMatchTheirLabels) {
  const auto dir = test::output_dir("parts_svg_ids");
  test::write_file(dir / "spheres.obj", test::two_spheres_obj(16));
  for (const std::string& mesh : {q(dir / "spheres.obj"), std::string("builtin:head")}) {
    const auto r = test::run_cli("render " + mesh + " --size 200x160 -o " + q(dir / "d.svg"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string svg = test::read_file(dir / "d.svg");
    const std::regex layer(
        R"re(<g inkscape:groupmode="layer" id="layer(\d+)-([a-z_-]+)" inkscape:label="(\d+) ([a-z_ ]+)")re");
    int expected = 0, kinds = 0;
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), layer); it != std::sregex_iterator(); ++it) {
      const std::smatch& m = *it;
      std::string words = m[4].str();
      std::replace(words.begin(), words.end(), ' ', '-');
      EXPECT_EQ(m[1].str(), m[3].str()) << mesh << ": " << m[0].str();
      EXPECT_EQ(m[2].str(), words) << mesh << ": " << m[0].str();
      EXPECT_EQ(std::stoi(m[1].str()), expected++) << mesh << ": " << m[0].str();
      kinds += expected > 1;
    }
    EXPECT_GE(kinds, 6) << mesh << ": the shading layer and a layer per kind";
  }
}
}  // namespace
}  // namespace airbrush
