// airbrush envmap palette|sphere|regions|convert: make lit-sphere maps from the three sources, or convert
// one.
#include <chrono>
#include <iostream>
#include <memory>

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
#include "cli_common.h"

namespace airbrush::cli {
namespace {

struct CommonOptions {
  int size = 512;
  std::string param = "orthographic";
  std::string out;
  std::string light;
  std::string rim = "none", rim_warm, rim_cool;
  float rim_width = -1, rim_softness = -1, rim_strength = -1;
  float blur = 0, rotate = 0;
  std::string recolor;
  std::string color;   ///< --color: applied (the result is one layer)
  std::string layers;  ///< --layers: one (combined) or keep ("" = as made)
};

void add_common(CLI::App* cmd, CommonOptions& o, bool with_size = true) {
  if (with_size) {
    cmd->add_option("--size", o.size, "Map size in pixels")
        ->check(CLI::Range(8, 8192))
        ->capture_default_str();
    cmd->add_option("--param", o.param, "Parameterization: orthographic, equal-angle or equal-area")
        ->capture_default_str();
  }
  cmd->add_option("-o,--output", o.out,
                  "Output map (.png, sRGB 8-bit; or .exr, linear; a two-layer map: a multilayer .exr with "
                  "layers diffuse and specular, as Blender reads them; an RGBK map: NAME_r.png and its three "
                  "siblings)")
      ->required();
  cmd->add_option("--light", o.light,
                  "Direction towards the light in eye space X,Y,Z (default: upper left front)");
  cmd->add_option("--rim", o.rim, "Bake in a warm/cool silhouette rim: none, soft or strong")
      ->capture_default_str();
  // The ranges a look's rim takes (look files, the studio and Python read it with the same ones).
  cmd->add_option("--rim-width", o.rim_width, "Rim band width in degrees from the silhouette (0 to 90)")
      ->check(CLI::Range(0.0f, 90.0f));
  cmd->add_option("--rim-softness", o.rim_softness, "Rim softness, 0 (hard) .. 1 (a ramp over the band)")
      ->check(CLI::Range(0.0f, 1.0f));
  cmd->add_option("--rim-strength", o.rim_strength, "How far the silhouette moves to the rim color, 0..1")
      ->check(CLI::Range(0.0f, 1.0f));
  cmd->add_option("--rim-warm", o.rim_warm, "Rim color on the side facing the light (#rrggbb)");
  cmd->add_option("--rim-cool", o.rim_cool, "Rim color on the side away from the light (#rrggbb)");
  cmd->add_option("--blur", o.blur,
                  "Gaussian blur on the sphere, standard deviation in degrees (0.66 at the least)")
      ->check(CLI::Range(0.0f, 45.0f));
  cmd->add_option("--rotate", o.rotate, "Rotate the shading about the view axis, degrees counter-clockwise");
  cmd->add_option("--recolor", o.recolor, "Move the map's tone to a skin tone: #rrggbb or monk-1 .. monk-10");
  cmd->add_option(
         "--color", o.color,
         "Apply a color (#rrggbb or monk-N): diffuse * color + specular for a two-layer map, the RGBK "
         "mix, or a one-layer map moved to it in OKLab; writes one layer")
      ->type_name("COLOR");
  cmd->add_option("--layers", o.layers,
                  "one: write diffuse + specular (or an RGBK map in white) as one image; keep: the layers "
                  "as made (the default)")
      ->check(CLI::IsMember({"one", "keep"}));
}

glm::vec3 light_of(const CommonOptions& o) {
  if (o.light.empty()) return glm::normalize(kDefaultKeyLight);
  const glm::vec3 l = parse_vec3(o.light, "--light");
  if (glm::length(l) == 0.0f) throw Error("--light", "must not be zero");
  return glm::normalize(l);
}

PostParams post_of(const CommonOptions& o) {
  PostParams post;
  if (!o.recolor.empty()) {
    post.recolor = recolor_target(o.recolor, "--recolor");
  }
  post.rotate_degrees = o.rotate;
  post.blur_degrees = o.blur;
  const bool custom = o.rim_width >= 0 || o.rim_softness >= 0 || o.rim_strength >= 0 || !o.rim_warm.empty() ||
                      !o.rim_cool.empty();
  if (o.rim != "none" || custom) {
    RimParams rim = rim_preset(o.rim == "none" ? "soft" : o.rim, "--rim");
    if (o.rim_width >= 0) rim.width_degrees = o.rim_width;
    if (o.rim_softness >= 0) rim.softness = o.rim_softness;
    if (o.rim_strength >= 0) rim.strength = o.rim_strength;
    if (!o.rim_warm.empty()) rim.warm = parse_hex_color(o.rim_warm, "--rim-warm");
    if (!o.rim_cool.empty()) rim.cool = parse_hex_color(o.rim_cool, "--rim-cool");
    post.rim = rim;
  }
  return post;
}

void finish(SphereMap map, const CommonOptions& o, std::chrono::steady_clock::time_point start) {
  SurfaceColor color;
  if (!o.color.empty()) {
    color = parse_surface_color(o.color, "--color");
    if (color.per_pixel())
      throw Error("--color", "a map takes a color, not the mesh's own (" + o.color + ")");
  }
  apply_post(map, post_of(o), light_of(o));
  if (!o.color.empty() || o.layers == "one") map = colored_map(map, color);
  write_map(map, o.out);
  static const char* kLayers[] = {"one layer", "diffuse and specular", "RGBK"};
  std::cerr << "airbrush: wrote " << o.out << " (" << map.size() << "x" << map.size() << ", "
            << parameterization_name(map.parameterization) << ", " << kLayers[static_cast<int>(map.layers())]
            << ", " << static_cast<int>(ms_since(start)) << " ms)\n";
}

std::vector<ColorStop> parse_stops(const std::string& text) {
  std::vector<ColorStop> stops;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::size_t at = item.find('@');
    if (at == std::string::npos) throw Error("--stops", "expected HEX@T items, got '" + item + "'");
    ColorStop s;
    s.color = parse_hex_color(item.substr(0, at), "--stops");
    try {
      std::size_t used = 0;
      s.t = std::stof(item.substr(at + 1), &used);
      if (used != item.size() - at - 1) throw std::invalid_argument("trailing");
    } catch (const std::exception&) {
      throw Error("--stops", "bad position in '" + item + "'");
    }
    stops.push_back(s);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return stops;
}

struct PaletteOptions : CommonOptions {
  std::string cool, mid, warm, stops, preset, highlight, split = "no";
  float shininess = -1;
};

// The palette `envmap palette`'s options ask for (palette_request.h).
PaletteParams palette_params(const PaletteOptions& o) {
  const auto given = [](const std::string& v) { return v.empty() ? std::nullopt : std::optional(v); };
  PaletteRequest r;
  r.cool = given(o.cool), r.mid = given(o.mid), r.warm = given(o.warm);
  r.preset = given(o.preset), r.highlight = given(o.highlight);
  if (!o.stops.empty()) r.stops = parse_stops(o.stops);
  if (o.shininess > 0) r.shininess = o.shininess;
  return palette_of(r);
}

// envmap palette: a map from cool-to-warm color stops.
void add_palette_command(CLI::App* envmap) {
  auto pal = std::make_shared<PaletteOptions>();
  CLI::App* palette =
      envmap->add_subcommand("palette", "From cool-to-warm color stops (a multi-color Gooch model)");
  palette->add_option("--cool", pal->cool, "Color facing away from the light (t = 0), #rrggbb");
  palette->add_option("--mid", pal->mid, "Color at t = 0.5, #rrggbb");
  palette->add_option("--warm", pal->warm, "Color facing the light (t = 1), #rrggbb");
  palette->add_option("--stops", pal->stops, "Color stops HEX@T,HEX@T,... with t = (1 + l.n)/2 in [0, 1]");
  palette->add_option("--preset", pal->preset, "A skin preset, monk-1 .. monk-10 (the Monk Skin Tone scale)");
  palette->add_option("--highlight", pal->highlight, "Highlight color #rrggbb, or none");
  palette->add_option("--shininess", pal->shininess, "Highlight shininess (Blinn exponent)")
      ->check(CLI::Range(1.0f, 10000.0f));
  palette->add_flag("--two-layer{yes}", pal->split,
                    "Make a two-layer map: the highlight as the specular layer (write it as .exr)");
  add_common(palette, *pal);
  palette->callback([pal] {
    const auto start = std::chrono::steady_clock::now();
    const PaletteParams p = palette_params(*pal);
    finish(from_palette(p, light_of(*pal), pal->size, parse_parameterization(pal->param, "--param"),
                        "palette", pal->split == "yes" ? MapLayers::diffuse_specular : MapLayers::one),
           *pal, start);
  });
}

// envmap sphere: a map from a painted or scanned lit sphere.
void add_sphere_command(CLI::App* envmap) {
  struct SphereOptions : CommonOptions {
    std::string image, circle, specular;
    bool rgbk = false;
  };
  auto sph = std::make_shared<SphereOptions>();
  CLI::App* sphere = envmap->add_subcommand("sphere", "From a scanned or painted lit sphere");
  sphere
      ->add_option(
          "image", sph->image,
          "The painting (PNG, JPEG or EXR; an EXR with layers diffuse and specular makes a two-layer "
          "map)")
      ->required();
  sphere->add_option("--specular", sph->specular,
                     "A second painting of the same sphere: the specular layer (a two-layer map)");
  sphere->add_flag("--rgbk", sph->rgbk,
                   "IMAGE is one of Polyscope's four images NAME_r, NAME_g, NAME_b, NAME_k (a tintable map)");
  sphere->add_option("--circle", sph->circle,
                     "The sphere's disk CX,CY,R in pixels (default: found automatically)");
  add_common(sphere, *sph);
  sphere->callback([sph] {
    const auto start = std::chrono::steady_clock::now();
    PaintedLayers painting = sph->rgbk ? read_rgbk(sph->image) : read_painting(sph->image);
    if (!sph->specular.empty()) {
      if (painting.layers != MapLayers::one) throw Error("--specular", "the painting has layers of its own");
      painting.images.push_back(read_image(sph->specular));
      if (painting.images[1].width != painting.images[0].width ||
          painting.images[1].height != painting.images[0].height)
        throw Error(sph->specular, "the specular painting must have the painting's size");
      painting.layers = MapLayers::diffuse_specular;
    }
    std::optional<Circle> circle;
    if (!sph->circle.empty()) {
      const glm::vec3 c = parse_vec3(sph->circle, "--circle");
      circle = Circle{c.x, c.y, c.z};
    } else {
      circle = find_disk(painting.images.front(), sph->image);
      std::cerr << "airbrush: found the sphere at " << circle->cx << "," << circle->cy << " radius "
                << circle->r << "\n";
    }
    finish(from_painted_layers(painting, circle, sph->size, parse_parameterization(sph->param, "--param"),
                               sph->image),
           *sph, start);
  });
}

// envmap regions: a map captured from triangles of an artwork.
void add_regions_command(CLI::App* envmap) {
  struct RegionOptions : CommonOptions {
    std::string spec;
  };
  auto reg = std::make_shared<RegionOptions>();
  CLI::App* regions =
      envmap->add_subcommand("regions", "From triangles of an artwork placed on the sphere (JSON spec)");
  regions->add_option("spec", reg->spec, "The regions spec (JSON; see docs/SHADING.md)")->required();
  add_common(regions, *reg);
  regions->callback([reg, regions] {
    const auto start = std::chrono::steady_clock::now();
    const RegionsSpec spec = load_regions_spec(reg->spec);
    const Image art = read_image(spec.art_path);
    const int size = regions->count("--size") ? reg->size : spec.size;
    const Parameterization p =
        regions->count("--param") ? parse_parameterization(reg->param, "--param") : spec.parameterization;
    SphereMap map = from_regions(art, spec.regions, size, p);
    if (!spec.specular_art_path.empty())  // the specular artwork through the same regions
      map.extra_layers.push_back(
          from_regions(read_image(spec.specular_art_path), spec.regions, size, p).image);
    finish(std::move(map), *reg, start);
  });
}

// envmap convert: a map in another parameterization.
void add_convert_command(CLI::App* envmap) {
  struct ConvertOptions : CommonOptions {
    std::string in, from = "orthographic", to;
    bool rgbk = false;
  };
  auto conv = std::make_shared<ConvertOptions>();
  CLI::App* convert =
      envmap->add_subcommand("convert", "Convert a map between parameterizations (keeps the size)");
  convert
      ->add_option("input", conv->in,
                   "The map to convert (square PNG, JPEG or EXR; a multilayer EXR keeps its diffuse and "
                   "specular layers)")
      ->required();
  convert->add_flag("--rgbk", conv->rgbk, "INPUT is one of Polyscope's four RGBK images NAME_r/_g/_b/_k");
  convert->add_option("--from", conv->from, "Its parameterization")->capture_default_str();
  convert->add_option("--to", conv->to, "The parameterization to convert to")->required();
  add_common(convert, *conv, false);
  convert->callback([conv] {
    const auto start = std::chrono::steady_clock::now();
    const Parameterization from = parse_parameterization(conv->from, "--from");
    SphereMap map = read_map(conv->in, from, conv->rgbk);  // a bad file is named before a bad --to
    const Parameterization to = parse_parameterization(conv->to, "--to");
    if (from != to) {
      finish_disk(map);
      map = resample(map, to, map.size());
    }
    finish(std::move(map), *conv, start);
  });
}

}  // namespace

void add_envmap_command(CLI::App& app) {
  CLI::App* envmap = app.add_subcommand("envmap", "Make a lit-sphere (matcap) shading map");
  envmap->require_subcommand(1);
  add_palette_command(envmap);
  add_sphere_command(envmap);
  add_regions_command(envmap);
  add_convert_command(envmap);
}

}  // namespace airbrush::cli
