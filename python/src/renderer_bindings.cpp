// airbrush.Renderer: headless renders (EGL) as NumPy arrays, through the same PortraitRenderer as `airbrush
// render` (portrait.h), so the same keywords give the CLI's picture. One GL context per Renderer; the mesh's
// GPU copy and the map are kept while consecutive calls share them.
#include <mutex>

#include <pybind11/stl.h>

#include "airbrush/core/error.h"
#include "airbrush/image/srgb8.h"
#include "airbrush/render/portrait.h"
#include "airbrush/shading/sphere_map.h"
#include "bindings.h"

namespace airbrush::python {
namespace {

class PyRenderer {
 public:
  PyRenderer(int width, int height) : width_(width), height_(height) {
    portrait_request(width, height, {});  // checks the size
    py::gil_scoped_release release;
    portrait_.gl();
  }

  py::array render(const PyMesh& mesh, const PyLook* look, const ViewKeywords& view,
                   std::optional<py::object> matcap, bool lines, bool blur, bool linear) {
    PortraitRequest request = portrait_request(width_, height_, view);
    request.lines = lines;
    request.blur = blur;
    std::optional<SphereMap> matcap_map;  // an array: an orthographic matcap, as is
    if (matcap && (py::isinstance<py::str>(*matcap) || py::hasattr(*matcap, "__fspath__")))
      request.matcap = py::str(py::module_::import("os").attr("fspath")(*matcap));
    else if (matcap)
      matcap_map = SphereMap{image_of(matcap->cast<py::array>(), "matcap"), Parameterization::orthographic};
    if (matcap_map && matcap_map->image.width != matcap_map->image.height)
      throw Error("matcap", "a matcap must be square");
    const Look base = look ? look->look : default_look();
    Image image;
    std::optional<py::array_t<std::uint8_t>> srgb;
    std::uint8_t* px = nullptr;
    if (!linear) srgb.emplace(std::vector<py::ssize_t>{height_, width_, 4}), px = srgb->mutable_data();
    {
      py::gil_scoped_release release;
      std::lock_guard lock(mutex_);
      if (matcap_map) finish_disk(*matcap_map);
      // sRGB: through a buffer kept between calls (fresh pages cost more than the work on some machines);
      // linear: a fresh one, handed to NumPy.
      portrait_.render_into(mesh.data, base, request, linear ? image : frame_,
                            matcap_map ? &*matcap_map : nullptr);
      if (px) pack_srgb8(frame_, px);  // as the PNG writer encodes
    }
    if (srgb) return std::move(*srgb);
    return array_of(std::move(image));  // the rendered pixels themselves
  }

  std::string gl_description() { return portrait_.gl().description(); }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_, height_;
  std::mutex mutex_;
  PortraitRenderer portrait_;
  Image frame_;  ///< the last sRGB call's linear frame, its memory reused
};

}  // namespace

void register_renderer(py::module_& m) {
  py::class_<PyRenderer>(m, "Renderer",
                         R"(Headless renders of width x height (OpenGL through EGL, no display):
reusable across many frames and meshes.)")
      .def(py::init<int, int>(), py::arg("width"), py::arg("height"))
      .def_property_readonly("width", &PyRenderer::width)
      .def_property_readonly("height", &PyRenderer::height)
      .def_property_readonly("gl", &PyRenderer::gl_description, "The OpenGL renderer and version in use.")
      .def(
          "render",
          [](PyRenderer& r, const PyMesh& mesh, const PyLook* look, std::optional<py::object> view_dir,
             std::optional<py::object> eye, std::optional<py::object> target, std::optional<py::object> up,
             bool ortho, std::optional<float> fov, std::optional<float> margin,
             std::optional<py::object> light, std::optional<py::object> matcap, bool lines, bool blur,
             bool linear) {
            return r.render(mesh, look, view_keywords(view_dir, eye, target, up, ortho, fov, margin, light),
                            matcap, lines, blur, linear);
          },
          py::arg("mesh"), py::arg("look") = nullptr, py::kw_only(), py::arg("view_dir") = py::none(),
          py::arg("eye") = py::none(), py::arg("target") = py::none(), py::arg("up") = py::none(),
          py::arg("ortho") = false, py::arg("fov") = py::none(), py::arg("margin") = py::none(),
          py::arg("light") = py::none(), py::arg("matcap") = py::none(), py::arg("lines") = true,
          py::arg("blur") = true, py::arg("linear") = false,
          R"(Renders `mesh` with `look` (default: the default look) as `airbrush render` would with the options
of the same names: an (H, W, 4) uint8 sRGB array, or float32 linear with linear=True. matcap: a path, as
--matcap, or an (S, S, 3|4) array (an orthographic matcap). The GIL is released while it renders.)");
}

}  // namespace airbrush::python
