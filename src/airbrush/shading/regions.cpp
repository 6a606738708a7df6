#include "airbrush/shading/regions.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <glm/geometric.hpp>

#include "airbrush/core/error.h"
#include "airbrush/core/json_object.h"

namespace airbrush {

void validate_region(const Region& r, const std::string& where, const std::string& path) {
  const glm::vec2 e1 = r.source[1] - r.source[0], e2 = r.source[2] - r.source[0];
  if (std::abs(e1.x * e2.y - e1.y * e2.x) < 1.0f)
    throw Error(where, path + ".source: degenerate triangle (area under half a pixel)");
  for (int k = 0; k < 3; ++k) {
    const glm::vec3 n = r.target[k];
    const std::string at = path + ".target[" + std::to_string(k) + "]";
    if (!std::isfinite(n.x + n.y + n.z) || std::abs(glm::length(n) - 1.0f) > 1e-2f)
      throw Error(where, at + ": not a unit normal");
    if (n.z < -1e-4f) throw Error(where, at + ": below the horizon (z < 0)");
  }
  const float spherical_area = std::abs(glm::dot(r.target[0], glm::cross(r.target[1], r.target[2])));
  if (spherical_area < 1e-5f) throw Error(where, path + ".target: degenerate spherical triangle");
  if (r.rotate < 0 || r.rotate > 2) throw Error(where, path + ".rotate: must be 0, 1 or 2");
}

RegionsSpec parse_regions_spec(const nlohmann::json& j, const std::string& where,
                               const std::string& base_dir) {
  JsonObject root(j, where, "");
  RegionsSpec spec;
  const int version = root.optional_int("version", RegionsSpec::kVersion);
  if (version != RegionsSpec::kVersion)
    throw Error(where,
                "version: unsupported version " + std::to_string(version) + " (this airbrush reads 1)");
  spec.art = root.required_string("art");
  const std::filesystem::path art(spec.art);
  spec.art_path =
      art.is_absolute() || base_dir.empty() ? spec.art : (std::filesystem::path(base_dir) / art).string();
  if (root.has("specular_art")) {
    spec.specular_art = root.required_string("specular_art");
    const std::filesystem::path sp(spec.specular_art);
    spec.specular_art_path = sp.is_absolute() || base_dir.empty()
                                 ? spec.specular_art
                                 : (std::filesystem::path(base_dir) / sp).string();
  }
  spec.size = root.optional_int("size", spec.size);
  if (spec.size < 8 || spec.size > 8192) throw Error(where, "size: must be from 8 to 8192");
  spec.parameterization = parse_parameterization(root.optional_string("parameterization", "orthographic"),
                                                 where + ": parameterization");
  const nlohmann::json& regions = root.required_array("regions");
  if (regions.empty()) throw Error(where, "regions: needs at least one region");
  for (std::size_t i = 0; i < regions.size(); ++i) {
    const std::string path = "regions[" + std::to_string(i) + "]";
    JsonObject o(regions[i], where, path);
    Region r;
    const auto src = o.required_points("source", 2);
    const auto dst = o.required_points("target", 3);
    for (int k = 0; k < 3; ++k)
      r.source[k] = {src[k][0], src[k][1]}, r.target[k] = {dst[k][0], dst[k][1], dst[k][2]};
    const std::string mapping = o.optional_string("mapping", "spherical");
    if (mapping == "spherical")
      r.mapping = RegionMapping::spherical;
    else if (mapping == "planar")
      r.mapping = RegionMapping::planar;
    else
      throw Error(where, path + ".mapping: must be \"spherical\" or \"planar\"");
    r.rotate = o.optional_int("rotate", 0);
    r.flip = o.optional_bool("flip", false);
    o.finish();
    validate_region(r, where, path);
    for (auto& n : r.target) n = glm::normalize(n);
    spec.regions.push_back(r);
  }
  root.finish();
  return spec;
}

RegionsSpec load_regions_spec(const std::string& path) {
  const nlohmann::json j = read_json_file(path, "a regions spec");
  return parse_regions_spec(j, path, std::filesystem::path(path).parent_path().string());
}

nlohmann::json to_json(const RegionsSpec& spec) {
  nlohmann::json regions = nlohmann::json::array();
  for (const Region& r : spec.regions) {
    nlohmann::json src = nlohmann::json::array(), dst = nlohmann::json::array();
    for (int k = 0; k < 3; ++k) {
      src.push_back({r.source[k].x, r.source[k].y});
      dst.push_back({r.target[k].x, r.target[k].y, r.target[k].z});
    }
    regions.push_back({{"source", src},
                       {"target", dst},
                       {"mapping", r.mapping == RegionMapping::planar ? "planar" : "spherical"},
                       {"rotate", r.rotate},
                       {"flip", r.flip}});
  }
  nlohmann::json out = {{"version", RegionsSpec::kVersion},
                        {"art", spec.art},
                        {"size", spec.size},
                        {"parameterization", parameterization_name(spec.parameterization)},
                        {"regions", regions}};
  if (!spec.specular_art.empty()) out["specular_art"] = spec.specular_art;
  return out;
}

}  // namespace airbrush
