// Map files of every layout: one image (PNG, JPEG, EXR), Blender's two-layer EXR matcaps (layers "diffuse"
// and "specular"), and Polyscope's four RGBK images (NAME_r, NAME_g, NAME_b, NAME_k).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "airbrush/image/image.h"
#include "airbrush/shading/lit_sphere.h"
#include "airbrush/shading/sphere_map.h"

namespace airbrush {

/// A painting's layers, before its sphere is found: images of one size, as SphereMap orders its layers.
struct PaintedLayers {
  std::vector<Image> images;
  MapLayers layers = MapLayers::one;
};

/// A painted sphere or matcap: a PNG/JPEG or a plain EXR is one layer; an EXR with layers "diffuse" and
/// "specular" (names matched case-insensitively, after any "ViewLayer." prefix) two; an EXR with only one
/// of them, or with layers but neither, is an Error naming the layers it has.
PaintedLayers read_painting(const std::string& path);

/// Whether `path` names one of Polyscope's four images (its stem ends in _r, _g, _b or _k).
bool is_rgbk_path(const std::string& path);
/// The four images of the RGBK set `path` names (any one of them), in SphereMap's order (K, R, G, B);
/// throws Error naming the one missing or of another size.
PaintedLayers read_rgbk(const std::string& path);

/// A map from painted layers: their sphere found once (in the layers drawn white: the first plus the
/// others) unless `circle` is given, and each layer resampled from it.
SphereMap from_painted_layers(const PaintedLayers& painted, std::optional<Circle> circle, int size,
                              Parameterization p, const std::string& where);

/// Reads a map file (a square image already in parameterization `p`) with its layers: what read_painting
/// reads, or the RGBK set `path` names when `rgbk`, its texels as stored (finish_disk makes its outside and
/// alpha a map's). Throws Error for a map that is not square.
SphereMap read_map(const std::string& path, Parameterization p, bool rgbk = false);

/// Writes a map: one layer as .png or .exr; two layers as a multilayer .exr ("diffuse" and "specular", which
/// Blender's Workbench reads); an RGBK map as four files beside each other (PATH's stem ending in _r, _g, _b
/// or _k names them). Another combination is an Error naming `path` and what would work.
void write_map(const SphereMap& map, const std::string& path);

}  // namespace airbrush
