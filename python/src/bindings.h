// The Python module's shared pieces: the mesh and look objects, NumPy and JSON conversions, and one
// registration function per part of the API (the keywords in keywords.h).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "airbrush/geometry/mesh_info.h"
#include "airbrush/geometry/mesh_parts.h"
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

/// The look a call is given: None (the default look), a Look, a path to a look file, or a dict of a look
/// file's keys.
Look look_argument(const py::handle& look);

/// The path `value` names (a str or an os.PathLike), or nullopt for anything else.
std::optional<std::string> path_of(const py::handle& value);
/// The name of `value`'s type as Python writes it ("str", "NoneType"), for messages.
std::string type_name(const py::handle& value);

/// The mesh with only the parts `filter` keeps (the mesh itself for an empty filter).
std::shared_ptr<const MeshData> with_parts(const PyMesh& mesh, const PartFilter& filter);

/// A 3-vector from a sequence of three finite numbers (that fit a float); throws Error::in_field(where).
glm::vec3 vec3_of(const py::handle& value, const std::string& where);

/// An image from an (H, W, 3|4) array: floats are linear, uint8 sRGB. Throws Error(where, ...).
Image image_of(const py::array& array, const std::string& where);
/// An (H, W, 4) float32 array (linear) of `image`'s pixels, taken over without a copy.
py::array_t<float> array_of(Image&& image);
/// A map from an (S, S, 3|4) array (one layer), a (2, S, S, 3|4) array or a pair of (S, S, 3|4) arrays (a
/// diffuse and a specular layer); its disk finished (finish_disk). Throws Error naming `where`.
SphereMap map_of_arrays(const py::object& arrays, const std::string& where, Parameterization p);
/// A map as NumPy: (S, S, 4) for one layer, (2, S, S, 4) for a diffuse and a specular layer, (4, S, S, 4)
/// for RGBK (K, R, G, B).
py::array_t<float> arrays_of_map(SphereMap&& map);

/// JSON to Python values (through the json module) and back; errors name `where`.
py::object json_to_python(const nlohmann::json& j);
nlohmann::json json_from_python(const py::handle& value, const std::string& where);

void register_mesh(py::module_& m);
void register_lines(py::module_& m);
void register_look(py::module_& m);
void register_envmap(py::module_& m);
void register_renderer(py::module_& m);
void register_camera(py::module_& m);
/// The camera dict (airbrush.camera) of `mesh` in a width x height frame under the view keywords; errors
/// name `function`'s keywords.
py::dict camera_of(const PyMesh& mesh, int width, int height, const py::object& look,
                   const py::kwargs& kwargs, const char* function);

}  // namespace airbrush::python
