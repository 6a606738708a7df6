// A figure's strokes in two steps (FigureStrokeSearch): the chains searched without a depth, then made
// strokes against one, the same as find_figure_strokes in one.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "../part_meshes.h"
#include "airbrush/core/error.h"
#include "airbrush/geometry/load_mesh.h"
#include "airbrush/geometry/topology.h"
#include "airbrush/lines/depth_raster.h"
#include "airbrush/lines/figure_strokes.h"
#include "airbrush/lines/mesh_data.h"
#include "airbrush/lines/view_request.h"

namespace airbrush {
namespace {

Camera view_of(const MeshData& mesh, float degrees) {
  ViewRequest r;
  r.width = r.height = 360;
  return frame_view(r, mesh.frame_bounds(), degrees, true);
}

void expect_same(const std::vector<Stroke>& got, const std::vector<Stroke>& expected) {
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].kind, expected[i].kind) << "stroke " << i;
    EXPECT_EQ(got[i].part, expected[i].part) << "stroke " << i;
    EXPECT_EQ(got[i].visible, expected[i].visible) << "stroke " << i;
    EXPECT_EQ(got[i].points, expected[i].points) << "stroke " << i;
  }
}

TEST(FigureStrokeSearch, TwoStepsGiveTheOneStepsStrokesOfTheViewLastSearched) {
  // A sphere crossing a plane, each part with settings of its own (the plane's: boundaries and
  // intersection lines, kept hidden too), each view's depth with the parts, so part boundaries come too.
  const auto mesh =
      make_mesh_data(build_topology(load_mesh_from_memory(test::sphere_and_plane_obj(), "sp.obj")));
  ASSERT_EQ(mesh->topology().parts.size(), 2u);
  StrokeSettings sphere, plane;
  sphere.kinds[static_cast<std::size_t>(StrokeKind::intersection)] = true;  // the crossing's first part
  plane.kinds.fill(false);
  for (StrokeKind k : {StrokeKind::boundary, StrokeKind::intersection, StrokeKind::part_boundary})
    plane.kinds[static_cast<std::size_t>(k)] = true;
  plane.keep_hidden = true;
  const std::vector<StrokeSettings> settings{sphere, plane};
  std::vector<std::uint32_t> settings_of_part(2);
  for (std::uint32_t p = 0; p < 2; ++p) settings_of_part[p] = mesh->topology().parts[p].name == "plane";
  const glm::vec3 light = glm::normalize(glm::vec3(-0.5f, 0.6f, 0.6f));
  FigureStrokeSearch search;
  std::vector<Stroke> got;
  EXPECT_THROW(search.strokes(nullptr, got), Error) << "nothing searched yet";
  for (const float degrees : {20.0f, 75.0f, 140.0f}) {
    const Camera a = view_of(*mesh, degrees), b = view_of(*mesh, degrees + 30.0f);
    DepthRaster depth;
    rasterize_figure_depth(mesh->topology(), b, depth);
    search.search(*mesh, a, light, settings, settings_of_part, SearchMethod::hierarchy);
    search.search(*mesh, b, light, settings, settings_of_part, SearchMethod::hierarchy);  // the last counts
    StrokeStats stats;
    search.strokes(&depth, got, &stats);
    std::vector<Stroke> expected;
    StrokeStats expected_stats;
    find_figure_strokes(*mesh, b, light, settings, settings_of_part, &depth, SearchMethod::hierarchy,
                        expected, &expected_stats);
    ASSERT_FALSE(expected.empty());
    expect_same(got, expected);
    EXPECT_EQ(stats.chains, expected_stats.chains);
    EXPECT_EQ(stats.strokes, expected_stats.strokes);
    EXPECT_GT(stats.strokes[static_cast<std::size_t>(StrokeKind::contour)], 0u);
    EXPECT_EQ(stats.chains[static_cast<std::size_t>(StrokeKind::intersection)], 1u)
        << "the circle of crossing";
    EXPECT_THROW(search.strokes(&depth, got), Error) << "once per search";
  }
}

}  // namespace
}  // namespace airbrush
