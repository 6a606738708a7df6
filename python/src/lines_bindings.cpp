// airbrush.lines and airbrush.strokes: a view's feature edges and its strokes, found by the same pipeline as
// `airbrush lines` (the look's parts and their settings, the view framed as render frames it).
#include <cstring>

#include <pybind11/stl.h>

#include "airbrush/core/error.h"
#include "airbrush/lines/figure_strokes.h"
#include "airbrush/look/look_strokes.h"
#include "airbrush/look/part_looks.h"
#include "bindings.h"
#include "keywords.h"

namespace airbrush::python {
namespace {

py::dict lines(const PyMesh& mesh, int width, int height, const py::object& look_arg,
               const py::kwargs& kwargs) {
  const Keywords k(kwargs, "lines", joined(joined(kViewKeywords, kPartKeywords), {"crease"}));
  const ViewRequest request = view_request(width, height, k);
  const Look look = look_argument(look_arg);
  LineParams params;
  params.crease_degrees = k.number("crease").value_or(look.crease_degrees);
  if (!(params.crease_degrees >= 0.0f && params.crease_degrees <= 180.0f))
    throw Error::in_field("crease", "must be from 0 to 180 degrees");
  const ShownFigure figure = shown_figure(with_parts(mesh, part_filter(k)), look);
  FeatureLines found;
  {
    py::gil_scoped_release release;
    const Camera cam = frame_view(request, figure.mesh->frame_bounds());
    params.light = cam.eye_to_mesh(request.light.value_or(glm::normalize(look.light)));
    HierarchyScratch scratch;
    figure.mesh->search().lines(cam.line_view(), params, found, scratch);
  }
  py::dict edges, counts;
  for (std::size_t kind = 0; kind < kLineKindCount; ++kind) {
    const std::string name(line_kind_name(static_cast<LineKind>(kind)));
    const auto& list = found.edges[kind];
    py::array_t<std::uint32_t> a({list.size(), std::size_t(2)});
    if (!list.empty()) std::memcpy(a.mutable_data(), list.data(), list.size() * 2 * sizeof(std::uint32_t));
    edges[name.c_str()] = a;
    counts[name.c_str()] = list.size();
  }
  py::dict out;
  out["edges"] = edges;
  out["counts"] = counts;
  return out;
}

py::list strokes(const PyMesh& mesh, int width, int height, const py::object& look_arg,
                 const py::kwargs& kwargs) {
  const Keywords k(kwargs, "strokes", joined(joined(kViewKeywords, kPartKeywords), {"hidden"}));
  const ViewRequest request = view_request(width, height, k);
  const Look look = look_argument(look_arg);
  const bool hidden = k.value<bool>("hidden", false);
  const ShownFigure figure = shown_figure(with_parts(mesh, part_filter(k)), look);
  std::vector<Stroke> found;
  {
    py::gil_scoped_release release;
    const Camera cam = frame_view(request, figure.mesh->frame_bounds());
    std::vector<std::uint32_t> settings_of_part;
    std::vector<StrokeSettings> settings = figure.stroke_settings(settings_of_part);
    for (StrokeSettings& s : settings) s.keep_hidden = s.keep_hidden || hidden;
    find_figure_strokes(*figure.mesh, cam, request.light.value_or(glm::normalize(look.light)), settings,
                        settings_of_part, nullptr, SearchMethod::hierarchy, found);
  }
  py::list out;
  const std::vector<MeshPart>& parts = figure.mesh->topology().parts;
  for (const Stroke& s : found) {
    py::array_t<float> points({s.points.size(), std::size_t(4)});
    std::memcpy(points.mutable_data(), s.points.data(), s.points.size() * sizeof(glm::vec4));
    py::dict d;
    d["kind"] = std::string(stroke_kind_name(s.kind));
    d["part"] = parts[s.part].name;
    d["closed"] = s.closed;
    d["visible"] = s.visible;
    d["points"] = points;
    out.append(d);
  }
  return out;
}

}  // namespace

void register_lines(py::module_& m) {
  const ViewRequest defaults;
  m.def(
      "lines", &lines, py::arg("mesh"), py::arg("width") = defaults.width,
      py::arg("height") = defaults.height, py::arg("look") = py::none(),
      R"(The feature edges of the view render frames for the same keywords, as `airbrush lines --json --edges`:
{"edges": {kind: (N, 2) uint32 vertex indices}, "counts": {kind: N}}. Keywords: the view's (view_dir, eye,
target, up, ortho, fov, margin, framing, light), parts and hide, crease (degrees; default: the look's).)");
  m.def("strokes", &strokes, py::arg("mesh"), py::arg("width") = defaults.width,
        py::arg("height") = defaults.height, py::arg("look") = py::none(),
        R"(The visible strokes of the view, as the look draws them (its parts and their settings), framed as
render frames it: a list of {"kind", "part", "closed", "visible", "points": (N, 4) float32 (x, y, depth,
warm)}. Keywords: the view's, parts and hide, hidden (also the hidden parts, "visible": False).)");
}

}  // namespace airbrush::python
