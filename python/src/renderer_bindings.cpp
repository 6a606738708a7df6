// airbrush.Renderer: headless renders (EGL) as NumPy arrays, through the same request rule as `airbrush
// render` (portrait.h), so the same keywords give the CLI's picture. One GL context per Renderer; the mesh's
// GPU copy and the map are kept while consecutive calls share them.
#include <mutex>

#include <pybind11/stl.h>

#include "airbrush/core/error.h"
#include "airbrush/core/parallel.h"
#include "airbrush/image/color.h"
#include "airbrush/look/look_map.h"
#include "airbrush/render/gl_context.h"
#include "airbrush/render/renderer.h"
#include "airbrush/shading/sphere_map.h"
#include "bindings.h"

namespace airbrush::python {
namespace {

class PyRenderer {
 public:
  PyRenderer(int width, int height) : width_(width), height_(height) {
    portrait_request(width, height, {});  // checks the size
    py::gil_scoped_release release;
    gl_ = HeadlessGl::create();
  }
  ~PyRenderer() {
    std::lock_guard lock(mutex_);
    if (gl_) gl_->make_current();
    renderer_.reset();  // in its context
  }

  py::array render(const PyMesh& mesh, const PyLook* look, const ViewKeywords& view,
                   std::optional<py::object> matcap, bool lines, bool blur, bool linear) {
    PortraitRequest request = portrait_request(width_, height_, view);
    request.lines = lines;
    request.blur = blur;
    std::optional<Image> matcap_image;
    if (matcap && (py::isinstance<py::str>(*matcap) || py::hasattr(*matcap, "__fspath__")))
      request.matcap = py::str(py::module_::import("os").attr("fspath")(*matcap));
    else if (matcap)
      matcap_image = image_of(matcap->cast<py::array>(), "matcap");
    const Look base = look ? look->look : default_look();
    const Look drawn = requested_look(base, request);
    // The map is built again only when what it is made from changed.
    std::string map_key = to_json(drawn).dump() + "\n" + request.matcap;
    if (request.light)
      map_key += "\n" + std::to_string(request.light->x) + "," + std::to_string(request.light->y) + "," +
                 std::to_string(request.light->z);
    if (matcap_image) map_key.clear();
    Image image;
    std::optional<py::array_t<std::uint8_t>> srgb;
    std::uint8_t* px = nullptr;
    if (!linear) srgb.emplace(std::vector<py::ssize_t>{height_, width_, 4}), px = srgb->mutable_data();
    {
      py::gil_scoped_release release;
      std::lock_guard lock(mutex_);
      gl_->make_current();
      if (!renderer_ || mesh.topology != mesh_) {
        renderer_.reset();
        renderer_ = std::make_unique<Renderer>(mesh.topology);
        mesh_ = mesh.topology;
        map_key_.clear();
      }
      if (matcap_image) {
        SphereMap map{std::move(*matcap_image), Parameterization::orthographic};
        if (map.image.width != map.image.height) throw Error("matcap", "a matcap must be square");
        finish_disk(map);
        renderer_->set_map(map);
        map_key_.clear();
      } else if (map_key != map_key_) {
        renderer_->set_map(build_map(drawn, request.light));
        map_key_ = map_key;
      }
      renderer_->set_look(drawn);
      // sRGB: through a buffer kept between calls (fresh pages cost more than the work on some machines);
      // linear: a fresh one, handed to NumPy.
      renderer_->render_into(portrait_frame(request, renderer_->bounds(), base), linear ? image : frame_);
      if (px)
        parallel_for_ranges(
            std::size_t(0), frame_.pixels.size(), 1 << 16, [&](std::size_t lo, std::size_t hi) {
              for (std::size_t i = lo; i < hi; ++i) {  // as the PNG writer encodes
                const glm::vec4& c = frame_.pixels[i];
                for (int k = 0; k < 3; ++k) px[4 * i + k] = linear_to_srgb8(c[k]);
                px[4 * i + 3] = static_cast<std::uint8_t>(std::lround(std::clamp(c.w, 0.0f, 1.0f) * 255.0f));
              }
            });
    }
    if (srgb) return std::move(*srgb);
    return array_of(std::move(image));  // the rendered pixels themselves
  }

  std::string gl_description() const { return gl_->description(); }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_, height_;
  std::mutex mutex_;
  std::unique_ptr<HeadlessGl> gl_;
  std::shared_ptr<const MeshTopology> mesh_;
  std::unique_ptr<Renderer> renderer_;
  std::string map_key_;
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
            ViewKeywords v;
            v.view_dir = view_dir, v.eye = eye, v.target = target, v.up = up, v.light = light;
            v.ortho = ortho;
            if (fov) v.fov = *fov;
            v.margin = margin;
            return r.render(mesh, look, v, matcap, lines, blur, linear);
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
