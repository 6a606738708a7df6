// airbrush.Mesh: a mesh (a figure of named parts) as airbrush draws it, from a file or from arrays.
#include <cmath>

#include <cstring>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "airbrush/core/error.h"
#include "airbrush/geometry/load_mesh.h"
#include "bindings.h"
#include "keywords.h"

namespace airbrush::python {
namespace {

// A read-only NumPy view of `data` (rows of `columns` values; columns 0: a flat array of `rows`), kept alive
// by `owner`.
template <class T>
py::array view_of(const T* data, std::size_t rows, std::size_t columns, py::handle owner) {
  py::array a =
      columns ? py::array(py::dtype::of<T>(), {rows, columns}, {columns * sizeof(T), sizeof(T)}, data, owner)
              : py::array(py::dtype::of<T>(), {rows}, {sizeof(T)}, data, owner);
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

// The paths `source` names: one path (str or os.PathLike) or a sequence of them.
std::vector<std::string> paths_of(const py::object& source) {
  const py::object fspath = py::module_::import("os").attr("fspath");
  if (py::isinstance<py::str>(source) || py::hasattr(source, "__fspath__")) return {py::str(fspath(source))};
  const auto wrong_type = [&] {
    return py::type_error("Mesh.load(): path: expected a path or a list of paths, not " +
                          std::string(py::str(py::type::handle_of(source).attr("__name__"))));
  };
  if (!py::isinstance<py::sequence>(source)) throw wrong_type();
  std::vector<std::string> out;
  try {
    for (const py::handle item : source.cast<py::sequence>()) out.push_back(py::str(fspath(item)));
  } catch (const py::error_already_set&) {
    throw wrong_type();
  }
  if (out.empty()) throw Error::in_field("path", "no mesh given");
  return out;
}

PyMesh load(const py::object& source, const py::kwargs& kwargs) {
  const Keywords k(kwargs, "Mesh.load", {"parts", "hide", "keep_orientation"});
  const std::vector<std::string> paths = paths_of(source);
  const PartFilter filter = part_filter(k);
  const bool keep = k.value<bool>("keep_orientation", false);
  py::gil_scoped_release release;
  return {load_mesh_data(paths, filter, {keep})};
}

py::list parts_of(const PyMesh& m) {
  py::list out;
  for (const MeshPart& p : m.data->topology().parts) {
    py::dict d;
    d["name"] = p.name;
    d["material"] = p.material;
    d["first_face"] = p.first_face;
    d["face_count"] = p.face_count;
    out.append(d);
  }
  return out;
}

// A read-only (N, 3) NumPy view of a topology array of 3-vectors, kept alive by the mesh object.
template <class Vec3>
py::cpp_function topology_view(const std::vector<Vec3> MeshTopology::*array) {
  return py::cpp_function([array](py::object self) {
    const std::vector<Vec3>& a = self.cast<const PyMesh&>().data->topology().*array;
    return view_of(&a[0].x, a.size(), 3, self);
  });
}

// A read-only (N,) NumPy view of a topology array of indices, kept alive by the mesh object.
py::cpp_function index_view(const std::vector<std::uint32_t> MeshTopology::*array) {
  return py::cpp_function([array](py::object self) {
    const std::vector<std::uint32_t>& a = self.cast<const PyMesh&>().data->topology().*array;
    return view_of(a.data(), a.size(), 0, self);
  });
}

// A mesh pickled: its name, the arrays as airbrush keeps them (welded, oriented, in its order), its parts and
// the source maps, so that multiprocessing can send it and input_face_index survives the trip.
py::tuple mesh_state(const PyMesh& m) {
  const MeshTopology& t = m.data->topology();
  py::list parts;
  for (const MeshPart& p : t.parts)
    parts.append(py::make_tuple(p.name, p.material, p.first_face, p.face_count));
  const auto copy = [](const auto& v, std::size_t columns, auto element) {
    using T = decltype(element);
    py::array_t<T> a(columns ? std::vector<py::ssize_t>{py::ssize_t(v.size()), py::ssize_t(columns)}
                             : std::vector<py::ssize_t>{py::ssize_t(v.size())});
    if (!v.empty()) std::memcpy(a.mutable_data(), v.data(), v.size() * sizeof(v[0]));
    return a;
  };
  return py::make_tuple(m.data->name(), copy(t.positions, 3, 0.0f), copy(t.triangles, 3, std::uint32_t{}),
                        parts, copy(t.source_face, 0, std::uint32_t{}),
                        copy(t.source_vertex, 0, std::uint32_t{}));
}

PyMesh mesh_from_state(const py::tuple& state) {
  if (state.size() != 6) throw Error("pickled mesh", "not a pickled airbrush.Mesh");
  const std::string name = state[0].cast<std::string>();
  const auto positions = state[1].cast<py::array_t<float, py::array::c_style | py::array::forcecast>>();
  const auto triangles =
      state[2].cast<py::array_t<std::uint32_t, py::array::c_style | py::array::forcecast>>();
  Mesh mesh;
  mesh.source = name;
  mesh.positions.resize(static_cast<std::size_t>(positions.size() / 3));
  std::memcpy(mesh.positions.data(), positions.data(), mesh.positions.size() * sizeof(glm::vec3));
  mesh.triangles.resize(static_cast<std::size_t>(triangles.size() / 3));
  std::memcpy(mesh.triangles.data(), triangles.data(), mesh.triangles.size() * sizeof(glm::uvec3));
  for (const py::handle p : state[3].cast<py::list>()) {
    const auto part = p.cast<std::tuple<std::string, std::string, std::uint32_t, std::uint32_t>>();
    mesh.parts.push_back({std::get<0>(part), std::get<1>(part), std::get<2>(part), std::get<3>(part)});
  }
  TopologyOptions keep;
  keep.keep_orientation = true;  // already oriented: as it was
  LoadedMesh loaded = topology_of(mesh, name, keep);
  MeshTopology& t = loaded.topology;
  // Built again from what it was built into, the topology is the same; the source maps come with it.
  if (t.positions != mesh.positions || t.triangles != mesh.triangles)
    throw Error(name, "the pickled mesh does not rebuild as it was (pickled by another airbrush version?)",
                Error::Kind::internal);
  t.source_face = state[4].cast<std::vector<std::uint32_t>>();
  t.source_vertex = state[5].cast<std::vector<std::uint32_t>>();
  return {std::make_shared<const MeshData>(std::move(loaded), name)};
}

}  // namespace

std::shared_ptr<const MeshData> with_parts(const PyMesh& mesh, const PartFilter& filter) {
  if (filter.empty()) return mesh.data;
  return mesh.data->with_parts(kept_parts(mesh.data->topology().parts, filter));
}

void register_mesh(py::module_& m) {
  py::class_<PyMesh>(m, "Mesh",
                     R"(A triangle mesh as airbrush draws it: a figure of named parts, each welded by
exact position, degenerate faces dropped, each component oriented consistently.)")
      .def(
          py::init([](const py::object& V, const py::object& F, const py::object& vertices,
                      const py::object& faces) {
            // V and F as libigl and this module's docs name them, or vertices= and faces= as trimesh does.
            const auto pick = [](const py::object& short_name, const py::object& long_name, const char* a,
                                 const char* b) {
              if (!short_name.is_none() && !long_name.is_none())
                throw py::type_error(std::string("Mesh(): give ") + a + " or " + b + ", not both");
              if (short_name.is_none() && long_name.is_none())
                throw py::type_error(std::string("Mesh(): missing the argument '") + a + "' (or " + b + "=)");
              return short_name.is_none() ? long_name : short_name;
            };
            return mesh_from_arrays(pick(V, vertices, "V", "vertices"), pick(F, faces, "F", "faces"));
          }),
          py::arg("V") = py::none(), py::arg("F") = py::none(), py::kw_only(),
          py::arg("vertices") = py::none(), py::arg("faces") = py::none(),
          "From an (N, 3) array of positions and an (M, 3) array of vertex indices, checked: Mesh(V, F) or "
          "Mesh(vertices=V, faces=F).")
      .def_static(
          "load", &load, py::arg("path"),
          R"(Loads a mesh file (OBJ, PLY, OFF, STL, glTF/GLB, optionally .gz) or builtin:NAME[:RES], or a
list of them as one figure (each file's parts under its name). Keywords: parts, hide (shell globs on a part's
name or material, as a string "a,b" or a list: keep only these, drop these), keep_orientation.)")
      .def_property_readonly("parts", &parts_of,
                             R"(The parts in order: [{"name", "material", "first_face", "face_count"}], each
a run of faces.)")
      .def_property_readonly("vertices", topology_view(&MeshTopology::positions),
                             "The (#V, 3) float32 positions (read-only, no copy).")
      .def_property_readonly("faces", topology_view(&MeshTopology::triangles),
                             "The (#F, 3) uint32 vertex indices (read-only, no copy).")
      .def_property_readonly(
          "input_face_index", index_view(&MeshTopology::source_face),
          R"((#F,) uint32: for each face of `faces`, its row in the F given to Mesh(V, F), or its
index among the loaded file's triangles (polygons fan-triangulated, faces grouped by part), so per-face data of
the caller's joins the reordered mesh: data[mesh.input_face_index].)")
      .def_property_readonly("input_vertex_index", index_view(&MeshTopology::source_vertex),
                             R"((#V,) uint32: for each vertex of `vertices`, a row of V (the first) at its
position, or the loaded file's vertex: data[mesh.input_vertex_index].)")
      .def(
          "info",
          [](const PyMesh& m) {
            return json_to_python(
                mesh_info(m.data->topology(), m.data->name(), m.data->load_ms(), m.data->topology_ms()));
          },
          "The same keys and values as `airbrush info --json`.")
      .def(py::pickle(&mesh_state, &mesh_from_state))
      .def("__repr__", [](const py::object& self) {
        // A Mesh whose constructor raised is still an object Python may show (pytest does, in a traceback):
        // its C++ value was never made, so it is not read.
        auto* instance = reinterpret_cast<py::detail::instance*>(self.ptr());
        if (!instance->get_value_and_holder(py::detail::get_type_info(typeid(PyMesh))).holder_constructed())
          return std::string("<airbrush.Mesh, not made>");
        const PyMesh& m = self.cast<const PyMesh&>();
        return "<airbrush.Mesh " + m.data->name() + ": " + std::to_string(m.data->topology().vertex_count()) +
               " vertices, " + std::to_string(m.data->topology().face_count()) + " triangles, " +
               std::to_string(m.data->topology().parts.size()) + " parts>";
      });
}

}  // namespace airbrush::python
