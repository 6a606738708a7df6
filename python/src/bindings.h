// The Python module's shared pieces: the mesh object, NumPy conversions, the view keywords of render and
// strokes, and one registration function per part of the API.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "airbrush/geometry/mesh_info.h"
#include "airbrush/image/image.h"
#include "airbrush/lines/mesh_data.h"
#include "airbrush/look/look.h"
#include "airbrush/render/portrait.h"

namespace airbrush::python {

namespace py = pybind11;

/// A mesh as airbrush uses it: welded, cleaned and oriented (MeshTopology), shared with every renderer
/// that draws it.
struct PyMesh {
  std::shared_ptr<const MeshData> data;
};

/// A Look held by Python (copied in and out of the C++ functions that take one).
struct PyLook {
  Look look;
};

/// The view keywords of render and strokes, as the CLI's options of the same names: view_dir, eye,
/// target, up (3-sequences), ortho, fov, margin, light. Throws Error naming the keyword.
struct ViewKeywords {
  std::optional<py::object> view_dir, eye, target, up, light;
  bool ortho = false;
  std::optional<float> fov, margin;
};
/// The view keywords as the bindings receive them, gathered.
ViewKeywords view_keywords(std::optional<py::object> view_dir, std::optional<py::object> eye,
                           std::optional<py::object> target, std::optional<py::object> up, bool ortho,
                           std::optional<float> fov, std::optional<float> margin,
                           std::optional<py::object> light);
/// The view of a width x height picture from `view` (camera and light), checked by the rules every door
/// shares (`checked`, view_request.h); errors name the keyword.
ViewRequest view_request(int width, int height, const ViewKeywords& view);
/// A portrait request of that view.
PortraitRequest portrait_request(int width, int height, const ViewKeywords& view);

/// A 3-vector from a sequence of three finite numbers; throws Error(where, ...) otherwise.
glm::vec3 vec3_of(const py::handle& value, const std::string& where);

/// An image from an (H, W, 3|4) array: floats are linear, uint8 sRGB. Throws Error(where, ...).
Image image_of(const py::array& array, const std::string& where);
/// An (H, W, 4) float32 array (linear) of `image`'s pixels, taken over without a copy.
py::array_t<float> array_of(Image&& image);

/// JSON to Python values (through the json module) and back; errors name `where`.
py::object json_to_python(const nlohmann::json& j);
nlohmann::json json_from_python(const py::handle& value, const std::string& where);

void register_look(py::module_& m);
void register_envmap(py::module_& m);
void register_renderer(py::module_& m);

}  // namespace airbrush::python
