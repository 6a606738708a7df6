// airbrush.envmap: the three ways to make a lit-sphere shading model, and conversion between
// parameterizations, as the CLI's `airbrush envmap` subcommands; maps are (H, W, 4) float32 in linear light.
#include <cmath>
#include <filesystem>

#include <pybind11/stl.h>
#include <glm/geometric.hpp>

#include "airbrush/core/error.h"
#include "airbrush/image/color.h"
#include "airbrush/image/image_io.h"
#include "airbrush/shading/key_light.h"
#include "airbrush/shading/lit_sphere.h"
#include "airbrush/shading/map_color.h"
#include "airbrush/shading/map_file.h"
#include "airbrush/shading/palette.h"
#include "airbrush/shading/palette_request.h"
#include "airbrush/shading/post.h"
#include "airbrush/shading/regions_builder.h"
#include "bindings.h"

namespace airbrush::python {
namespace {

struct PostKeywords {
  std::optional<py::object> light;
  std::string rim = "none";
  float blur = 0.0f, rotate = 0.0f;
  std::optional<std::string> recolor;
};

glm::vec3 light_of(const PostKeywords& k) {
  if (!k.light) return glm::normalize(kDefaultKeyLight);
  const glm::vec3 l = vec3_of(*k.light, "light");
  if (glm::length(l) == 0.0f) throw Error("light", "must not be zero");
  return glm::normalize(l);
}

// The map after the post-processing the keywords ask for, as an array; the GIL released meanwhile.
py::array_t<float> finish(SphereMap map, const PostKeywords& k) {
  PostParams post;
  if (k.recolor) post.recolor = recolor_target(*k.recolor, "recolor");
  if (!std::isfinite(k.blur)) throw Error::in_field("blur", "expected a finite number");
  if (!(k.blur >= 0.0f && k.blur <= 45.0f)) throw Error("blur", "must be 0..45 degrees");
  post.blur_degrees = k.blur;
  if (!std::isfinite(k.rotate)) throw Error::in_field("rotate", "expected a finite number");
  post.rotate_degrees = k.rotate;
  if (k.rim != "none") post.rim = rim_preset(k.rim, "rim");
  const glm::vec3 light = light_of(k);
  {
    py::gil_scoped_release release;
    apply_post(map, post, light);
  }
  return arrays_of_map(std::move(map));
}

// A map given as a path (its layers read as `airbrush envmap convert` reads them) or as arrays.
SphereMap map_or_path(const py::object& source, Parameterization p, bool rgbk) {
  if (const auto path = path_of(source)) return read_map(*path, p, rgbk);
  const bool arraylike = py::isinstance<py::sequence>(source) || py::isinstance<py::array>(source);
  if (!arraylike)
    throw py::type_error("map: expected a path, an (S, S, 3|4) array or a diffuse and specular pair, not " +
                         type_name(source));
  return map_of_arrays(source, "map", p);
}

int checked_size(int size) {
  if (size < 8 || size > 8192) throw Error("size", "must be 8..8192 pixels");
  return size;
}

// `function` and `where` name the call and the argument in a TypeError ("sphere", "image").
Image image_or_path(const py::object& source, const char* function, const std::string& where) {
  if (const auto path = path_of(source)) return read_image(*path);
  const bool arraylike = py::isinstance<py::sequence>(source) || py::isinstance<py::array>(source);
  const py::array array = arraylike ? py::array::ensure(source) : py::array();
  if (!arraylike || !array)  // ensure() gives a null handle for what NumPy cannot read
    throw py::type_error(std::string(function) + "(): " + where +
                         ": expected a path or an (H, W, 3|4) array, not " + type_name(source));
  return image_of(array, where);
}

PostKeywords post_keywords(std::optional<py::object> light, const std::string& rim, float blur, float rotate,
                           std::optional<std::string> recolor) {
  return {std::move(light), rim, blur, rotate, std::move(recolor)};
}

// envmap.palette, .sphere, .regions and .convert: each as its `airbrush envmap` subcommand.
void def_palette(py::module_& m) {
  m.def(
      "palette",
      [](std::optional<std::string> cool, std::optional<std::string> mid, std::optional<std::string> warm,
         std::optional<std::vector<std::pair<std::string, float>>> stops, std::optional<std::string> preset,
         std::optional<std::string> highlight, std::optional<float> shininess, int size,
         const std::string& param, std::optional<py::object> light, const std::string& rim, float blur,
         float rotate, std::optional<std::string> recolor, const std::string& layers) {
        if (layers != "one" && layers != "two") throw Error("layers", "expected \"one\" or \"two\"");
        PaletteRequest r{cool, mid, warm, std::nullopt, preset, highlight, shininess};
        if (stops) {
          r.stops.emplace();
          for (const auto& [hex, t] : *stops)
            r.stops->push_back(
                {parse_field("stops", [&](const std::string& key) { return parse_hex_color(hex, key); }), t});
        }
        const PaletteParams p = palette_of(r);
        const PostKeywords k = post_keywords(light, rim, blur, rotate, recolor);
        const glm::vec3 key = light_of(k);
        SphereMap map = [&] {
          const Parameterization pm = parse_parameterization(param, "param");
          const int s = checked_size(size);
          py::gil_scoped_release release;
          return from_palette(p, key, s, pm, "palette",
                              layers == "two" ? MapLayers::diffuse_specular : MapLayers::one);
        }();
        return finish(std::move(map), k);
      },
      py::kw_only(), py::arg("cool") = py::none(), py::arg("mid") = py::none(), py::arg("warm") = py::none(),
      py::arg("stops") = py::none(), py::arg("preset") = py::none(), py::arg("highlight") = py::none(),
      py::arg("shininess") = py::none(), py::arg("size") = 512, py::arg("param") = "orthographic",
      py::arg("light") = py::none(), py::arg("rim") = "none", py::arg("blur") = 0.0f,
      py::arg("rotate") = 0.0f, py::arg("recolor") = py::none(), py::arg("layers") = "one",
      R"(A multi-color Gooch cool-to-warm map, as `airbrush envmap palette`: cool/mid/warm (#rrggbb), stops
[(hex, t), ...], or preset "monk-1".."monk-10"; then highlight, light (eye space), rim none|soft|strong, blur
(degrees on the sphere), rotate (degrees), recolor (#rrggbb or monk-N). layers="two" makes the highlight a
layer of its own: a (2, S, S, 4) array, diffuse and specular (as --two-layer).)");
}

void def_sphere(py::module_& m) {
  m.def(
      "sphere",
      [](const py::object& image, std::optional<std::tuple<float, float, float>> circle, int size,
         const std::string& param, std::optional<py::object> light, const std::string& rim, float blur,
         float rotate, std::optional<std::string> recolor, std::optional<py::object> specular) {
        PaintedLayers painting;
        if (const auto path = path_of(image))
          painting = read_painting(*path);
        else
          painting.images.push_back(image_or_path(image, "sphere", "image"));
        if (specular) {
          if (painting.layers != MapLayers::one)
            throw Error("specular", "the painting has layers of its own");
          painting.images.push_back(image_or_path(*specular, "sphere", "specular"));
          if (painting.images[1].width != painting.images[0].width ||
              painting.images[1].height != painting.images[0].height)
            throw Error("specular", "must have the painting's size");
          painting.layers = MapLayers::diffuse_specular;
        }
        std::optional<Circle> disk;
        if (circle) disk = Circle{std::get<0>(*circle), std::get<1>(*circle), std::get<2>(*circle)};
        const Parameterization pm = parse_parameterization(param, "param");
        const int s = checked_size(size);
        SphereMap map = [&] {
          py::gil_scoped_release release;
          return from_painted_layers(painting, disk, s, pm, "image");
        }();
        return finish(std::move(map), post_keywords(light, rim, blur, rotate, recolor));
      },
      py::arg("image"), py::arg("circle") = py::none(), py::kw_only(), py::arg("size") = 512,
      py::arg("param") = "orthographic", py::arg("light") = py::none(), py::arg("rim") = "none",
      py::arg("blur") = 0.0f, py::arg("rotate") = 0.0f, py::arg("recolor") = py::none(),
      py::arg("specular") = py::none(),
      R"(A map from a painted or scanned lit sphere (a path, or an (H, W, 3|4) array: float linear or uint8
sRGB), as `airbrush envmap sphere`; circle (cx, cy, r) in pixels, found automatically when None. A second
painting as specular=, or a multilayer EXR path, makes a two-layer map, a (2, S, S, 4) array.)");
}

void def_regions(py::module_& m) {
  m.def(
      "regions",
      [](const py::object& spec, std::optional<int> size, std::optional<std::string> param) {
        RegionsSpec s;
        if (py::isinstance<py::dict>(spec))
          s = parse_regions_spec(json_from_python(spec, "spec"), "spec",
                                 std::filesystem::current_path().string());
        else if (const auto path = path_of(spec))
          s = load_regions_spec(*path);
        else
          throw py::type_error("regions(): spec: expected a path or a dict, not " + type_name(spec));
        const Image art = read_image(s.art_path);
        const int n = size ? checked_size(*size) : s.size;
        const Parameterization pm = param ? parse_parameterization(*param, "param") : s.parameterization;
        SphereMap map = [&] {
          py::gil_scoped_release release;
          SphereMap out = from_regions(art, s.regions, n, pm);
          if (!s.specular_art_path.empty())
            out.extra_layers.push_back(from_regions(read_image(s.specular_art_path), s.regions, n, pm).image);
          return out;
        }();
        return arrays_of_map(std::move(map));
      },
      py::arg("spec"), py::kw_only(), py::arg("size") = py::none(), py::arg("param") = py::none(),
      R"(A map from triangles of an artwork placed on the sphere: a regions spec file or dict (see
docs/SHADING.md), as `airbrush envmap regions`.)");
}

void def_convert(py::module_& m) {
  m.def(
      "convert",
      [](const py::object& source, const std::string& to, const std::string& from, bool rgbk) {
        const Parameterization from_p = parse_parameterization(from, "from_");
        SphereMap map = map_or_path(source, from_p, rgbk);
        if (map.image.width != map.image.height)
          throw Error("map", "a map must be square, this is " + std::to_string(map.image.width) + "x" +
                                 std::to_string(map.image.height));
        const Parameterization target = parse_parameterization(to, "to");
        SphereMap out = [&] {
          py::gil_scoped_release release;
          if (target == from_p) return map;
          finish_disk(map);
          return resample(map, target, map.size());
        }();
        return arrays_of_map(std::move(out));
      },
      py::arg("map"), py::arg("to"), py::kw_only(), py::arg("from_") = "orthographic",
      py::arg("rgbk") = false,
      "A map converted between parameterizations (orthographic, equal-angle, equal-area), as `airbrush "
      "envmap convert`; its layers kept (a multilayer EXR path or a (2, S, S, 4) array or pair: diffuse and "
      "specular; rgbk=True: the path names one of Polyscope's NAME_r/_g/_b/_k images).");
}

void def_layers(py::module_& m) {
  m.def(
      "color",
      [](const py::object& source, const std::string& color) {
        const SurfaceColor c =
            parse_field("color", [&](const std::string& key) { return parse_surface_color(color, key); });
        if (c.per_pixel()) throw Error("color", "a map takes a color, not the mesh's own (" + color + ")");
        SphereMap map = map_or_path(source, Parameterization::orthographic, false);
        SphereMap out = [&] {
          py::gil_scoped_release release;
          return colored_map(map, c);
        }();
        return arrays_of_map(std::move(out));
      },
      py::arg("map"), py::arg("color"),
      "The map with a color applied, one layer, as `airbrush envmap convert --color`: diffuse * color + "
      "specular for a two-layer map, the RGBK mix, or a one-layer map moved to the color in OKLab.");
  m.def(
      "write",
      [](const py::object& source, const py::object& path) {
        const auto file = path_of(path);
        if (!file)
          throw py::type_error("write(): path: expected a str or os.PathLike, not " + type_name(path));
        write_map(map_or_path(source, Parameterization::orthographic, false), *file);
      },
      py::arg("map"), py::arg("path"),
      "Writes a map: one layer as .png or .exr; diffuse and specular as a multilayer .exr (Blender's "
      "two-layer "
      "matcap).");
}

}  // namespace

void register_envmap(py::module_& root) {
  py::module_ m =
      root.def_submodule("envmap", "Lit-sphere (matcap) shading models, (H, W, 4) float32 linear");
  def_palette(m);
  def_sphere(m);
  def_regions(m);
  def_convert(m);
  def_layers(m);
}

}  // namespace airbrush::python
