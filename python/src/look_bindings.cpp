// airbrush.Look: a look (everything but the mesh and the camera), its fields as attributes, read and
// written through the look's own JSON, so every value is checked as a look file's would be.
#include <filesystem>

#include <pybind11/stl/filesystem.h>

#include "airbrush/core/error.h"
#include "airbrush/core/json_object.h"
#include "bindings.h"

namespace airbrush::python {
namespace {

Look look_from(const py::handle& dict, const std::string& where) {
  return parse_look(json_from_python(dict, where), where, std::filesystem::current_path().string());
}

}  // namespace

Look look_argument(const py::handle& look) {
  if (look.is_none()) return default_look();
  if (py::isinstance<PyLook>(look)) return look.cast<const PyLook&>().look;
  if (const auto path = path_of(look)) return load_look(*path);
  if (py::isinstance<py::dict>(look)) return look_from(look, "look");
  throw py::type_error("look: expected a Look, a path to a look file or a dict, not " + type_name(look));
}

void register_look(py::module_& m) {
  py::class_<PyLook>(m, "Look", R"(A look: the shading source and its map, the key light, line styles and
strokes, blur and background. Fields read and write as attributes (look.blur_pixels = 1.2); nested ones
(lines, shading, parts, light) as live dicts and lists: look.lines["ridge"]["width"] = 5 changes the look.
Every value is checked as in a look file.
`version` reads only: a look is always the current version.)")
      .def_static(
          "default", [] { return PyLook{default_look()}; }, "The default look (airbrush look --default).")
      .def_static(
          "load", [](const std::filesystem::path& path) { return PyLook{load_look(path.string())}; },
          py::arg("path"), "Reads a look file (JSON, versions 1 to 3).")
      .def_static(
          "from_dict", [](const py::dict& d) { return PyLook{look_from(d, "look")}; }, py::arg("d"),
          "A look from a dict of a look file's keys.")
      .def(
          "save",
          [](const PyLook& l, const std::filesystem::path& path) { save_look(l.look, path.string()); },
          py::arg("path"), "Writes the look file, atomically.")
      .def(
          "to_dict", [](const PyLook& l) { return json_to_python(to_json(l.look)); },
          "The look as a dict, as its file has it.")
      .def(
          "__getattr__",
          [](const PyLook& l, const std::string& name) -> py::object {
            const nlohmann::json j = to_json(l.look);
            if (!j.contains(name)) throw py::attribute_error("Look has no field '" + name + "'");
            return json_to_python(j[name]);
          },
          py::arg("name"))
      .def(
          "__setattr__",
          [](PyLook& l, const std::string& name, const py::object& value) {
            nlohmann::json j = to_json(l.look);
            if (name == "version")
              throw py::attribute_error("Look.version is read-only: a look is always the current version (" +
                                        j["version"].dump() + "); older files are read with their meaning");
            if (!j.contains(name)) throw py::attribute_error("Look has no field '" + name + "'");
            j[name] = json_from_python(value, "look." + name);
            l.look = parse_look(j, "look", std::filesystem::current_path().string());
          },
          py::arg("name"), py::arg("value"))
      .def("__dir__",
           [](const PyLook& l) {
             py::list names;
             // The JSON held while its keys are read (a range over a temporary's items() reads freed memory).
             const nlohmann::json j = to_json(l.look);
             for (const auto& [key, value] : j.items()) names.append(key);
             for (const char* method : {"save", "to_dict", "load", "default", "from_dict"})
               names.append(method);
             return names;
           })
      .def("__eq__", [](const PyLook& a, const PyLook& b) { return to_json(a.look) == to_json(b.look); })
      // Pickled as its look file's text, so multiprocessing can send it and copy.deepcopy copies it.
      .def(py::pickle([](const PyLook& l) { return look_text(l.look); },
                      [](const std::string& text) {
                        return PyLook{parse_look(parse_json_text(text, "pickled look"), "look", "")};
                      }))
      .def("__repr__", [](const PyLook& l) {
        const nlohmann::json j = to_json(l.look);
        return "<airbrush.Look version " + j["version"].dump() + ", shading " +
               j["shading"]["source"].dump() + ">";
      });
}

}  // namespace airbrush::python
