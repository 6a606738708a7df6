// airbrush.camera and airbrush.project: the view and projection a render (or strokes) with the same keywords
// uses, as NumPy matrices, and points mapped to the drawing's pixels, so that a script can place its own 3-D
// points on the picture.
#include <cmath>
#include <limits>

#include <pybind11/stl.h>

#include "airbrush/core/error.h"
#include "airbrush/look/part_looks.h"
#include "bindings.h"
#include "keywords.h"

namespace airbrush::python {
namespace {

// `m` as a 4x4 float64 array in the usual math order (row r, column c), so that eye = view @ (x, y, z, 1).
py::array_t<double> matrix_of(const glm::mat4& m) {
  py::array_t<double> out({4, 4});
  auto a = out.mutable_unchecked<2>();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) a(r, c) = m[c][r];  // glm is column-major
  return out;
}

glm::mat4 matrix_from(const py::handle& value, const char* key) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a || a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4)
    throw Error::in_field(std::string("camera.") + key, "expected a 4x4 matrix");
  glm::mat4 m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[c][r] = static_cast<float>(a.at(r, c));
  return m;
}

}  // namespace

py::dict camera_of(const PyMesh& mesh, int width, int height, const py::object& look_arg,
                   const py::kwargs& kwargs, const char* function) {
  const Keywords k(kwargs, function, joined(kViewKeywords, kPartKeywords));
  const ViewRequest request = view_request(width, height, k);
  const ShownFigure figure = shown_figure(with_parts(mesh, part_filter(k)), look_argument(look_arg));
  Camera cam;
  {
    py::gil_scoped_release release;
    cam = frame_view(request, figure.mesh->frame_bounds());
  }
  py::dict d;
  d["view"] = matrix_of(cam.view);
  d["projection"] = matrix_of(cam.projection);
  d["viewport"] = py::make_tuple(0, 0, cam.width, cam.height);
  d["orthographic"] = cam.orthographic;
  d["eye"] = py::make_tuple(cam.eye.x, cam.eye.y, cam.eye.z);
  return d;
}

void register_camera(py::module_& m) {
  const ViewRequest defaults;
  m.def(
      "camera",
      [](const PyMesh& mesh, int width, int height, const py::object& look, const py::kwargs& kwargs) {
        return camera_of(mesh, width, height, look, kwargs, "camera");
      },
      py::arg("mesh"), py::arg("width") = defaults.width, py::arg("height") = defaults.height,
      py::arg("look") = py::none(),
      R"(The camera a render or strokes() with the same keywords frames: {"view", "projection": 4x4 float64
(eye = view @ (x, y, z, 1), clip = projection @ eye, OpenGL's conventions), "viewport": (0, 0, width,
height), "orthographic", "eye"}. Keywords: the view's and parts, hide (the framing follows the parts shown).)");
  m.def(
      "project",
      [](const py::object& points, const py::dict& camera) {
        const auto p = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(points);
        if (!p || p.ndim() != 2 || p.shape(1) != 3)
          throw Error::in_field("points", "expected an (N, 3) array of points");
        for (const char* key : {"view", "projection", "viewport"})
          if (!camera.contains(key)) throw Error::in_field("camera", std::string("has no '") + key + "'");
        const glm::mat4 view = matrix_from(camera["view"], "view");
        const glm::mat4 projection = matrix_from(camera["projection"], "projection");
        const auto viewport = camera["viewport"].cast<std::vector<double>>();
        if (viewport.size() != 4) throw Error::in_field("camera.viewport", "expected (x, y, width, height)");
        const bool orthographic = projection[3][3] == 1.0f;
        py::array_t<double> out({p.shape(0), py::ssize_t{3}});
        auto o = out.mutable_unchecked<2>();
        const auto in = p.unchecked<2>();
        for (py::ssize_t i = 0; i < p.shape(0); ++i) {
          const glm::vec4 e = view * glm::vec4(in(i, 0), in(i, 1), in(i, 2), 1.0f);
          const glm::vec4 clip = projection * e;
          const bool behind = !orthographic && !(clip.w > 0.0f);
          const double nan = std::numeric_limits<double>::quiet_NaN();
          // As the strokes' points: pixels with y down from the top left, and eye-space depth.
          o(i, 0) = behind ? nan : viewport[0] + (clip.x / clip.w * 0.5 + 0.5) * viewport[2];
          o(i, 1) = behind ? nan : viewport[1] + (0.5 - clip.y / clip.w * 0.5) * viewport[3];
          o(i, 2) = behind ? nan : -e.z;
        }
        return out;
      },
      py::arg("points"), py::arg("camera"),
      R"((N, 3) points in mesh coordinates to (N, 3) (x, y, depth): pixels with y down from the top left (pixel
centres at +0.5) and eye-space depth, as strokes() gives them; NaN for a point behind the eye.)");
}

}  // namespace airbrush::python
