// The `airbrush` Python module (its native part, airbrush._native): meshes, lines and strokes here; looks,
// shading models and the renderer in their own files.
#include <cmath>
#include <cstring>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <glm/geometric.hpp>

#include "airbrush/core/error.h"
#include "airbrush/geometry/load_mesh.h"
#include "airbrush/image/color.h"
#include "airbrush/lines/extract_lines.h"
#include "airbrush/lines/view_strokes.h"
#include "airbrush/look/look_strokes.h"
#include "bindings.h"

namespace airbrush::python {

glm::vec3 vec3_of(const py::handle& value, const std::string& where) {
  try {
    const auto v = value.cast<std::vector<double>>();
    if (v.size() == 3 && std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]))
      return glm::vec3(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
  } catch (const py::cast_error&) {
  }
  throw Error::in_field(where, "expected three finite numbers X, Y, Z");
}

ViewRequest view_request(int width, int height, const ViewKeywords& view) {
  ViewRequest r;
  r.width = width, r.height = height;
  CameraParams& cp = r.camera;
  cp.orthographic = view.ortho;
  if (view.fov) cp.fov_degrees = *view.fov;
  if (view.margin) cp.margin = *view.margin;
  if (view.view_dir) cp.view_dir = vec3_of(*view.view_dir, "view_dir");
  if (view.eye) cp.eye = vec3_of(*view.eye, "eye");
  if (view.target) cp.target = vec3_of(*view.target, "target");
  if (view.up) cp.up = vec3_of(*view.up, "up");
  if (view.light) r.light = vec3_of(*view.light, "light");
  return checked(r);
}

PortraitRequest portrait_request(int width, int height, const ViewKeywords& view) {
  PortraitRequest r;
  static_cast<ViewRequest&>(r) = view_request(width, height, view);
  return r;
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

py::array_t<float> array_of(Image&& image) {
  auto* pixels = new std::vector<glm::vec4>(std::move(image.pixels));
  py::capsule owner(pixels, [](void* p) { delete static_cast<std::vector<glm::vec4>*>(p); });
  return py::array_t<float>({image.height, image.width, 4}, &pixels->front().x, owner);
}

ViewKeywords view_keywords(std::optional<py::object> view_dir, std::optional<py::object> eye,
                           std::optional<py::object> target, std::optional<py::object> up, bool ortho,
                           std::optional<float> fov, std::optional<float> margin,
                           std::optional<py::object> light) {
  ViewKeywords v;
  v.view_dir = view_dir, v.eye = eye, v.target = target, v.up = up, v.light = light;
  v.ortho = ortho;
  v.fov = fov;
  v.margin = margin;
  return v;
}

py::object json_to_python(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

nlohmann::json json_from_python(const py::handle& value, const std::string& where) {
  const std::string text = py::str(py::module_::import("json").attr("dumps")(value));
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

// A read-only NumPy view of `data` (rows of `columns` values), kept alive by `owner`.
template <class T>
py::array view_of(const T* data, std::size_t rows, std::size_t columns, py::handle owner) {
  py::array a(py::dtype::of<T>(), {rows, columns}, {columns * sizeof(T), sizeof(T)}, data, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

PyMesh mesh_from_arrays(const py::object& V_in, const py::object& F_in) {
  const py::object asarray = py::module_::import("numpy").attr("asarray");
  const py::array V = asarray(V_in), F = asarray(F_in);
  if (V.ndim() != 2 || V.shape(1) != 3) throw Error("V", "expected an (N, 3) array of vertex positions");
  if (F.ndim() != 2 || F.shape(1) != 3) throw Error("F", "expected an (M, 3) array of vertex indices");
  if (V.dtype().kind() != 'f' && V.dtype().kind() != 'i' && V.dtype().kind() != 'u')
    throw Error("V", "expected numbers, not " + std::string(py::str(V.dtype())));
  if (F.dtype().kind() != 'i' && F.dtype().kind() != 'u')
    throw Error("F", "expected integer indices, not " + std::string(py::str(F.dtype())));
  const auto v = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(V);
  const auto f = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(F);
  Mesh mesh;
  const std::size_t nv = static_cast<std::size_t>(v.shape(0)), nf = static_cast<std::size_t>(f.shape(0));
  if (nv > 20'000'000 || nf > 20'000'000) throw Error("V", "more than 20 million vertices or faces");
  mesh.positions.resize(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    const double* p = v.data() + 3 * i;
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]) || std::abs(p[0]) > 1e30 ||
        std::abs(p[1]) > 1e30 || std::abs(p[2]) > 1e30)
      throw Error("V", "vertex " + std::to_string(i) + " is not finite");
    mesh.positions[i] = glm::vec3(p[0], p[1], p[2]);
  }
  mesh.triangles.resize(nf);
  for (std::size_t i = 0; i < nf; ++i)
    for (int k = 0; k < 3; ++k) {
      const long long index = f.data()[3 * i + k];
      if (index < 0 || static_cast<std::size_t>(index) >= nv)
        throw Error("F", "face " + std::to_string(i) + " has index " + std::to_string(index) +
                             ", out of range for " + std::to_string(nv) + " vertices");
      mesh.triangles[i][k] = static_cast<unsigned>(index);
    }
  if (nf == 0) throw Error("F", "no faces");
  py::gil_scoped_release release;
  return {std::make_shared<const MeshData>(topology_of(mesh, "Mesh(V, F)"), "Mesh(V, F)")};
}

PyMesh load(const std::filesystem::path& file) {
  const std::string path = file.string();
  py::gil_scoped_release release;
  return {load_mesh_data(path)};
}

/// The look of a call: the one given, or the default.
Look look_of(const PyLook* look) {
  return look ? look->look : default_look();
}

py::dict lines(const PyMesh& mesh, int width, int height, const PyLook* look, const ViewKeywords& view,
               std::optional<float> crease) {
  const ViewRequest request = view_request(width, height, view);
  const Look l = look_of(look);
  LineParams params;
  params.crease_degrees = crease.value_or(l.crease_degrees);
  if (!(params.crease_degrees >= 0.0f && params.crease_degrees <= 180.0f))
    throw Error::in_field("crease", "must be from 0 to 180 degrees");
  FeatureLines found;
  {
    py::gil_scoped_release release;
    const Camera cam = frame_view(request, mesh.data->frame_bounds());
    params.light = cam.eye_to_mesh(request.light.value_or(glm::normalize(l.light)));
    HierarchyScratch scratch;
    mesh.data->search().lines(cam.line_view(), params, found, scratch);
  }
  py::dict edges, counts;
  for (std::size_t k = 0; k < kLineKindCount; ++k) {
    const std::string name(line_kind_name(static_cast<LineKind>(k)));
    const auto& list = found.edges[k];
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

py::list strokes(const PyMesh& mesh, int width, int height, const PyLook* look, const ViewKeywords& view) {
  const ViewRequest request = view_request(width, height, view);
  const Look l = look_of(look);
  std::vector<Stroke> found;
  {
    py::gil_scoped_release release;
    const Camera cam = frame_view(request, mesh.data->frame_bounds());
    find_view_strokes(*mesh.data, cam, request.light.value_or(glm::normalize(l.light)), stroke_settings(l),
                      nullptr, SearchMethod::hierarchy, found);
  }
  py::list out;
  for (const Stroke& s : found) {
    py::array_t<float> points({s.points.size(), std::size_t(4)});
    std::memcpy(points.mutable_data(), s.points.data(), s.points.size() * sizeof(glm::vec4));
    py::dict d;
    d["kind"] = std::string(stroke_kind_name(s.kind));
    d["closed"] = s.closed;
    d["visible"] = s.visible;
    d["points"] = points;
    out.append(d);
  }
  return out;
}

}  // namespace

}  // namespace airbrush::python

PYBIND11_MODULE(_native, m) {
  using namespace airbrush;
  using namespace airbrush::python;
  m.doc() = "airbrush: air-brushed portrait rendering of meshes (native part; import airbrush)";
  translate_errors();

  py::class_<PyMesh>(m, "Mesh", R"(A triangle mesh as airbrush draws it: welded by exact position, degenerate
faces dropped, each component oriented consistently.)")
      .def(py::init(&mesh_from_arrays), py::arg("V"), py::arg("F"),
           "From an (N, 3) array of positions and an (M, 3) array of vertex indices, checked.")
      .def_static("load", &load, py::arg("path"),
                  "Loads a mesh file (OBJ, PLY, OFF, STL, glTF/GLB, optionally .gz) or builtin:NAME[:RES].")
      .def_property_readonly(
          "vertices",
          [](py::object self) {
            const PyMesh& m = self.cast<const PyMesh&>();
            return view_of(&m.data->topology().positions[0].x, m.data->topology().vertex_count(), 3, self);
          },
          "The (#V, 3) float32 positions (read-only, no copy).")
      .def_property_readonly(
          "faces",
          [](py::object self) {
            const PyMesh& m = self.cast<const PyMesh&>();
            return view_of(&m.data->topology().triangles[0].x, m.data->topology().face_count(), 3, self);
          },
          "The (#F, 3) uint32 vertex indices (read-only, no copy).")
      .def(
          "info",
          [](const PyMesh& m) {
            return json_to_python(
                mesh_info(m.data->topology(), m.data->name(), m.data->load_ms(), m.data->topology_ms()));
          },
          "The same keys and values as `airbrush info --json`.")
      .def("__repr__", [](const PyMesh& m) {
        return "<airbrush.Mesh " + m.data->name() + ": " + std::to_string(m.data->topology().vertex_count()) +
               " vertices, " + std::to_string(m.data->topology().face_count()) + " triangles>";
      });

  m.def(
      "lines",
      [](const PyMesh& mesh, int width, int height, const PyLook* look, std::optional<py::object> view_dir,
         std::optional<py::object> eye, std::optional<py::object> target, std::optional<py::object> up,
         bool ortho, std::optional<float> fov, std::optional<float> margin, std::optional<py::object> light,
         std::optional<float> crease) {
        return lines(mesh, width, height, look,
                     view_keywords(view_dir, eye, target, up, ortho, fov, margin, light), crease);
      },
      py::arg("mesh"), py::arg("width") = ViewRequest{}.width, py::arg("height") = ViewRequest{}.height,
      py::arg("look") = nullptr, py::kw_only(), py::arg("view_dir") = py::none(), py::arg("eye") = py::none(),
      py::arg("target") = py::none(), py::arg("up") = py::none(), py::arg("ortho") = false,
      py::arg("fov") = py::none(), py::arg("margin") = py::none(), py::arg("light") = py::none(),
      py::arg("crease") = py::none(),
      R"(The feature edges of the view render frames for the same keywords, as `airbrush lines --json --edges`:
{"edges": {kind: (N, 2) uint32 vertex indices}, "counts": {kind: N}}. crease: degrees (default: the look's).)");
  m.def(
      "strokes",
      [](const PyMesh& mesh, int width, int height, const PyLook* look, std::optional<py::object> view_dir,
         std::optional<py::object> eye, std::optional<py::object> target, std::optional<py::object> up,
         bool ortho, std::optional<float> fov, std::optional<float> margin, std::optional<py::object> light) {
        return strokes(mesh, width, height, look,
                       view_keywords(view_dir, eye, target, up, ortho, fov, margin, light));
      },
      py::arg("mesh"), py::arg("width") = ViewRequest{}.width, py::arg("height") = ViewRequest{}.height,
      py::arg("look") = nullptr, py::kw_only(), py::arg("view_dir") = py::none(), py::arg("eye") = py::none(),
      py::arg("target") = py::none(), py::arg("up") = py::none(), py::arg("ortho") = false,
      py::arg("fov") = py::none(), py::arg("margin") = py::none(), py::arg("light") = py::none(),
      R"(The visible strokes of the view the look draws, framed as render frames it: a list of {"kind",
"closed", "visible", "points": (N, 4) float32 (x, y, depth, warm)}.)");

  register_look(m);
  register_envmap(m);
  register_renderer(m);
}
