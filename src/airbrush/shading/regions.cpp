#include "airbrush/shading/regions.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <glm/geometric.hpp>

#include "airbrush/core/error.h"
#include "airbrush/core/json_object.h"
#include "airbrush/image/push_pull.h"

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
  std::ifstream in(path);
  if (!in) throw Error(path, std::filesystem::exists(path) ? "cannot open for reading" : "no such file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw Error(path, std::string("not valid JSON (") + e.what() + ")");
  }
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
  return {{"version", RegionsSpec::kVersion},
          {"art", spec.art},
          {"size", spec.size},
          {"parameterization", parameterization_name(spec.parameterization)},
          {"regions", regions}};
}

namespace {

// Splats one region's art pixels into `grid`.
void splat_region(const Image& art, const Region& r, int size, Parameterization p, SampleGrid& grid) {
  glm::vec3 t[3];
  for (int i = 0; i < 3; ++i) t[i] = r.target[r.target_of(i)];
  const glm::vec2 a = r.source[0], b = r.source[1], c = r.source[2];
  const float area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  if (std::abs(area) < 1e-6f) return;
  const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x, b.x, c.x}))));
  const int x1 = std::min(art.width - 1, static_cast<int>(std::ceil(std::max({a.x, b.x, c.x}))));
  const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y, b.y, c.y}))));
  const int y1 = std::min(art.height - 1, static_cast<int>(std::ceil(std::max({a.y, b.y, c.y}))));
  // Barycentric coordinates are affine in the pixel position, so each row steps them by a constant.
  const float inv = 1.0f / area;
  const glm::vec3 dwdx = glm::vec3(b.y - c.y, c.y - a.y, a.y - b.y) * inv;
  const glm::vec2 t2[3] = {glm::vec2(t[0]), glm::vec2(t[1]), glm::vec2(t[2])};
  const bool spherical = r.mapping == RegionMapping::spherical;
  for (int y = y0; y <= y1; ++y) {
    const glm::vec2 q(x0 + 0.5f, y + 0.5f);
    glm::vec3 wts(((b.x - q.x) * (c.y - q.y) - (b.y - q.y) * (c.x - q.x)) * inv,
                  ((c.x - q.x) * (a.y - q.y) - (c.y - q.y) * (a.x - q.x)) * inv, 0.0f);
    wts.z = 1.0f - wts.x - wts.y;
    const glm::vec4* row = &art.pixels[std::size_t(y) * art.width];
    for (int x = x0; x <= x1; ++x, wts += dwdx) {
      if (wts.x < 0 || wts.y < 0 || wts.z < 0) continue;
      glm::vec3 n;
      if (spherical) {
        n = glm::normalize(wts.x * t[0] + wts.y * t[1] + wts.z * t[2]);
      } else {
        const glm::vec2 d = wts.x * t2[0] + wts.y * t2[1] + wts.z * t2[2];
        n = glm::vec3(d, std::sqrt(std::max(0.0f, 1.0f - glm::dot(d, d))));
      }
      const glm::vec2 uv = to_uv(p, n);
      grid.splat(uv.x * size, uv.y * size, glm::vec3(row[x]));
    }
  }
}

}  // namespace

SphereMap from_regions(const Image& art, const std::vector<Region>& regions, int size, Parameterization p) {
  // Regions are splatted in parallel, a fixed group of them into each grid, and the grids are added in order:
  // the result is the same on any number of threads.
  constexpr std::size_t kGroup = 4;
  const std::size_t groups = std::max<std::size_t>(1, (regions.size() + kGroup - 1) / kGroup);
  std::vector<SampleGrid> grids(groups, SampleGrid(size, size));
  tbb::parallel_for(std::size_t{0}, groups, [&](std::size_t g) {
    for (std::size_t i = g * kGroup; i < std::min(regions.size(), (g + 1) * kGroup); ++i)
      splat_region(art, regions[i], size, p, grids[g]);
  });
  SampleGrid& grid = grids[0];
  tbb::parallel_for(std::size_t{0}, grid.sum.size(), [&](std::size_t i) {
    for (std::size_t g = 1; g < groups; ++g) grid.sum[i] += grids[g].sum[i];
  });
  SphereMap map{Image(size, size), p};
  push_pull(grid, map.image.pixels.data());
  finish_disk(map);
  return map;
}

}  // namespace airbrush
