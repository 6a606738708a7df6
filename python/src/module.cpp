// The `airbrush` Python module (its native part, airbrush._native): the conversions its parts share and the
// translation of errors here; meshes, lines and strokes, looks, shading models and the renderer in their own
// files.
#include <cmath>
#include <cstring>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <glm/geometric.hpp>

#include "airbrush/core/error.h"
#include "airbrush/core/json_object.h"
#include "airbrush/core/limits.h"
#include "airbrush/geometry/load_mesh.h"
#include "airbrush/image/color.h"
#include "airbrush/lines/extract_lines.h"
#include "airbrush/lines/view_strokes.h"
#include "airbrush/look/look_strokes.h"
#include "bindings.h"

namespace airbrush::python {

std::optional<std::string> path_of(const py::handle& value) {
  if (!py::isinstance<py::str>(value) && !py::hasattr(value, "__fspath__")) return std::nullopt;
  return py::str(py::module_::import("os").attr("fspath")(value)).cast<std::string>();
}

std::string type_name(const py::handle& value) {
  return py::str(py::type::handle_of(value).attr("__name__"));
}

glm::vec3 vec3_of(const py::handle& value, const std::string& where) {
  try {
    const auto v = value.cast<std::vector<double>>();
    if (v.size() == 3 && fits_float(v[0]) && fits_float(v[1]) && fits_float(v[2]))
      return glm::vec3(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
  } catch (const py::cast_error&) {
  }
  throw Error::in_field(where, "expected three finite numbers X, Y, Z");
}

Image image_of(const py::array& array, const std::string& where) {
  if (array.ndim() != 3 || (array.shape(2) != 3 && array.shape(2) != 4) || array.shape(0) < 1 ||
      array.shape(1) < 1)
    throw Error(where, "expected an (H, W, 3) or (H, W, 4) array");
  const int h = static_cast<int>(array.shape(0)), w = static_cast<int>(array.shape(1));
  const int channels = static_cast<int>(array.shape(2));
  Image image(w, h, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  if (py::isinstance<py::array_t<std::uint8_t>>(array)) {
    const auto a = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(array);
    const std::uint8_t* p = a.data();
    for (std::size_t i = 0; i < image.pixels.size(); ++i, p += channels)
      image.pixels[i] = glm::vec4(srgb_to_linear(glm::vec3(p[0], p[1], p[2]) / 255.0f),
                                  channels == 4 ? p[3] / 255.0f : 1.0f);
    return image;
  }
  if (array.dtype().kind() != 'f') throw Error(where, "expected float (linear) or uint8 (sRGB) values");
  const auto a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(array);
  const float* p = a.data();
  for (std::size_t i = 0; i < image.pixels.size(); ++i, p += channels) {
    image.pixels[i] = glm::vec4(p[0], p[1], p[2], channels == 4 ? p[3] : 1.0f);
    if (!std::isfinite(p[0] + p[1] + p[2] + (channels == 4 ? p[3] : 0.0f)))
      throw Error(where, "has values that are not finite");
  }
  return image;
}

SphereMap map_of_arrays(const py::object& arrays, const std::string& where, Parameterization p) {
  std::vector<Image> layers;
  const bool stacked = py::isinstance<py::array>(arrays) && arrays.cast<py::array>().ndim() == 4;
  if (stacked || (!py::isinstance<py::array>(arrays) && py::isinstance<py::sequence>(arrays) &&
                  !py::isinstance<py::str>(arrays))) {
    const py::sequence items = arrays;
    if (py::len(items) != 2)
      throw Error(where,
                  "layers come as a diffuse and a specular image, not " + std::to_string(py::len(items)));
    // Each item held while it is read: a stacked array's items are views made on the fly, freed as soon as
    // nothing holds them (a bare handle to one read freed memory).
    for (std::size_t i = 0; i < 2; ++i) {
      const py::object item = items[i];
      layers.push_back(image_of(py::array::ensure(item), where));
    }
  } else {
    layers.push_back(image_of(arrays.cast<py::array>(), where));
  }
  for (const Image& l : layers)
    if (l.width != l.height || l.width != layers.front().width)
      throw Error(where, "a map's layers are square images of one size");
  SphereMap map{std::move(layers.front()), p};
  for (std::size_t i = 1; i < layers.size(); ++i) map.extra_layers.push_back(std::move(layers[i]));
  finish_disk(map);
  return map;
}

py::array_t<float> arrays_of_map(SphereMap&& map) {
  if (map.layers() == MapLayers::one) return array_of(std::move(map.image));
  const int s = map.size();
  py::array_t<float> out(
      {static_cast<py::ssize_t>(map.layer_count()), py::ssize_t(s), py::ssize_t(s), py::ssize_t(4)});
  float* dst = out.mutable_data();
  for (std::size_t l = 0; l < map.layer_count(); ++l)
    for (const glm::vec4& p : map.layer(l).pixels) *dst++ = p.x, *dst++ = p.y, *dst++ = p.z, *dst++ = p.w;
  return out;
}

py::array_t<float> array_of(Image&& image) {
  auto* pixels = new std::vector<glm::vec4>(std::move(image.pixels));
  py::capsule owner(pixels, [](void* p) { delete static_cast<std::vector<glm::vec4>*>(p); });
  return py::array_t<float>({image.height, image.width, 4}, &pixels->front().x, owner);
}

py::object json_to_python(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

nlohmann::json json_from_python(const py::handle& value, const std::string& where) {
  std::string text;
  try {
    text = py::str(py::module_::import("json").attr("dumps")(value, py::arg("allow_nan") = false));
  } catch (py::error_already_set& e) {
    // json.dumps recurses as deep as the value nests: a hostile dict is a bad value, not a RecursionError.
    if (e.matches(PyExc_RecursionError))
      throw Error(where, "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    // allow_nan=False: NaN and infinities raise ValueError, as a look file cannot hold them either.
    if (e.matches(PyExc_ValueError)) throw Error(where, "expected finite numbers (no NaN or infinity)");
    throw;
  }
  check_json_depth(text, where);
  try {
    return nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw Error(where, "not JSON-like data");
  }
}

namespace {

// The one-line messages of the CLI as Python exceptions, by the error's kind: a missing file or folder
// FileNotFoundError, a file that cannot be read or written OSError, an internal failure RuntimeError, any
// other bad input ValueError.
void translate_errors() {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      PyObject* type = PyExc_ValueError;
      switch (e.kind()) {
        case Error::Kind::not_found:
          type = PyExc_FileNotFoundError;
          break;
        case Error::Kind::cannot_read:
        case Error::Kind::cannot_write:
          type = PyExc_OSError;
          break;
        case Error::Kind::internal:
          type = PyExc_RuntimeError;
          break;
        case Error::Kind::bad_value:
          break;
      }
      PyErr_SetString(type, e.what());
    }
  });
}

}  // namespace

}  // namespace airbrush::python

PYBIND11_MODULE(_native, m) {
  using namespace airbrush;
  using namespace airbrush::python;
  m.doc() = "airbrush: air-brushed portrait rendering of meshes (native part; import airbrush)";
  translate_errors();

  // NumPy's C API is set up once, here, while import holds the GIL: left to the first call that makes an
  // array, two threads could each wait for the other (one in the set-up's static guard, one for the GIL).
  (void)py::array_t<float>(0);
  m.attr("__version__") = AIRBRUSH_VERSION;  // the project's one version, as airbrush --version prints it
  register_mesh(m);
  register_lines(m);
  register_look(m);
  register_envmap(m);
  register_renderer(m);
  register_camera(m);
}
