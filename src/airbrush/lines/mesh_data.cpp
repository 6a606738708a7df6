#include "airbrush/lines/mesh_data.h"

#include <algorithm>

#include "airbrush/core/check.h"
#include "airbrush/geometry/mesh_parts.h"

namespace airbrush {

MeshData::MeshData(MeshTopology topology, std::string name)
    : topology_(std::move(topology)), name_(std::move(name)) {
  // Framed by the vertices the faces use: a file's unused vertices (or a part's, once hidden) do not count.
  std::vector<std::uint8_t> used(topology_.vertex_count(), 0);
  for (const glm::uvec3& t : topology_.triangles) used[t.x] = used[t.y] = used[t.z] = 1;
  if (std::find(used.begin(), used.end(), 0) != used.end())
    for (std::size_t v = 0; v < used.size(); ++v)
      if (used[v]) used_positions_.push_back(topology_.positions[v]);
  bounds_ = bounding_sphere(used_positions_.empty() ? topology_.positions : used_positions_);
}

MeshData::MeshData(LoadedMesh loaded, std::string name)
    : MeshData(std::move(loaded.topology), std::move(name)) {
  load_ms_ = loaded.load_ms, topology_ms_ = loaded.topology_ms;
}

const MeshCurvature& MeshData::curvature() const {
  std::call_once(curvature_once_, [this] {
    curvature_.emplace(estimate_curvature(topology_));
    curvature_built_.store(true, std::memory_order_release);
  });
  return *curvature_;
}

const LineHierarchy& MeshData::hierarchy() const {
  std::call_once(hierarchy_once_, [this] {
    hierarchy_.emplace(topology_);
    hierarchy_built_.store(true, std::memory_order_release);
  });
  return *hierarchy_;
}

bool MeshData::has_hierarchy() const {
  return hierarchy_built_.load(std::memory_order_acquire);
}

const std::vector<SpaceCurve>& MeshData::intersection_curves(bool self) const {
  std::call_once(intersections_once_[self], [&] {
    intersections_[self] = airbrush::intersection_curves(topology_, self, &intersection_stats_[self]);
  });
  return intersections_[self];
}

IntersectionStats MeshData::intersection_stats(bool self) const {
  intersection_curves(self);
  return intersection_stats_[self];
}

LineSearch MeshData::search(SearchMethod method) const {
  return LineSearch(topology_, method == SearchMethod::hierarchy ? &hierarchy() : nullptr);
}

std::size_t MeshData::memory_bytes() const {
  std::size_t bytes = topology_.memory_bytes();
  // Only what is built; a built piece never changes.
  if (has_hierarchy()) bytes += hierarchy_->memory_bytes();
  if (curvature_built_.load(std::memory_order_acquire)) bytes += curvature_->memory_bytes();
  return bytes;
}

std::shared_ptr<const MeshData> make_mesh_data(MeshTopology topology, std::string name) {
  return std::make_shared<const MeshData>(std::move(topology), std::move(name));
}

std::shared_ptr<const MeshData> load_mesh_data(const std::string& path, const TopologyOptions& options) {
  return std::make_shared<const MeshData>(load_topology(path, options), path);
}

std::shared_ptr<const MeshData> load_mesh_data(const std::vector<std::string>& paths,
                                               const PartFilter& filter, const TopologyOptions& options) {
  return std::make_shared<const MeshData>(load_topology(paths, filter, options), mesh_name(paths));
}

std::shared_ptr<const MeshData> posed_mesh_data(const MeshAnimation& animation, double seconds,
                                                const PartFilter& filter, const TopologyOptions& options,
                                                const std::string& name) {
  // As load_topology makes a figure of its files, with the frame's positions.
  std::vector<Mesh> one;
  one.push_back(animation.pose(seconds));
  Mesh mesh = merge_meshes(std::move(one));
  if (!filter.empty()) mesh = with_parts(mesh, kept_parts(mesh.parts, filter));
  return std::make_shared<const MeshData>(topology_of(mesh, name, options), name);
}

std::shared_ptr<const MeshData> MeshData::with_parts(const std::vector<bool>& keep) const {
  AIRBRUSH_DCHECK(keep.size() == topology_.parts.size());
  if (std::all_of(keep.begin(), keep.end(), [](bool k) { return k; })) return shared_from_this();
  std::lock_guard lock(subsets_mutex_);
  for (const auto& [mask, subset] : subsets_)
    if (mask == keep) return subset;
  Mesh whole;
  whole.positions = topology_.positions;
  whole.triangles = topology_.triangles;
  whole.parts = topology_.parts;
  whole.source = name_;
  // Each face is oriented already: the subset keeps the windings it has here.
  auto subset =
      std::make_shared<const MeshData>(topology_of(airbrush::with_parts(whole, keep), name_, {true}), name_);
  constexpr std::size_t kKept = 8;
  if (subsets_.size() == kKept) subsets_.erase(subsets_.begin());
  subsets_.emplace_back(keep, subset);
  return subset;
}

}  // namespace airbrush
