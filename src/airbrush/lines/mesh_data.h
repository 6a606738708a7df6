// MeshData: one loaded mesh and what airbrush derives from it, each piece built on first use and then kept
// (as trimesh2's need_*): the topology (built when the MeshData is made), its bounding sphere, the
// curvature (suggestive contours and curvature lines) and the line hierarchy with the faces' adjacency. The
// renderer, `lines`, Python and the studio share one per loaded mesh, so nothing is derived twice however
// many frames, views or front ends use it.
//
// Thread-safe: every accessor may be called from any thread; a piece is built once (the first caller builds
// it while the others wait) and never changes afterwards.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "airbrush/geometry/curvature.h"
#include "airbrush/geometry/mesh_animation.h"
#include "airbrush/geometry/mesh_info.h"
#include "airbrush/geometry/topology.h"
#include "airbrush/lines/camera.h"
#include "airbrush/lines/intersections.h"
#include "airbrush/lines/line_hierarchy.h"
#include "airbrush/lines/line_search.h"

namespace airbrush {

class MeshData : public std::enable_shared_from_this<MeshData> {
 public:
  /// Takes over `topology`; `name` (a path, builtin:NAME) names the mesh in messages.
  explicit MeshData(MeshTopology topology, std::string name = {});
  /// Takes over a loaded mesh's topology and keeps how long loading and building it took.
  MeshData(LoadedMesh loaded, std::string name);
  MeshData(const MeshData&) = delete;
  MeshData& operator=(const MeshData&) = delete;

  const MeshTopology& topology() const { return topology_; }
  const std::string& name() const { return name_; }
  /// The bounding sphere views are framed to.
  const BoundingSphere& bounds() const { return bounds_; }
  /// What views of it are framed to: its sphere and its vertices (those its faces use).
  FrameBounds frame_bounds() const {
    return {bounds_,
            used_positions_.empty() ? std::span<const glm::vec3>(topology_.positions) : used_positions_};
  }
  /// How long reading the file and building the topology took (0 for a topology given as is).
  double load_ms() const { return load_ms_; }
  double topology_ms() const { return topology_ms_; }

  /// The curvature of the topology, estimated on the first call.
  const MeshCurvature& curvature() const;
  /// The line hierarchy (with the faces' adjacency), built on the first call.
  const LineHierarchy& hierarchy() const;
  /// Whether the hierarchy has been built (for reporting its build time only once it exists).
  bool has_hierarchy() const;
  /// The search `method` asks for: through the hierarchy (built if not yet) or by brute force.
  LineSearch search(SearchMethod method = SearchMethod::hierarchy) const;
  /// The curves where the parts cross one another (and, with `self`, where a part crosses itself), found on
  /// the first call for each (intersections.h).
  const std::vector<SpaceCurve>& intersection_curves(bool self) const;
  /// What finding them took (after intersection_curves).
  IntersectionStats intersection_stats(bool self) const;

  /// The figure with only the parts `keep` marks (one flag per part, at least one set), its topology built
  /// anew from this one's (so its faces keep their orientation); the last few asked for are kept. This very
  /// MeshData, shared, where `keep` keeps every part.
  std::shared_ptr<const MeshData> with_parts(const std::vector<bool>& keep) const;

  /// Bytes held by the topology and whatever has been derived so far.
  std::size_t memory_bytes() const;

 private:
  MeshTopology topology_;
  std::string name_;
  BoundingSphere bounds_;
  std::vector<glm::vec3> used_positions_;  ///< the vertices the faces use, where some are used by none
  double load_ms_ = 0.0, topology_ms_ = 0.0;
  mutable std::once_flag curvature_once_, hierarchy_once_;
  mutable std::optional<MeshCurvature> curvature_;
  mutable std::optional<LineHierarchy> hierarchy_;
  mutable std::atomic<bool> curvature_built_{false}, hierarchy_built_{false};
  mutable std::once_flag intersections_once_[2];
  mutable std::vector<SpaceCurve> intersections_[2];
  mutable IntersectionStats intersection_stats_[2];
  mutable std::mutex subsets_mutex_;
  mutable std::vector<std::pair<std::vector<bool>, std::shared_ptr<const MeshData>>>
      subsets_;  ///< newest last
};

/// A MeshData of `topology`, shared.
std::shared_ptr<const MeshData> make_mesh_data(MeshTopology topology, std::string name = {});
/// The mesh at `path` (a file or builtin:NAME) loaded and its topology built (load_topology), shared. Throws
/// Error as load_topology does.
std::shared_ptr<const MeshData> load_mesh_data(const std::string& path, const TopologyOptions& options = {});
/// One figure of the meshes at `paths`, with the parts `filter` keeps (load_topology).
std::shared_ptr<const MeshData> load_mesh_data(const std::vector<std::string>& paths,
                                               const PartFilter& filter, const TopologyOptions& options = {});
/// The figure load_mesh_data makes of the one file `animation` was read from, posed at `seconds`
/// (MeshAnimation::pose), named `name`.
std::shared_ptr<const MeshData> posed_mesh_data(const MeshAnimation& animation, double seconds,
                                                const PartFilter& filter, const TopologyOptions& options,
                                                const std::string& name);

}  // namespace airbrush
