// Regions source (the paper's capture interface): triangles picked in a reference artwork, each placed as a
// spherical triangle on the visible hemisphere; regions_builder.h builds the map from them.
//
// The spec is versioned JSON:
//   {"version": 1, "art": "painting.jpg", "size": 512, "parameterization": "orthographic",
//    "regions": [{"source": [[x,y],[x,y],[x,y]], "target": [[nx,ny,nz],[nx,ny,nz],[nx,ny,nz]],
//                 "mapping": "spherical", "rotate": 0, "flip": false}]}
// `source` is in pixels of the art (origin top-left, x right, y down); `target` is unit eye-space normals
// with z towards the viewer (z >= 0). `art` is relative to the spec file's folder unless absolute. Only `art`
// and `regions` are required; `mapping`, `rotate` and `flip` say how the triangles correspond (see Region).
#pragma once

#include <array>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "airbrush/image/image.h"
#include "airbrush/shading/sphere_map.h"

namespace airbrush {

enum class RegionMapping {
  spherical,  ///< a sample's normal is the normalised barycentric blend of the target normals
  planar,     ///< barycentric blend of the targets' positions on the image plane (x, y), lifted to the sphere
};

struct Region {
  std::array<glm::vec2, 3> source;  ///< art pixels
  std::array<glm::vec3, 3> target;  ///< unit eye-space normals, z >= 0
  RegionMapping mapping = RegionMapping::spherical;
  int rotate = 0;     ///< source vertex i goes to target vertex (i + rotate) % 3 ...
  bool flip = false;  ///< ... taken in reverse order when flip
  /// The target vertex that source vertex i corresponds to.
  int target_of(int i) const { return flip ? ((3 - i) % 3 + rotate) % 3 : (i + rotate) % 3; }

  bool operator==(const Region&) const = default;
};

struct RegionsSpec {
  static constexpr int kVersion = 1;
  std::string art;       ///< as written in the spec
  std::string art_path;  ///< resolved against the spec's folder
  /// A second artwork of the same size, sampled through the same regions into the map's specular layer (a
  /// two-layer map); empty for none.
  std::string specular_art, specular_art_path;
  int size = 512;
  Parameterization parameterization = Parameterization::orthographic;
  std::vector<Region> regions;
};

/// Parses and validates a spec. `where` names the file in errors, which also give the JSON path
/// (e.g. "spec.json: regions[1].target[2]: below the horizon (z < 0)"). Unknown and missing keys,
/// degenerate triangles and targets below the horizon are errors.
RegionsSpec parse_regions_spec(const nlohmann::json& json, const std::string& where,
                               const std::string& base_dir);
/// Reads and parses a spec file.
RegionsSpec load_regions_spec(const std::string& path);
/// The spec as JSON (with art as written), for saving.
nlohmann::json to_json(const RegionsSpec& spec);
/// Validates one region; throws Error("where: path", reason).
void validate_region(const Region& region, const std::string& where, const std::string& json_path);

}  // namespace airbrush
