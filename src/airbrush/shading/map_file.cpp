#include "airbrush/shading/map_file.h"

#include <cctype>
#include <filesystem>

#include "airbrush/core/error.h"
#include "airbrush/image/exr_layers.h"
#include "airbrush/image/image_io.h"

namespace airbrush {
namespace {

namespace fs = std::filesystem;

bool is_exr(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".exr";
}

// The RGBK file of `path` for channel c ('r', 'g', 'b', 'k'): the same name with its last letter changed.
std::string rgbk_sibling(const std::string& path, char c) {
  const fs::path p(path);
  std::string stem = p.stem().string();
  stem.back() = c;
  return (p.parent_path() / (stem + p.extension().string())).string();
}

}  // namespace

PaintedLayers read_painting(const std::string& path) {
  PaintedLayers out;
  if (!is_exr(path)) {
    out.images.push_back(read_image(path));
    return out;
  }
  std::vector<ExrLayer> layers = read_exr_layers(path, kMaxImagePixels);
  if (layers.empty()) throw Error(path, "the EXR file has no R, G, B or A channels");
  if (layers.size() == 1 && layers.front().name.empty()) {
    out.images.push_back(std::move(layers.front().image));
    return out;
  }
  const ExrLayer* diffuse = find_exr_layer(layers, "diffuse");
  const ExrLayer* specular = find_exr_layer(layers, "specular");
  if (!diffuse || !specular) {
    std::string names;
    for (const ExrLayer& l : layers)
      names += (names.empty() ? "" : ", ") + (l.name.empty() ? "(none)" : l.name);
    throw Error(
        path,
        std::string("a layered matcap needs a \"diffuse\" and a \"specular\" layer; this one has ") + names);
  }
  out.images = {diffuse->image, specular->image};
  out.layers = MapLayers::diffuse_specular;
  return out;
}

bool is_rgbk_path(const std::string& path) {
  const std::string stem = fs::path(path).stem().string();
  return stem.size() >= 3 && stem[stem.size() - 2] == '_' &&
         std::string("rgbk").find(stem.back()) != std::string::npos;
}

PaintedLayers read_rgbk(const std::string& path) {
  if (!is_rgbk_path(path))
    throw Error(path, "an RGBK map is four images named NAME_r, NAME_g, NAME_b and NAME_k; name one of them");
  PaintedLayers out;
  out.layers = MapLayers::rgbk;
  for (const char c : {'k', 'r', 'g', 'b'}) {
    const std::string file = rgbk_sibling(path, c);
    if (!fs::exists(file)) throw Error(file, "missing: an RGBK map needs all four images");
    out.images.push_back(read_image(file));
    if (out.images.back().width != out.images.front().width ||
        out.images.back().height != out.images.front().height)
      throw Error(file, "the four images of an RGBK map must have one size");
  }
  return out;
}

SphereMap from_painted_layers(const PaintedLayers& painted, std::optional<Circle> circle, int size,
                              Parameterization p, const std::string& where) {
  if (!circle) {
    Image white = painted.images.front();
    for (std::size_t l = 1; l < painted.images.size() && painted.layers == MapLayers::diffuse_specular; ++l)
      for (std::size_t i = 0; i < white.pixels.size(); ++i)
        white.pixels[i] += glm::vec4(glm::vec3(painted.images[l].pixels[i]), 0.0f);
    circle = find_disk(white, where);
  }
  SphereMap map = from_lit_sphere(painted.images.front(), circle, size, p, where);
  for (std::size_t l = 1; l < painted.images.size(); ++l)
    map.extra_layers.push_back(from_lit_sphere(painted.images[l], circle, size, p, where).image);
  return map;
}

SphereMap read_map(const std::string& path, Parameterization p, bool rgbk) {
  const PaintedLayers painted = rgbk ? read_rgbk(path) : read_painting(path);
  const Image& first = painted.images.front();
  if (first.width != first.height)
    throw Error(path, "a map must be square, this is " + std::to_string(first.width) + "x" +
                          std::to_string(first.height));
  SphereMap map{first, p, {}};
  for (std::size_t l = 1; l < painted.images.size(); ++l) map.extra_layers.push_back(painted.images[l]);
  return map;
}

void write_map(const SphereMap& map, const std::string& path) {
  switch (map.layers()) {
    case MapLayers::one:
      write_image(map.image, path);
      return;
    case MapLayers::diffuse_specular:
      if (!is_exr(path))
        throw Error(path,
                    "a two-layer map (diffuse and specular) is written as a multilayer .exr; or give "
                    "--layers one to write diffuse + specular as one image");
      write_exr_layers({{"diffuse", &map.image}, {"specular", &map.extra_layers[0]}}, path);
      return;
    case MapLayers::rgbk:
      if (!is_rgbk_path(path))
        throw Error(path, "an RGBK map is written as four images: name one NAME_r.png (or _g, _b, _k)");
      write_image(map.image, rgbk_sibling(path, 'k'));
      for (int k = 0; k < 3; ++k) write_image(map.extra_layers[k], rgbk_sibling(path, "rgb"[k]));
      return;
  }
}

}  // namespace airbrush
