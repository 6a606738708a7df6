// airbrush.Renderer: headless renders (EGL) as NumPy arrays, through the same PortraitRenderer as `airbrush
// render` (portrait.h), so the same keywords give the CLI's picture. One GL context per Renderer; the mesh's
// GPU copy and the map are kept while consecutive calls share them.
#include <algorithm>
#include <limits>
#include <memory>
#include <mutex>

#include <pybind11/stl.h>

#include "airbrush/core/error.h"
#include "airbrush/image/color.h"
#include "airbrush/image/srgb8.h"
#include "airbrush/render/gl_context.h"
#include "airbrush/render/portrait.h"
#include "airbrush/shading/sphere_map.h"
#include "airbrush/vector/vector_file.h"
#include "bindings.h"
#include "fork_safety.h"
#include "keywords.h"

namespace airbrush::python {
namespace {

// What render() and export() take alike: the view, the parts, the matcap, lines, blur, background and the
// line method, read by the CLI's rules.
const std::vector<std::string> kCallKeywords = joined(
    joined(kViewKeywords, kPartKeywords), {"matcap", "color", "lines", "blur", "background", "line_method"});

struct Call {
  PortraitRequest request;
  std::optional<SphereMap> matcap;  ///< an array given as matcap=: an orthographic matcap, as is
  Look look;
  std::shared_ptr<const MeshData> drawn;
};

Call read_call(const PyMesh& mesh, const py::object& look_arg, const Keywords& k, int width, int height) {
  Call call;
  PortraitRequest& request = call.request;
  static_cast<ViewRequest&>(request) = view_request(width, height, k);
  request.lines = k.value<bool>("lines", true);
  request.blur = k.value<bool>("blur", true);
  if (const auto bg = k.get("background")) {
    if (!py::isinstance<py::str>(*bg))
      k.throw_type_error("background", *bg, "\"#rrggbb\" or \"transparent\"");
    const std::string text = bg->cast<std::string>();
    request.background =
        text == "transparent"
            ? std::nullopt
            : std::optional<glm::vec3>(parse_field(
                  "background", [&](const std::string& key) { return parse_hex_color(text, key); }));
  }
  if (const auto method = k.get("line_method")) {
    if (!py::isinstance<py::str>(*method)) k.throw_type_error("line_method", *method, "a string");
    request.method = parse_line_method(method->cast<std::string>(), "line_method");
  }
  if (const auto color = k.get("color")) {
    if (!py::isinstance<py::str>(*color))
      k.throw_type_error("color", *color, "\"#rrggbb\", \"monk-N\", \"vertex\" or \"texture\"");
    request.color = parse_field("color", [&](const std::string& key) {
      return parse_surface_color(color->cast<std::string>(), key);
    });
  }
  if (const auto matcap = k.get("matcap")) {
    if (const auto path = path_of(*matcap))
      request.matcap = *path;
    else if (!py::isinstance<py::array>(*matcap) && !py::isinstance<py::sequence>(*matcap))
      k.throw_type_error("matcap", *matcap, "a path, an (S, S, 3|4) array, or a diffuse and specular pair");
    else
      call.matcap = map_of_arrays(*matcap, "matcap", Parameterization::orthographic);
  }
  if (call.matcap && call.matcap->image.width != call.matcap->image.height)
    throw Error::in_field("matcap", "a matcap must be square");
  call.look = look_argument(look_arg);
  call.drawn = with_parts(mesh, part_filter(k));
  return call;
}

class PyRenderer {
 public:
  PyRenderer(int width, int height) : width_(width), height_(height) {
    ViewRequest size;
    size.width = width, size.height = height;
    checked(size);
    check_not_forked("Renderer()");
    note_gl_started();
    py::gil_scoped_release release;
    const std::lock_guard turn(software_gl_turns());  // whether it is software is known once it is made
    portrait_->gl().release_current();  // made current here; each call makes it current on its own thread
  }
  ~PyRenderer() {
    if (forked_after_gl()) {
      (void)portrait_.release();  // the parent's context (fork_safety.h)
      return;
    }
    std::unique_lock turn(software_gl_turns(), std::defer_lock);
    if (portrait_->gl().software()) turn.lock();
    portrait_.reset();  // its GL objects go in its context, made current here
  }

  py::array render(const PyMesh& mesh, const py::object& look_arg, const py::kwargs& kwargs) {
    check_not_forked("Renderer.render()");
    const Keywords k(kwargs, "render", joined(kCallKeywords, {"linear"}));
    Call call = read_call(mesh, look_arg, k, width_, height_);
    const bool linear = k.value<bool>("linear", false);
    Image image;
    std::optional<py::array_t<std::uint8_t>> srgb;
    std::uint8_t* px = nullptr;
    if (!linear) srgb.emplace(std::vector<py::ssize_t>{height_, width_, 4}), px = srgb->mutable_data();
    {
      py::gil_scoped_release release;
      std::lock_guard lock(mutex_);
      const ContextOnThisThread on_this_thread(portrait_->gl());
      if (call.matcap) finish_disk(*call.matcap);
      // sRGB: through a buffer kept between calls (fresh pages cost more than the work on some machines);
      // linear: a fresh one, handed to NumPy.
      portrait_->render_into(call.drawn, call.look, call.request, linear ? image : frame_,
                             call.matcap ? &*call.matcap : nullptr);
      if (px) pack_srgb8(frame_, px);  // as the PNG writer encodes
    }
    if (srgb) return std::move(*srgb);
    return array_of(std::move(image));  // the rendered pixels themselves
  }

  void export_drawing(const PyMesh& mesh, const py::object& path_arg, const py::object& look_arg,
                      const py::kwargs& kwargs) {
    check_not_forked("Renderer.export()");
    const Keywords k(kwargs, "export",
                     joined(kCallKeywords, {"vector_shading", "vector_strokes", "vector_hidden",
                                            "vector_merge", "vector_soften"}));
    const auto path = path_of(path_arg);
    if (!path) k.throw_type_error("path", path_arg, "a path");
    if (!is_vector_path(*path))
      throw Error::in_field("path", "expected an .svg or .pdf file (render() gives pictures), not " + *path);
    Call call = read_call(mesh, look_arg, k, width_, height_);
    if (call.request.method != LineMethod::strokes)
      throw Error::in_field("line_method", "an SVG or PDF drawing is made of strokes (use strokes)");
    const VectorOptions options = check_vector_request(
        {k.value<std::string>("vector_shading", ""), k.value<std::string>("vector_strokes", ""),
         k.value<bool>("vector_hidden", false), k.number("vector_merge"), k.number("vector_soften")});
    check_vector_file_options(options, *path);
    py::gil_scoped_release release;
    std::lock_guard lock(mutex_);
    const ContextOnThisThread on_this_thread(portrait_->gl());
    if (call.matcap) finish_disk(*call.matcap);
    write_vector_file(portrait_->render_vector(call.drawn, call.look, call.request, options,
                                               call.matcap ? &*call.matcap : nullptr),
                      *path);
  }

  std::string gl_description() {
    check_not_forked("Renderer.gl");
    py::gil_scoped_release release;  // before the lock: a render holding it takes the GIL back to return
    std::lock_guard lock(mutex_);
    const ContextOnThisThread on_this_thread(portrait_->gl());
    return portrait_->gl().description();
  }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_, height_;
  std::mutex mutex_;
  std::unique_ptr<PortraitRenderer> portrait_ = std::make_unique<PortraitRenderer>();
  Image frame_;  ///< the last sRGB call's linear frame, its memory reused
};

}  // namespace

void register_renderer(py::module_& m) {
  install_fork_handlers();
  py::class_<PyRenderer>(m, "Renderer",
                         R"(Headless renders of width x height (OpenGL through EGL, no display):
reusable across many frames and meshes.)")
      .def(py::init([](const py::handle& width, const py::handle& height) {
             // Whole numbers only (not bools): a one-line TypeError naming the argument, not pybind11's
             // signature listing; one too large for an int is out of range like any other (ValueError).
             const auto pixels = [](const char* name, const py::handle& v) {
               if (!py::isinstance<py::int_>(v) || py::isinstance<py::bool_>(v))
                 throw py::type_error(std::string("Renderer(): ") + name +
                                      ": expected a whole number of pixels, not " +
                                      std::string(py::str(py::type::handle_of(v).attr("__name__"))));
               long long n = std::numeric_limits<long long>::max();
               try {
                 n = v.cast<long long>();
               } catch (const py::cast_error&) {
               }
               return static_cast<int>(std::clamp<long long>(n, std::numeric_limits<int>::min(),
                                                             std::numeric_limits<int>::max()));
             };
             return std::make_unique<PyRenderer>(pixels("width", width), pixels("height", height));
           }),
           py::arg("width"), py::arg("height"))
      .def_property_readonly("width", &PyRenderer::width)
      .def_property_readonly("height", &PyRenderer::height)
      .def_property_readonly("gl", &PyRenderer::gl_description, "The OpenGL renderer and version in use.")
      .def(
          "export", &PyRenderer::export_drawing, py::arg("mesh"), py::arg("path"),
          py::arg("look") = py::none(),
          R"(Writes `mesh` drawn with `look` as an SVG or PDF drawing (by the path's extension), as `airbrush render
-o PATH` at this renderer's size with the options of the same names: render()'s keywords (but not linear), and
vector_shading ("embed", "none", "fills" or "tones[:N]"), vector_strokes ("outline" or "centerline"),
vector_hidden, vector_merge (pixels), vector_soften (pixels, SVG tones only). The file is written atomically; the GIL is released meanwhile.)")
      .def(
          "camera",
          [](const PyRenderer& r, const PyMesh& mesh, const py::object& look, const py::kwargs& kwargs) {
            return camera_of(mesh, r.width(), r.height(), look, kwargs, "camera");
          },
          py::arg("mesh"), py::arg("look") = py::none(),
          "airbrush.camera at this renderer's size: the view and projection its render(mesh, **view) uses.")
      .def("render", &PyRenderer::render, py::arg("mesh"), py::arg("look") = py::none(),
           R"(Renders `mesh` with `look` (a Look, a look file's path or a dict; default: the default look) as
`airbrush render` would with the options of the same names: an (H, W, 4) uint8 sRGB array, or float32 linear
with linear=True. Keywords: the view's (view_dir, eye, target, up, ortho, fov, margin, framing, light), parts
and hide, matcap (a path, as --matcap, or an (S, S, 3|4) array: an orthographic matcap), background
("#rrggbb" or "transparent"), line_method, lines, blur, linear. The GIL is released while it renders.)");
}

}  // namespace airbrush::python
